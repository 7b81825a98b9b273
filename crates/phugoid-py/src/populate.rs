//! Mapping a fresh output's pages just before a chunk writes them.
//!
//! A fresh output buffer is mapped by the operating system on first write: one page fault per 4 KiB page,
//! each a trap into the kernel that maps and zeroes one page. `madvise(MADV_POPULATE_WRITE)` (Linux 5.14)
//! maps a whole range in one call, the same work without a trap per page. Given for each chunk's part of
//! the output right before the chunk is computed, the freshly zeroed pages are still in cache when the
//! chunk writes them (populating the whole buffer up front would zero it all through memory first, then
//! write it again). Only for buffers that are fresh: the pool's recycled buffers are mapped already.
//!
//! Advice only: where the kernel does not know it (older kernels, other systems) the writes fault as
//! before, and the contents never change (populating maps zero pages, or keeps a page already mapped).
//!
//! `PHUGOID_POPULATE=off` (read once) leaves fresh pages to fault one by one, for measuring both on one
//! machine (`benches/first_call.py --populate on off`).

use std::sync::OnceLock;

/// Whether an output's pages are already mapped (a recycled buffer, a caller's array) or fresh.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pages {
    Mapped,
    Fresh,
}

/// Map the pages that lie wholly inside `buf` when they are fresh. Pages that `buf` shares with its
/// neighbours fault as usual, so no other thread's memory is touched.
pub fn ahead_of_writing<T>(pages: Pages, buf: &mut [T]) {
    #[cfg(target_os = "linux")]
    {
        const PAGE: usize = 4096;
        if pages == Pages::Mapped || !enabled() {
            return;
        }
        let start = buf.as_mut_ptr() as usize;
        let first = start.next_multiple_of(PAGE);
        let end = (start + std::mem::size_of_val(buf)) / PAGE * PAGE;
        if end > first {
            // SAFETY: the range lies inside `buf`, which this function borrows mutably; populating maps
            // the range's pages (zeroed if not yet mapped) and never changes what they hold.
            unsafe {
                libc::madvise(
                    first as *mut libc::c_void,
                    end - first,
                    libc::MADV_POPULATE_WRITE,
                );
            }
        }
    }
    #[cfg(not(target_os = "linux"))]
    let _ = (pages, buf);
}

fn enabled() -> bool {
    static ENABLED: OnceLock<bool> = OnceLock::new();
    *ENABLED.get_or_init(|| std::env::var("PHUGOID_POPULATE").as_deref() != Ok("off"))
}
