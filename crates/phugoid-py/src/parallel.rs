//! Rayon over chunks of points, with an optional cap on the number of threads.
//!
//! `threads=None` uses rayon's global pool (sized by `RAYON_NUM_THREADS` or the core count); `threads=k`
//! runs in a pool of exactly `k` threads, built once per `k` and kept, so a Dask worker calling block after
//! block does not spawn threads each time. Every point is computed independently of the chunking, so the
//! results are bit-identical whatever the thread count.

use rayon::prelude::*;
use rayon::{ThreadPool, ThreadPoolBuilder};
use std::collections::HashMap;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, OnceLock};

/// Points per rayon task: large enough that scheduling costs nothing next to the work, small enough to
/// balance two cores on a few thousand points.
pub const CHUNK: usize = 2048;

/// A thread pool of exactly `threads` threads (cached), or `None` for rayon's global pool.
pub fn pool(threads: Option<usize>) -> Result<Option<Arc<ThreadPool>>, String> {
    let Some(k) = threads else { return Ok(None) };
    if k == 0 {
        return Err("threads = 0: expected None or an integer >= 1".into());
    }
    static POOLS: OnceLock<Mutex<HashMap<usize, Arc<ThreadPool>>>> = OnceLock::new();
    let pools = POOLS.get_or_init(|| Mutex::new(HashMap::new()));
    // A poisoned lock only means another thread panicked while inserting; the map is still usable.
    let mut map = pools.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(p) = map.get(&k) {
        return Ok(Some(Arc::clone(p)));
    }
    let p = Arc::new(
        ThreadPoolBuilder::new()
            .num_threads(k)
            .thread_name(|i| format!("phugoid-{i}"))
            .build()
            .map_err(|e| format!("threads = {k}: could not start the thread pool: {e}"))?,
    );
    map.insert(k, Arc::clone(&p));
    Ok(Some(p))
}

/// The pool for an array call: as [`pool`], except that one thread is the calling one (the loops then run
/// serially, with the GIL released): no pool, no hand-off.
pub fn array_pool(threads: Option<usize>) -> Result<Option<Arc<ThreadPool>>, String> {
    let p = pool(threads)?;
    Ok(if threads == Some(1) { None } else { p })
}

/// Run `f` in `pool` (or the global pool).
pub fn install<R: Send>(pool: &Option<Arc<ThreadPool>>, f: impl FnOnce() -> R + Send) -> R {
    match pool {
        Some(p) => p.install(f),
        None => f(),
    }
}

/// One chunk of the three outputs, numbered.
type Chunk<'a, A, B> = (usize, ((&'a mut [A], &'a mut [B]), &'a mut [u8]));

/// Fill three outputs chunk by chunk: `a` (one element per point), `b` (`wb` elements per point, point-major)
/// and the status byte `s`. `f(start, a, b, s)` computes points `start..start + a.len()` and returns the first
/// error `(flat_index, error)` of its chunk. The error returned is the one with the smallest index whatever the
/// scheduling; chunks after an error already found are skipped. `serial` keeps the work on the calling thread.
pub fn for_chunks<A, B, E, F>(
    a: &mut [A],
    b: &mut [B],
    wb: usize,
    s: &mut [u8],
    serial: bool,
    f: F,
) -> Result<(), (usize, E)>
where
    A: Send,
    B: Send,
    E: Send,
    F: Fn(usize, &mut [A], &mut [B], &mut [u8]) -> Result<(), (usize, E)> + Sync,
{
    debug_assert!(wb >= 1 && b.len() == a.len() * wb && s.len() == a.len());
    let first_error = AtomicUsize::new(usize::MAX);
    let run = |(c, ((a, b), s)): Chunk<'_, A, B>| {
        let start = c * CHUNK;
        if start > first_error.load(Ordering::Relaxed) {
            return None;
        }
        f(start, a, b, s).err().inspect(|(i, _)| {
            first_error.fetch_min(*i, Ordering::Relaxed);
        })
    };
    let errors: Vec<(usize, E)> = if serial || a.len() <= CHUNK {
        a.chunks_mut(CHUNK)
            .zip(b.chunks_mut(CHUNK * wb))
            .zip(s.chunks_mut(CHUNK))
            .enumerate()
            .filter_map(run)
            .collect()
    } else {
        a.par_chunks_mut(CHUNK)
            .zip(b.par_chunks_mut(CHUNK * wb))
            .zip(s.par_chunks_mut(CHUNK))
            .enumerate()
            .filter_map(run)
            .collect()
    };
    match errors.into_iter().min_by_key(|(i, _)| *i) {
        Some(e) => Err(e),
        None => Ok(()),
    }
}
