//! Buffers for a chunk's roots, kept by each thread between chunks and calls.
//!
//! The core writes the root of every point of a chunk, so these buffers need no zeroing: a fresh zeroed
//! allocation per chunk is a memset of each (and an allocation and a free) that nothing reads.

use std::cell::RefCell;

thread_local! {
    /// This thread's buffers not in use.
    static KEPT: RefCell<Vec<Vec<f64>>> = const { RefCell::new(Vec::new()) };
}

/// `K` buffers of at least `len` values each, taken from this thread's kept ones and given back when
/// dropped. Their values are what was last written there (zeros when new): every value is to be written
/// before it is read.
pub(crate) struct Scratch<const K: usize> {
    bufs: [Vec<f64>; K],
    len: usize,
}

impl<const K: usize> Scratch<K> {
    pub(crate) fn take(len: usize) -> Self {
        let mut bufs: [Vec<f64>; K] =
            KEPT.with(|kept| std::array::from_fn(|_| kept.borrow_mut().pop().unwrap_or_default()));
        for b in &mut bufs {
            if b.len() < len {
                b.resize(len, 0.0);
            }
        }
        Self { bufs, len }
    }

    /// The buffers, `len` values each.
    pub(crate) fn slices(&mut self) -> [&mut [f64]; K] {
        let len = self.len;
        self.bufs.each_mut().map(|b| &mut b[..len])
    }
}

impl<const K: usize> Drop for Scratch<K> {
    fn drop(&mut self) {
        KEPT.with(|kept| {
            kept.borrow_mut()
                .extend(self.bufs.iter_mut().map(std::mem::take))
        });
    }
}
