//! How a batch runs ([`BatchOptions`], [`VectorStores`]) and what it counts ([`BatchStats`]).

use super::ModeOutput;
use crate::system::Eigenvector;

/// How a batch runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BatchOptions {
    /// Worker threads: `None` uses rayon's global pool (all cores, or `RAYON_NUM_THREADS`); `Some(1)` runs on
    /// the calling thread; `Some(n)` a pool of `n` threads built for this call.
    pub threads: Option<usize>,
    /// Points per chunk (the unit of parallel work). Results do not depend on it.
    pub chunk_size: usize,
    /// How eigenvectors are written (results do not depend on it).
    pub vector_stores: VectorStores,
    /// Whether the dominant root of a real pair gets its eigenvector (`true`, the default) or NaN (the
    /// array convention of the Python package: a vector only for an oscillatory mode). Set here rather than
    /// after the call so that a large streamed output is not touched twice.
    pub vectors_of_real_pairs: bool,
}

impl Default for BatchOptions {
    fn default() -> Self {
        Self {
            threads: None,
            chunk_size: 4096,
            vector_stores: VectorStores::Auto,
            vectors_of_real_pairs: true,
        }
    }
}

/// How a batch writes its eigenvector outputs (96 bytes per point and mode): the values are the same.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum VectorStores {
    /// [`VectorStores::Streaming`] when the call's vector output is at least [`STREAMING_BYTES`] and
    /// streaming pays on this processor (its instruction set's measured rule), [`VectorStores::Cached`]
    /// otherwise.
    #[default]
    Auto,
    /// Ordinary stores: the vectors end in cache, for a consumer that reads them at once.
    Cached,
    /// Whole 64-byte lines with non-temporal stores (x86-64): written to memory without first being read
    /// and without evicting the caches, about 3x less memory time for an output much larger than the caches
    /// (see `streaming.rs`); a caller that evaluates a large output chunk by chunk says so here.
    Streaming,
}

/// The vector output size from which [`VectorStores::Auto`] streams (public for a caller that decides
/// itself, as the Python binding does for its buffer pool; hidden from the docs as a tuning constant): well above a core's L2 cache, so
/// that a consumer could not have read the vectors from cache anyway.
pub const STREAMING_BYTES: usize = 16 << 20;

impl VectorStores {
    /// Whether an output of `points` eigenvectors is streamed.
    pub fn streams(self, points: usize) -> bool {
        self.streams_bytes(points.saturating_mul(std::mem::size_of::<Eigenvector>()))
    }

    /// Whether an output of `bytes` is streamed.
    pub(super) fn streams_bytes(self, bytes: usize) -> bool {
        match self {
            VectorStores::Auto => bytes >= STREAMING_BYTES && crate::simd::streaming_pays(),
            VectorStores::Cached => false,
            VectorStores::Streaming => true,
        }
    }
}

impl BatchOptions {
    /// Single-threaded, on the calling thread.
    pub fn single_thread() -> Self {
        Self {
            threads: Some(1),
            ..Self::default()
        }
    }
}

/// Counts over a batch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct BatchStats {
    /// Points evaluated.
    pub points: usize,
    /// Points per [`Status`] code (index = code).
    pub by_status: [usize; 5],
    /// Points the fast structured kernel declined that the second tier
    /// ([`crate::exact::structured::solve_polished`]) answered (exact methods only), all reasons.
    pub polished: usize,
    /// Second-tier answers per [`Fallback`] reason of the fast kernel (index = code - 1).
    pub polished_reasons: [usize; 6],
    /// Points solved by the generic 6x6 path (both structured tiers declined; exact methods only), all
    /// reasons.
    pub fallbacks: usize,
    /// Generic fallbacks per [`Fallback`] reason of the fast kernel (index = code - 1).
    pub fallback_reasons: [usize; 6],
}

impl BatchStats {
    pub(super) fn merge(mut self, other: Self) -> Self {
        self.points += other.points;
        self.polished += other.polished;
        self.fallbacks += other.fallbacks;
        for (a, b) in self.polished_reasons.iter_mut().zip(other.polished_reasons) {
            *a += b;
        }
        for (a, b) in self.by_status.iter_mut().zip(other.by_status) {
            *a += b;
        }
        for (a, b) in self.fallback_reasons.iter_mut().zip(other.fallback_reasons) {
            *a += b;
        }
        self
    }

    /// Fraction of points solved by the generic fallback.
    pub fn fallback_rate(&self) -> f64 {
        if self.points == 0 {
            0.0
        } else {
            self.fallbacks as f64 / self.points as f64
        }
    }

    /// Fraction of points the fast kernel declined that the second tier answered.
    pub fn polished_rate(&self) -> f64 {
        if self.points == 0 {
            0.0
        } else {
            self.polished as f64 / self.points as f64
        }
    }

    pub(super) fn count_status(&mut self, out: &ModeOutput) {
        // One vectorized count per code: a histogram's increments of one counter in memory, point after
        // point, chain through store-to-load forwarding (several cycles each).
        // (Counted in bytes over blocks of 255 points, which vectorize 16 or more to an instruction.)
        for (code, c) in self.by_status.iter_mut().enumerate() {
            let code = code as u8;
            *c += out
                .status
                .chunks(255)
                .map(|b| usize::from(b.iter().fold(0u8, |k, &s| k + u8::from(s == code))))
                .sum::<usize>();
        }
    }
}

/// How a chunk writes its eigenvectors (from [`BatchOptions`]).
#[derive(Debug, Clone, Copy)]
pub(super) struct VectorWrite {
    /// Streamed through non-temporal stores ([`VectorStores::Streaming`]).
    pub(super) stream: bool,
    /// [`BatchOptions::vectors_of_real_pairs`].
    pub(super) real_pairs: bool,
}
