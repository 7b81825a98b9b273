//! Recycled output buffers for the large complex arrays the batch functions return.
//!
//! A fresh output is fresh memory: the operating system maps and zeroes every page on its first write,
//! which for a large `exact` call (96 bytes of vectors per point) is a large share of the call's time
//! (`clear_page` in a profile; benches/README.md has the measurement). When numpy frees a returned array, its buffer comes
//! back here instead of to the allocator, and the next call of the same size writes into it: pages already
//! mapped. Bounded by [`limit`] (default [`DEFAULT_LIMIT`]); `buffer_pool(0)` in Python frees what is held
//! and turns reuse off. Buffers below [`MIN_BYTES`] are not pooled (the allocator recycles those itself).
//!
//! A buffer is handed out only when nothing refers to it: the array's base object ([`Recycled`]) owns it
//! and gives it back when numpy drops the last array or view of it. Every element of a reused buffer is
//! overwritten by the call before the array is returned (the batch writes every output element).
//!
//! A large buffer's values start on a 64-byte boundary ([`Buffer`]): the batch then streams whole cache
//! lines of eigenvectors straight from its registers, where a buffer as the allocator places it (16 bytes
//! past a page for a large `malloc`) puts every block of vectors across lines and through a copy.

use crate::populate::Pages;
use numpy::ndarray::{ArrayViewD, IxDyn};
use numpy::PyArrayDyn;
use phugoid_core::Complex64;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// Bytes of freed buffers kept for reuse unless Python sets another limit.
pub const DEFAULT_LIMIT: usize = 256 << 20;

/// Buffers smaller than this are allocated and freed as usual.
pub const MIN_BYTES: usize = 1 << 20;

static LIMIT: AtomicUsize = AtomicUsize::new(DEFAULT_LIMIT);
static FREE: Mutex<Vec<Buffer>> = Mutex::new(Vec::new());

/// Where a large buffer's values start: a multiple of this many bytes (a cache line).
const ALIGN: usize = 64;

/// The elements a large buffer holds beyond its values, so that they can start on an [`ALIGN`] boundary.
const SLACK: usize = ALIGN / std::mem::size_of::<Complex64>() - 1;

/// An output buffer: `len` values from `start` of `vec`, 64-byte aligned where the buffer is large (a small
/// one is the whole `vec`).
#[derive(Default)]
pub struct Buffer {
    vec: Vec<Complex64>,
    start: usize,
    len: usize,
}

impl Buffer {
    /// `n` zeros, starting on an [`ALIGN`] boundary when at least [`MIN_BYTES`] (where the allocator's
    /// alignment allows: else at the allocation's start).
    fn zeroed(n: usize) -> Self {
        if n * std::mem::size_of::<Complex64>() < MIN_BYTES {
            return Self::from(bytemuck::zeroed_vec(n));
        }
        let vec: Vec<Complex64> = bytemuck::zeroed_vec(n + SLACK);
        let start = (0..=SLACK)
            .find(|&k| (vec[k..].as_ptr() as usize).is_multiple_of(ALIGN))
            .unwrap_or(0);
        Self { vec, start, len: n }
    }

    fn bytes(&self) -> usize {
        self.len * std::mem::size_of::<Complex64>()
    }

    /// The values as a vector of their own (the allocation itself where the buffer is all of it).
    fn into_vec(self) -> Vec<Complex64> {
        if self.start == 0 && self.len == self.vec.len() {
            self.vec
        } else {
            self.vec[self.start..self.start + self.len].to_vec()
        }
    }
}

impl From<Vec<Complex64>> for Buffer {
    fn from(vec: Vec<Complex64>) -> Self {
        let len = vec.len();
        Self { vec, start: 0, len }
    }
}

impl std::ops::Deref for Buffer {
    type Target = [Complex64];
    fn deref(&self) -> &[Complex64] {
        &self.vec[self.start..self.start + self.len]
    }
}

impl std::ops::DerefMut for Buffer {
    fn deref_mut(&mut self) -> &mut [Complex64] {
        &mut self.vec[self.start..self.start + self.len]
    }
}

/// The free buffers (a poisoned lock still holds valid buffers: only pushes and removals happen under it).
fn free() -> std::sync::MutexGuard<'static, Vec<Buffer>> {
    FREE.lock().unwrap_or_else(|e| e.into_inner())
}

/// A buffer of `n` values: a freed one of that length if there is one, else a new zeroed one (mapped
/// lazily by the operating system) passed to `fresh`; with which of the two it is.
pub fn take(n: usize, fresh: impl FnOnce(&mut [Complex64])) -> (Buffer, Pages) {
    {
        let mut held = free();
        if let Some(k) = held.iter().position(|v| v.len == n) {
            return (held.swap_remove(k), Pages::Mapped);
        }
    }
    let mut v = Buffer::zeroed(n);
    fresh(&mut v);
    (v, Pages::Fresh)
}

/// Keep `v` for reuse if it is large enough and the limit allows, else free it.
fn give(v: Buffer) {
    let b = v.bytes();
    if b < MIN_BYTES {
        return;
    }
    let mut held = free();
    let total: usize = held.iter().map(Buffer::bytes).sum();
    if total + b <= LIMIT.load(Ordering::Relaxed) {
        held.push(v);
    }
}

/// Set the limit (`Some`) and return `(limit, bytes held)`; a limit below what is held frees buffers,
/// largest first, until it is met.
pub fn configure(limit: Option<usize>) -> (usize, usize) {
    let mut held = free();
    if let Some(l) = limit {
        LIMIT.store(l, Ordering::Relaxed);
        held.sort_by_key(|v| v.len);
        while held.iter().map(Buffer::bytes).sum::<usize>() > l {
            held.pop();
        }
    }
    (
        LIMIT.load(Ordering::Relaxed),
        held.iter().map(Buffer::bytes).sum(),
    )
}

/// The base object of a pooled array: owns the buffer (its allocation as raw parts, so that nothing in Rust
/// refers to the memory numpy reads and writes, and where its values start) and gives it back to the pool
/// when dropped.
#[pyclass(frozen, module = "phugoid._phugoid")]
pub struct Recycled {
    ptr: *mut Complex64,
    len: usize,
    cap: usize,
    start: usize,
    values: usize,
}

// SAFETY: `Recycled` is the sole owner of its buffer (a `Vec<Complex64>`, which is Send and Sync); Rust never
// reads or writes the memory through it, only rebuilds the Vec in `drop`.
unsafe impl Send for Recycled {}
// SAFETY: as above; no method gives access to the buffer.
unsafe impl Sync for Recycled {}

impl Drop for Recycled {
    fn drop(&mut self) {
        // SAFETY: the raw parts come from a Vec in `array` (ManuallyDrop, never used again), and this is
        // the one place they are turned back into it; numpy dropped its last array or view of the buffer
        // before dropping its base object.
        let vec = unsafe { Vec::from_raw_parts(self.ptr, self.len, self.cap) };
        give(Buffer {
            vec,
            start: self.start,
            len: self.values,
        });
    }
}

/// `b`'s values as a numpy array of `shape` (C order, `shape` multiplying to their number) whose base
/// object returns the buffer to the pool; small buffers as an ordinary array.
pub fn array<'py>(
    py: Python<'py>,
    b: Buffer,
    shape: &[usize],
) -> PyResult<Bound<'py, PyArrayDyn<Complex64>>> {
    if b.bytes() < MIN_BYTES || shape.iter().product::<usize>() != b.len {
        return crate::output(py, b.into_vec(), shape);
    }
    let (start, values) = (b.start, b.len);
    let mut v = std::mem::ManuallyDrop::new(b.vec);
    let (ptr, len, cap) = (v.as_mut_ptr(), v.len(), v.capacity());
    // If the object cannot be created, dropping it (inside `Bound::new`) returns the buffer.
    let owner = Bound::new(
        py,
        Recycled {
            ptr,
            len,
            cap,
            start,
            values,
        },
    )?;
    // SAFETY: `start + values <= len` (a `Buffer`'s values lie in its vector), so `ptr + start` is valid
    // and aligned for the `values` elements, which `shape` (C order) covers exactly, and stays valid while
    // `owner` lives; numpy keeps `owner` alive as the array's base object for as long as the array or any
    // view of it exists.
    let view =
        unsafe { ArrayViewD::from_shape_ptr(IxDyn(shape), ptr.add(start) as *const Complex64) };
    // SAFETY: as above: `owner` owns the memory `view` describes and does not move or free it while alive.
    Ok(unsafe { PyArrayDyn::borrow_from_array(&view, owner.into_any()) })
}
