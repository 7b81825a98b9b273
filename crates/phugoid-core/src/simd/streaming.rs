//! Writing a large output front to back with streaming (non-temporal) stores.
//!
//! An ordinary store to memory that is not in cache first reads the line it writes into (read for
//! ownership): writing an output much larger than the caches moves every byte twice. A non-temporal store
//! of a whole 64-byte line goes to memory without that read and without evicting the working set (SSE2
//! `movntpd`, four per line, on 64-byte aligned lines). A line written partly by each kind is slower than
//! either, so [`LineStream`] writes only whole aligned lines this way and the ragged ends with ordinary
//! stores.
//!
//! Only worth it for outputs larger than the caches that are not read again at once: the batch decides
//! ([`crate::batch::VectorStores`]). Elsewhere than x86-64 the stores are ordinary ones.

/// `f64`s per 64-byte cache line.
const LINE: usize = 8;

/// A writer that fills `dst` front to back: [`LineStream::push`] appends values, whole 64-byte aligned
/// lines are written with non-temporal stores, the partial first and last lines with ordinary ones
/// ([`LineStream::finish`] writes what is pending and fences the non-temporal stores, so that whoever
/// reads `dst` after it, on any thread, sees them).
pub(crate) struct LineStream<'a> {
    dst: &'a mut [f64],
    /// Elements of `dst` written so far.
    pos: usize,
    /// Elements before the first 64-byte boundary of `dst` (written with ordinary stores).
    head: usize,
    /// Values pushed but not yet written (fewer than a line; they start at `pos`).
    pending: [f64; LINE],
    pending_len: usize,
}

impl<'a> LineStream<'a> {
    pub(crate) fn new(dst: &'a mut [f64]) -> Self {
        let misalignment = (dst.as_ptr() as usize / std::mem::size_of::<f64>()) % LINE;
        let head = ((LINE - misalignment) % LINE).min(dst.len());
        Self {
            dst,
            pos: 0,
            head,
            pending: [0.0; LINE],
            pending_len: 0,
        }
    }

    /// Append `values` after what was pushed before. Panics if they go past the end of `dst`.
    #[inline(always)]
    pub(crate) fn push(&mut self, values: &[f64]) {
        let mut rest = values;
        // The head, up to the first line boundary.
        while self.pos < self.head && !rest.is_empty() {
            self.dst[self.pos] = rest[0];
            self.pos += 1;
            rest = &rest[1..];
        }
        if rest.is_empty() {
            return;
        }
        // Complete the pending line.
        if self.pending_len > 0 {
            let take = (LINE - self.pending_len).min(rest.len());
            self.pending[self.pending_len..self.pending_len + take].copy_from_slice(&rest[..take]);
            self.pending_len += take;
            rest = &rest[take..];
            if self.pending_len < LINE {
                return;
            }
            let line = self.pending;
            self.line(&line);
            self.pending_len = 0;
        }
        let mut lines = rest.chunks_exact(LINE);
        for line in &mut lines {
            self.line(line);
        }
        let tail = lines.remainder();
        self.pending[..tail.len()].copy_from_slice(tail);
        self.pending_len = tail.len();
    }

    /// [`LineStream::push`] for a block of whole lines' worth of values (`N` a multiple of 8), the form for
    /// a loop that pushes one block per step: the block's offset against the lines (what is pending) is
    /// the same at every push, and each of its eight values is a copy with fixed offsets that stays in
    /// registers (the general push copies a run-time number of values: calls to `memmove`, or stores that
    /// the next line's loads wait for).
    #[inline(always)]
    pub(crate) fn push_block<const N: usize>(&mut self, values: &[f64; N]) {
        const { assert!(N.is_multiple_of(LINE)) };
        if self.pos < self.head {
            // Only the first pushes, until the head is written.
            return self.push(values);
        }
        match self.pending_len {
            0 => self.block_at::<N, 0>(values),
            1 => self.block_at::<N, 1>(values),
            2 => self.block_at::<N, 2>(values),
            3 => self.block_at::<N, 3>(values),
            4 => self.block_at::<N, 4>(values),
            5 => self.block_at::<N, 5>(values),
            6 => self.block_at::<N, 6>(values),
            _ => self.block_at::<N, 7>(values),
        }
    }

    /// [`LineStream::push_block`] with `P` values pending (as many are pending after it).
    #[inline(always)]
    fn block_at<const N: usize, const P: usize>(&mut self, values: &[f64; N]) {
        if P == 0 {
            for line in values.chunks_exact(LINE) {
                self.line(line);
            }
            return;
        }
        let mut first = [0.0; LINE];
        first[..P].copy_from_slice(&self.pending[..P]);
        first[P..].copy_from_slice(&values[..LINE - P]);
        self.line(&first);
        for k in 1..N / LINE {
            self.line(&values[k * LINE - P..(k + 1) * LINE - P]);
        }
        self.pending[..P].copy_from_slice(&values[N - P..]);
    }

    /// One whole line at `pos` (a 64-byte boundary, by construction of `head`).
    #[inline(always)]
    fn line(&mut self, line: &[f64]) {
        let dst = &mut self.dst[self.pos..self.pos + LINE];
        #[cfg(target_arch = "x86_64")]
        {
            use std::arch::x86_64::{_mm_loadu_pd, _mm_stream_pd};
            debug_assert_eq!(dst.as_ptr() as usize % 64, 0);
            for k in 0..LINE / 2 {
                // SAFETY: `dst` and `line` hold LINE elements (slice bounds above); `dst` is 64-byte
                // aligned, so every pair is 16-byte aligned as movntpd requires; SSE2 is part of x86-64.
                unsafe {
                    _mm_stream_pd(
                        dst.as_mut_ptr().add(2 * k),
                        _mm_loadu_pd(line.as_ptr().add(2 * k)),
                    )
                };
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        dst.copy_from_slice(line);
        self.pos += LINE;
    }

    /// The next `N` elements of `dst` (`N` a multiple of 8), taken as written, where they start a whole
    /// 64-byte aligned line with nothing pending: a lane group can then stream its registers there itself
    /// (whole lines, so no line is written partly by each kind of store). `None` elsewhere (the head, a
    /// pending part line, the end of `dst`), and the caller pushes instead.
    #[inline(always)]
    fn whole_lines<const N: usize>(&mut self) -> Option<&mut [f64; N]> {
        const { assert!(N.is_multiple_of(LINE)) };
        if self.pos < self.head || self.pending_len != 0 {
            return None;
        }
        let place: &mut [f64; N] = self.dst.get_mut(self.pos..self.pos + N)?.try_into().ok()?;
        // Holds by construction of `head` (whole lines from it on); tested so that a caller's aligned
        // stores can rely on it.
        if !(place.as_ptr() as usize).is_multiple_of(LINE * std::mem::size_of::<f64>()) {
            return None;
        }
        self.pos += N;
        Some(place)
    }

    /// Write what is pending (ordinary stores) and fence the non-temporal stores. Returns the number of
    /// elements written.
    pub(crate) fn finish(self) -> usize {
        let end = self.pos + self.pending_len;
        self.dst[self.pos..end].copy_from_slice(&self.pending[..self.pending_len]);
        #[cfg(target_arch = "x86_64")]
        // SAFETY: sfence has no preconditions (SSE, part of x86-64).
        unsafe {
            std::arch::x86_64::_mm_sfence()
        };
        end
    }
}

/// Where the next block of a [`BlockWriter`] goes, for a lane group that stores its registers there itself
/// ([`BlockWriter::place`]).
pub(crate) enum Place<'a, const N: usize> {
    /// Write with ordinary stores.
    Cached(&'a mut [f64; N]),
    /// Write with non-temporal stores: the place starts a 64-byte aligned line.
    Streamed(&'a mut [f64; N]),
}

/// A pass's output written front to back, block after block: with ordinary stores (the values end in
/// cache, for a consumer that reads them at once) or through a [`LineStream`]. One place for the choice,
/// so that a pass does not split its output and branch at every block itself.
pub(crate) enum BlockWriter<'a> {
    /// Ordinary stores at `pos`.
    Cached { dst: &'a mut [f64], pos: usize },
    /// Whole lines with non-temporal stores.
    Streamed(LineStream<'a>),
}

impl<'a> BlockWriter<'a> {
    /// A writer over `dst`, streaming if `stream`.
    pub(crate) fn new(dst: &'a mut [f64], stream: bool) -> Self {
        if stream {
            BlockWriter::Streamed(LineStream::new(dst))
        } else {
            BlockWriter::Cached { dst, pos: 0 }
        }
    }

    /// Append a block of whole lines' worth of values ([`LineStream::push_block`]). Panics past the end of
    /// the output.
    #[inline(always)]
    pub(crate) fn push_block<const N: usize>(&mut self, values: &[f64; N]) {
        match self {
            BlockWriter::Cached { dst, pos } => {
                dst[*pos..*pos + N].copy_from_slice(values);
                *pos += N;
            }
            BlockWriter::Streamed(s) => s.push_block(values),
        }
    }

    /// The place of the next `N` values (a multiple of 8), taken as written, for a caller that stores them
    /// there itself, every one of them: cached, or streamed where they start a whole line with nothing
    /// pending. `None` where the caller must push them instead ([`BlockWriter::push_block`]): a streamed
    /// output's head or a pending part line, or past the end.
    #[inline(always)]
    pub(crate) fn place<const N: usize>(&mut self) -> Option<Place<'_, N>> {
        match self {
            BlockWriter::Cached { dst, pos } => {
                let place: &mut [f64; N] = dst.get_mut(*pos..*pos + N)?.try_into().ok()?;
                *pos += N;
                Some(Place::Cached(place))
            }
            BlockWriter::Streamed(s) => s.whole_lines::<N>().map(Place::Streamed),
        }
    }

    /// Write what is pending and fence the non-temporal stores ([`LineStream::finish`]).
    pub(crate) fn finish(self) {
        if let BlockWriter::Streamed(s) = self {
            s.finish();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `backing[offset..offset + total]` holds 0, 1, 2, ... in order and every other element is still -1.
    fn check_written(backing: &[f64], offset: usize, total: usize, case: &str) {
        for (i, &x) in backing.iter().enumerate() {
            let expected = if (offset..offset + total).contains(&i) {
                (i - offset) as f64
            } else {
                -1.0
            };
            assert_eq!(x, expected, "{case}, at {i}");
        }
    }

    /// Blocks of whole lines' worth of values, after a push of any size, at every offset of the destination:
    /// the same values as the general push, nothing outside the range touched.
    #[test]
    fn blocks_write_in_order_at_any_alignment() {
        let mut backing = vec![-1.0; 600];
        for offset in 0..LINE {
            for lead in [0, 1, 3, 7, 8, 13] {
                for blocks in [0, 1, 5] {
                    backing.fill(-1.0);
                    let total = lead + 48 * blocks + 16 * blocks + 3;
                    let dst = &mut backing[offset..offset + total];
                    let mut s = LineStream::new(dst);
                    let values: Vec<f64> = (0..total).map(|i| i as f64).collect();
                    s.push(&values[..lead]);
                    let mut at = lead;
                    for _ in 0..blocks {
                        let block: [f64; 48] = std::array::from_fn(|k| values[at + k]);
                        s.push_block(&block);
                        at += 48;
                        let block: [f64; 16] = std::array::from_fn(|k| values[at + k]);
                        s.push_block(&block);
                        at += 16;
                    }
                    s.push(&values[at..]);
                    assert_eq!(s.finish(), total);
                    let case = format!("offset {offset}, lead {lead}, blocks {blocks}");
                    check_written(&backing, offset, total, &case);
                }
            }
        }
    }

    /// Blocks written through `place` where it gives one (else pushed), after a push of any size, at every
    /// offset of the destination, cached and streamed: the values in order, nothing outside the range
    /// touched; a cached place always given, a streamed one always at a line boundary, and given exactly
    /// where the values before it end on a line boundary (then for every block).
    #[test]
    fn places_write_in_order_at_any_alignment() {
        let mut backing = vec![-1.0; 700];
        for offset in 0..LINE {
            for lead in [0, 1, 3, 7, 8, 13] {
                for stream in [false, true] {
                    backing.fill(-1.0);
                    let blocks = 6;
                    let total = lead + 48 * blocks + 5;
                    let dst = &mut backing[offset..offset + total];
                    let misaligned = (dst.as_ptr() as usize / std::mem::size_of::<f64>()) % LINE;
                    let on_lines = (misaligned + lead).is_multiple_of(LINE);
                    let mut w = BlockWriter::new(dst, stream);
                    let values: Vec<f64> = (0..total).map(|i| i as f64).collect();
                    if let BlockWriter::Streamed(s) = &mut w {
                        s.push(&values[..lead]);
                    } else if let BlockWriter::Cached { dst, pos } = &mut w {
                        dst[..lead].copy_from_slice(&values[..lead]);
                        *pos = lead;
                    }
                    let mut at = lead;
                    let mut placed = 0;
                    for _ in 0..blocks {
                        let block: [f64; 48] = std::array::from_fn(|k| values[at + k]);
                        match w.place::<48>() {
                            Some(Place::Cached(p)) => {
                                assert!(!stream);
                                *p = block;
                                placed += 1;
                            }
                            Some(Place::Streamed(p)) => {
                                assert!(stream);
                                assert!((p.as_ptr() as usize).is_multiple_of(64));
                                *p = block;
                                placed += 1;
                            }
                            None => w.push_block(&block),
                        }
                        at += 48;
                    }
                    let expected = if !stream || on_lines { blocks } else { 0 };
                    assert_eq!(
                        placed, expected,
                        "offset {offset}, lead {lead}, stream {stream}"
                    );
                    match w {
                        BlockWriter::Streamed(mut s) => {
                            s.push(&values[at..]);
                            assert_eq!(s.finish(), total);
                        }
                        BlockWriter::Cached { dst, pos } => {
                            dst[pos..].copy_from_slice(&values[at..]);
                        }
                    }
                    let case = format!("offset {offset}, lead {lead}, stream {stream}");
                    check_written(&backing, offset, total, &case);
                }
            }
        }
    }

    /// Every offset of the destination against a line, every push size: the values land in order, nothing
    /// before or after the written range is touched.
    #[test]
    fn writes_in_order_at_any_alignment_and_push_size() {
        let mut backing = vec![-1.0; 400];
        for offset in 0..LINE {
            for push in [1, 3, 8, 12, 48, 50] {
                for total in [0, 5, 64, 191, 300] {
                    backing.fill(-1.0);
                    let dst = &mut backing[offset..offset + total];
                    let mut s = LineStream::new(dst);
                    let values: Vec<f64> = (0..total).map(|i| i as f64).collect();
                    for block in values.chunks(push) {
                        s.push(block);
                    }
                    assert_eq!(s.finish(), total);
                    let case = format!("offset {offset}, push {push}, total {total}");
                    check_written(&backing, offset, total, &case);
                }
            }
        }
    }
}
