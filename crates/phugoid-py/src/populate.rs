//! Mapping a fresh output's pages ahead of the chunks that write them.
//!
//! A fresh output buffer is mapped by the operating system on first write: one page fault per 4 KiB page,
//! each a trap into the kernel that maps and zeroes one page. `madvise(MADV_POPULATE_WRITE)` (Linux 5.14)
//! maps a whole range in one call, the same work without a trap per page. Given for each chunk's part of
//! the output right before the chunk is computed, the freshly zeroed pages are still in cache when the
//! chunk writes them (populating the whole buffer up front would zero it all through memory first, then
//! write it again). Only for buffers that are fresh: the pool's recycled buffers are mapped already, and a
//! caller's `out=` array is mapped where a chunk finds its first page not resident yet (`mincore`).
//!
//! Even in one call per chunk, mapping costs about as much as computing the chunk (the kernel's work per
//! page: allocating, zeroing, accounting it; in a virtual machine, the host backing it too). So a serial
//! call with a large fresh output, on a machine with a second processor, has a helper thread map chunks
//! ahead of the calling thread, which computes them in order, each chunk mapped by whichever thread takes
//! it first ([`ChunkPages::alongside`]). Why ahead, in order, and not from the last chunk backwards: the
//! helper is then busy until the end (where mapping is the slower of the two, the calling thread catches up
//! and maps every few chunks itself), so the call costs about half the sum of computing and mapping; from
//! the back, the helper stops where the two meet, and the calling thread computes the rest alone. The
//! helper only maps memory; every value is computed by the calling thread.
//!
//! Advice only: where the kernel does not know it (older kernels, other systems) the writes fault as
//! before, and the contents never change (populating maps zero pages, or keeps a page already mapped).
//!
//! `PHUGOID_POPULATE` (read once) chooses, for measuring them on one machine (`benches/first_call.py
//! --populate`): `on` (the default) as above, `chunk` each chunk mapping its own pages only, `off` fresh
//! pages faulting one by one.

use std::sync::atomic::{AtomicBool, AtomicU8, Ordering};
use std::sync::OnceLock;

/// Whether an output's pages are already mapped (a recycled buffer), fresh, or either (a caller's array:
/// reused call after call, or just made by `numpy.empty`), which each chunk then finds out for its own part.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pages {
    Mapped,
    Fresh,
    Unknown,
}

/// Fresh outputs below this (2048 pages, a few milliseconds of mapping) are left to their chunks, so that a
/// small call never starts a thread.
const MIN_HELPED_BYTES: usize = 8 << 20;

const PAGE: usize = 4096;

/// How fresh pages are mapped (`PHUGOID_POPULATE`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Populate {
    /// Each chunk's pages, by a helper thread where that applies, else by the chunk.
    Helped,
    /// Each chunk's pages, by the chunk.
    Chunk,
    /// None: a fault per page.
    Off,
}

fn setting() -> Populate {
    static SETTING: OnceLock<Populate> = OnceLock::new();
    *SETTING.get_or_init(|| match std::env::var("PHUGOID_POPULATE").as_deref() {
        Ok("off") => Populate::Off,
        Ok("chunk") => Populate::Chunk,
        _ => Populate::Helped,
    })
}

/// Who took a chunk's share of the pages ([`ChunkPages`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
enum Taker {
    Nobody = 0,
    Chunk = 1,
    Helper = 2,
}

/// One output buffer's bytes, as addresses (the buffer itself is borrowed by the chunks that write it).
#[derive(Clone, Copy)]
struct Region {
    start: usize,
    bytes: usize,
    bytes_per_chunk: usize,
    /// Fresh for certain; else ([`Pages::Unknown`]) a chunk's part is mapped only where its first whole
    /// page is not resident yet.
    known_fresh: bool,
}

/// The fresh outputs of one call, chunk by chunk: a chunk's share is the pages wholly inside its part of
/// each fresh buffer (pages it shares with a neighbouring chunk fault as usual, so that mapping one
/// chunk's share never waits on another's).
pub struct ChunkPages {
    regions: Vec<Region>,
    /// Who took chunk `k`'s share (to map it: once taken, mapped or being mapped), as a [`Taker`].
    taken: Vec<AtomicU8>,
    /// Set once the call's computation has ended: the helper stops.
    done: AtomicBool,
}

impl ChunkPages {
    /// The fresh ones of `outputs`, each `(pages, buffer, elements per point)`, for chunks of `chunk`
    /// points over `n` points.
    pub fn new<T>(outputs: &[(Pages, Option<&[T]>, usize)], chunk: usize, n: usize) -> Self {
        let regions: Vec<Region> = if setting() == Populate::Off {
            Vec::new()
        } else {
            outputs
                .iter()
                .filter_map(|&(pages, buf, per_point)| match (pages, buf) {
                    (Pages::Fresh | Pages::Unknown, Some(buf)) => Some(Region {
                        start: buf.as_ptr() as usize,
                        bytes: std::mem::size_of_val(buf),
                        bytes_per_chunk: chunk * per_point * std::mem::size_of::<T>(),
                        known_fresh: pages == Pages::Fresh,
                    }),
                    _ => None,
                })
                .collect()
        };
        let chunks = if regions.is_empty() {
            0
        } else {
            n.div_ceil(chunk.max(1))
        };
        Self {
            regions,
            taken: (0..chunks)
                .map(|_| AtomicU8::new(Taker::Nobody as u8))
                .collect(),
            done: AtomicBool::new(false),
        }
    }

    /// Map chunk `k`'s share unless a thread has taken it: called by the chunk before it writes.
    pub fn before_chunk(&self, k: usize) {
        if self.take(k, Taker::Chunk) {
            self.map(k);
        }
    }

    /// Take chunk `k`'s share for `who` if nobody has: whether `who` now maps it.
    fn take(&self, k: usize, who: Taker) -> bool {
        self.taken.get(k).is_some_and(|t| {
            t.compare_exchange(
                Taker::Nobody as u8,
                who as u8,
                Ordering::Relaxed,
                Ordering::Relaxed,
            )
            .is_ok()
        })
    }

    /// Run `compute` (the call's chunks in order, each calling [`before_chunk`](Self::before_chunk)) with a
    /// helper thread mapping the chunks after the first, in order, those `compute` has not taken yet, when
    /// the call is `serial`, its fresh output large and a second processor present (else the chunks map
    /// their own). The helper stops at the last chunk, or when `compute` returns, and is joined before this
    /// returns.
    pub fn alongside<R: Send>(&self, serial: bool, compute: impl FnOnce() -> R + Send) -> R {
        let fresh: usize = self.regions.iter().map(|r| r.bytes).sum();
        let helped = serial
            && setting() == Populate::Helped
            && fresh >= MIN_HELPED_BYTES
            && std::thread::available_parallelism().is_ok_and(|p| p.get() >= 2);
        if !helped {
            return compute();
        }
        std::thread::scope(|scope| {
            let helper = std::thread::Builder::new()
                .name("phugoid-pages".into())
                .spawn_scoped(scope, || {
                    // (The first chunk is the calling thread's: it needs it at once.)
                    for k in 1..self.taken.len() {
                        if self.done.load(Ordering::Relaxed) {
                            break;
                        }
                        if self.take(k, Taker::Helper) {
                            self.map(k);
                        }
                    }
                });
            let result = compute();
            self.done.store(true, Ordering::Relaxed);
            // A helper that could not be started leaves every chunk to map its own pages.
            if let Ok(h) = helper {
                // The helper only maps memory; a panic there (none is possible short of a bug) changes no
                // value, so the result stands.
                let _ = h.join();
            }
            result
        })
    }

    /// Map chunk `k`'s share of every buffer: its whole pages, where the buffer is fresh or (a caller's
    /// array) its first page is not resident yet.
    fn map(&self, k: usize) {
        for r in &self.regions {
            let from = r.start + k * r.bytes_per_chunk;
            let to = (from + r.bytes_per_chunk).min(r.start + r.bytes);
            // The pages wholly inside the chunk's part (shared pages fault as usual).
            let (first, last) = (from.next_multiple_of(PAGE), to / PAGE * PAGE);
            if last > first && (r.known_fresh || !resident(first)) {
                populate(first, last);
            }
        }
    }
}

/// Whether the page at `page` is resident (`mincore`): a reused array's part is, a fresh one's is not (its
/// pages are mapped together, so one page tells). `true` where the system cannot tell: nothing is then
/// mapped ahead.
fn resident(page: usize) -> bool {
    #[cfg(target_os = "linux")]
    {
        let mut resident = 0u8;
        // SAFETY: one page of a buffer the call owns; `mincore` writes one byte per page into `resident`.
        let rc = unsafe { libc::mincore(page as *mut libc::c_void, PAGE, &mut resident) };
        rc != 0 || resident & 1 == 1
    }
    #[cfg(not(target_os = "linux"))]
    {
        let _ = page;
        true
    }
}

/// Map the whole pages `[first, last)` (page-aligned, `first < last`).
fn populate(first: usize, last: usize) {
    #[cfg(target_os = "linux")]
    // SAFETY: the range lies inside a buffer the call owns for as long as it runs (the helper is joined
    // before the call returns). Populating maps the range's pages (zeroed if not yet mapped) and never
    // changes what they hold, so it may run while the chunk that owns them writes them. An error (an older
    // kernel) only leaves the pages to fault.
    unsafe {
        libc::madvise(
            first as *mut libc::c_void,
            last - first,
            libc::MADV_POPULATE_WRITE,
        );
    }
    #[cfg(not(target_os = "linux"))]
    let _ = (first, last);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Chunks of 64 KiB of eight-byte values; 16 MiB in all, above [`MIN_HELPED_BYTES`].
    const CHUNK: usize = 8192;
    const CHUNKS: usize = 256;

    /// A fresh anonymous mapping of `bytes` (never touched), unmapped on drop.
    struct Fresh {
        ptr: *mut u64,
        bytes: usize,
    }

    impl Fresh {
        fn new(bytes: usize) -> Self {
            // SAFETY: a new private anonymous mapping; checked below.
            let ptr = unsafe {
                libc::mmap(
                    std::ptr::null_mut(),
                    bytes,
                    libc::PROT_READ | libc::PROT_WRITE,
                    libc::MAP_PRIVATE | libc::MAP_ANONYMOUS,
                    -1,
                    0,
                )
            };
            assert_ne!(ptr, libc::MAP_FAILED);
            Self {
                ptr: ptr.cast(),
                bytes,
            }
        }

        fn values(&self) -> &[u64] {
            // SAFETY: the mapping holds `bytes` zero bytes, readable, and lives as long as `self`.
            unsafe { std::slice::from_raw_parts(self.ptr, self.bytes / 8) }
        }

        /// Whether each page is resident (`mincore`).
        fn resident(&self) -> Vec<bool> {
            let mut pages = vec![0u8; self.bytes.div_ceil(PAGE)];
            // SAFETY: `pages` has one byte per page of the mapping.
            let rc = unsafe { libc::mincore(self.ptr.cast(), self.bytes, pages.as_mut_ptr()) };
            assert_eq!(rc, 0);
            pages.iter().map(|p| p & 1 == 1).collect()
        }
    }

    impl Drop for Fresh {
        fn drop(&mut self) {
            // SAFETY: the mapping made in `new`, no longer borrowed.
            unsafe { libc::munmap(self.ptr.cast(), self.bytes) };
        }
    }

    fn takers(pages: &ChunkPages) -> Vec<u8> {
        pages
            .taken
            .iter()
            .map(|t| t.load(Ordering::Relaxed))
            .collect()
    }

    #[test]
    fn every_chunk_is_mapped_once_by_the_chunk_or_ahead_of_it_by_the_helper() {
        if setting() != Populate::Helped {
            return;
        }
        let buf = Fresh::new(CHUNK * CHUNKS * 8);
        let pages = ChunkPages::new(
            &[(Pages::Fresh, Some(buf.values()), 1)],
            CHUNK,
            CHUNK * CHUNKS,
        );
        (0..CHUNKS).for_each(|k| pages.before_chunk(k));
        let taken = takers(&pages);
        assert!(
            taken.iter().all(|&t| t == Taker::Chunk as u8),
            "no helper outside alongside"
        );

        let buf = Fresh::new(CHUNK * CHUNKS * 8);
        assert!(buf.resident().iter().all(|&r| !r), "a fresh mapping");
        let pages = ChunkPages::new(
            &[(Pages::Fresh, Some(buf.values()), 1)],
            CHUNK,
            CHUNK * CHUNKS,
        );
        pages.alongside(true, || {
            for k in 0..CHUNKS {
                pages.before_chunk(k);
                std::thread::sleep(std::time::Duration::from_micros(200));
            }
        });
        let taken = takers(&pages);
        let helped = taken.iter().filter(|&&t| t == Taker::Helper as u8).count();
        let two = std::thread::available_parallelism().is_ok_and(|p| p.get() >= 2);
        if two {
            assert!(helped > 0, "the helper took no chunk: {taken:?}");
        } else {
            assert_eq!(helped, 0);
        }
        // The first chunk is the calling thread's; every chunk was taken by one of the two.
        assert_eq!(taken[0], Taker::Chunk as u8);
        assert!(taken.iter().all(|&t| t != Taker::Nobody as u8));
        // Every page is mapped, and still zero.
        assert!(buf.resident().iter().all(|&r| r));
        assert!(buf.values().iter().all(|&v| v == 0));
    }

    #[test]
    fn nothing_is_mapped_for_buffers_already_mapped_or_small_serial_calls() {
        let buf = Fresh::new(CHUNK * CHUNKS * 8);
        let pages = ChunkPages::new(
            &[(Pages::Mapped, Some(buf.values()), 1)],
            CHUNK,
            CHUNK * CHUNKS,
        );
        pages.alongside(true, || (0..CHUNKS).for_each(|k| pages.before_chunk(k)));
        assert!(buf.resident().iter().all(|&r| !r));
        // Below the helper's threshold, each chunk maps its own share (the helper would not pay).
        let small = CHUNK * 8;
        let buf = Fresh::new(small * 8);
        let pages = ChunkPages::new(&[(Pages::Fresh, Some(buf.values()), 1)], CHUNK, small);
        pages.alongside(true, || (0..8).for_each(|k| pages.before_chunk(k)));
        if setting() != Populate::Off {
            assert!(takers(&pages).iter().all(|&t| t == Taker::Chunk as u8));
            assert!(buf.resident().iter().all(|&r| r));
        }
    }

    #[test]
    fn a_callers_buffer_is_mapped_where_it_is_not_resident_yet() {
        if setting() == Populate::Off {
            return;
        }
        // The first half written (resident), the second never touched.
        let buf = Fresh::new(CHUNK * CHUNKS * 8);
        let half = CHUNK * CHUNKS / 2;
        // SAFETY: the first half of the mapping, written before any other borrow of it.
        unsafe { std::slice::from_raw_parts_mut(buf.ptr, half).fill(7) };
        let resident = buf.resident();
        assert!(resident[..resident.len() / 2].iter().all(|&r| r));
        assert!(resident[resident.len() / 2..].iter().all(|&r| !r));
        let pages = ChunkPages::new(
            &[(Pages::Unknown, Some(buf.values()), 1)],
            CHUNK,
            CHUNK * CHUNKS,
        );
        pages.alongside(true, || (0..CHUNKS).for_each(|k| pages.before_chunk(k)));
        assert!(buf.resident().iter().all(|&r| r));
        // What was written is kept; the rest is zero.
        assert!(buf.values()[..half].iter().all(|&v| v == 7));
        assert!(buf.values()[half..].iter().all(|&v| v == 0));
    }

    #[test]
    fn a_chunk_maps_only_the_pages_wholly_inside_it() {
        if setting() == Populate::Off {
            return;
        }
        // Chunks of 1.5 pages: every other page boundary falls inside a chunk.
        let values_per_chunk = 3 * PAGE / 2 / 8;
        let buf = Fresh::new(8 * PAGE);
        let pages = ChunkPages::new(
            &[(Pages::Fresh, Some(buf.values()), 1)],
            values_per_chunk,
            PAGE,
        );
        pages.before_chunk(0);
        // Chunk 0 is bytes [0, 1.5 pages): page 0 only.
        assert_eq!(buf.resident()[..3], [true, false, false]);
        pages.before_chunk(1);
        // Chunk 1 is [1.5, 3) pages: page 2; page 1 is shared and left to fault.
        assert_eq!(buf.resident()[..4], [true, false, true, false]);
    }
}
