//! Batch evaluation over structure-of-arrays inputs: one slice per derivative, one slice per output.
//!
//! This is the entry point of the sweep engine, the CLI's `batch` command and the Python functions. Points
//! are independent: the inputs are cut into chunks, chunks run on rayon's pool, and within a chunk the
//! structured exact solver ([`crate::exact::structured`]) runs as straight-line `f64` code over the chunk
//! (a loop the compiler can vectorize), then any point it does not cover is solved again by the second tier
//! ([`crate::exact::structured::solve_polished`]: 4x4 Schur + Bairstow polish, closed-form vectors) and,
//! where that declines too, by the generic 6x6 path.
//! Results do not depend on the number of threads or on the chunk size: every point is computed by the same
//! code from its own inputs.
//!
//! # Outputs and the NaN convention
//! Each mode is written as its dominant root (see [`crate::Roots::dominant`]): `re`, `im` per unit tau, with
//! `im > 0` for an oscillatory pair (the other root is the conjugate) and `im = 0` for a pair of real roots
//! (`re` is then the larger root). A per-point [`Status`] code (`Status as u8`) says which:
//!
//! | code | name | `re`, `im` | vector |
//! |---|---|---|---|
//! | 0 | [`Status::Oscillatory`] | upper root of the pair | its eigenvector |
//! | 1 | [`Status::Real`] | larger real root, `im = 0` | its eigenvector (exact, unless [`BatchOptions::vectors_of_real_pairs`] is false; NaN for approximations) |
//! | 2 | [`Status::NotApplicable`] | NaN: the approximation does not apply | NaN |
//! | 3 | [`Status::InvalidInput`] | NaN: a derivative is not finite or `rg <= 0` | NaN |
//! | 4 | [`Status::SolverFailed`] | NaN: the generic eigen-solver did not converge | NaN |
//!
//! A NaN in an output therefore always has its reason in `status`. Eigenvectors are normalized as the paper
//! prints them (unit 2-norm, Δζ real and positive), six complex values per point in the order
//! `(v, alpha, q, xi, zeta, theta)`, point after point.

mod approx;
mod approx_lanes;
mod chunk;
mod columns;
mod eigenvalues;
mod kernel_pass;
mod models;
mod options;
mod roots;
mod sensitivity;
mod source;
#[cfg(test)]
mod tests;
mod vector_pass;

pub use approx::{approx_phugoid, approx_sensitivities, phillips_full_phugoid};
pub(crate) use approx_lanes::{pairs_pass, PairOutput};
pub use columns::{DerivativeColumns, ModeOutput};
pub(crate) use eigenvalues::exact_eigenvalues;
pub use models::ModelColumns;
#[doc(hidden)]
pub use options::STREAMING_BYTES;
pub use options::{BatchOptions, BatchStats, VectorStores};
pub use roots::oscillatory_roots;
pub use sensitivity::{exact_sensitivities, SensitivityOutput};

use crate::error::InputError;
use options::VectorWrite;
use rayon::prelude::*;

/// The exact phugoid of every point: structured solver (fast kernel, then the second tier), generic
/// fallback. See the module documentation for the outputs; `stats.polished` counts the points the second
/// tier solved, `stats.fallbacks` those the generic path solved.
///
/// Errors only for slices of unequal lengths (naming the slice); per-point problems are statuses.
pub fn exact_phugoid(
    cols: &DerivativeColumns,
    out: ModeOutput,
    options: &BatchOptions,
) -> Result<BatchStats, InputError> {
    exact_modes(cols, out, None, options)
}

/// The exact phugoid and, optionally, short period of every point (see [`exact_phugoid`]).
pub fn exact_modes(
    cols: &DerivativeColumns,
    phugoid: ModeOutput,
    short_period: Option<ModeOutput>,
    options: &BatchOptions,
) -> Result<BatchStats, InputError> {
    cols.check_uniform()?;
    let n = cols.len();
    phugoid.check(n, "phugoid")?;
    if let Some(sp) = &short_period {
        sp.check(n, "short_period")?;
    }
    let chunk = options.chunk_size.max(1);
    let ph_chunks = phugoid.split(chunk);
    let sp_chunks: Vec<Option<ModeOutput>> = match short_period {
        Some(sp) => sp.split(chunk).into_iter().map(Some).collect(),
        None => (0..ph_chunks.len()).map(|_| None).collect(),
    };
    let jobs: Vec<(usize, ModeOutput, Option<ModeOutput>)> = ph_chunks
        .into_iter()
        .zip(sp_chunks)
        .enumerate()
        .map(|(k, (p, s))| (k * chunk, p, s))
        .collect();
    let how = VectorWrite {
        stream: options.vector_stores.streams(n),
        real_pairs: options.vectors_of_real_pairs,
    };
    let work = |(start, mut ph, mut sp): (usize, ModeOutput, Option<ModeOutput>)| {
        let end = start + ph.re.len();
        chunk::exact_chunk(&cols.range(start, end), &mut ph, sp.as_mut(), how)
    };
    Ok(parallel(jobs, options, work))
}

/// Each of `parts` (consecutive, `chunk` points each but the last) with the index of its first point.
fn with_starts<O>(parts: Vec<O>, chunk: usize) -> Vec<(usize, O)> {
    parts
        .into_iter()
        .enumerate()
        .map(|(k, o)| (k * chunk, o))
        .collect()
}

/// Map `work` over `jobs` on the pool `options` asks for, summing the stats.
fn parallel<J, F>(jobs: Vec<J>, options: &BatchOptions, work: F) -> BatchStats
where
    J: Send,
    F: Fn(J) -> BatchStats + Sync + Send,
{
    let par = |jobs: Vec<J>| {
        jobs.into_par_iter()
            .map(&work)
            .reduce(BatchStats::default, BatchStats::merge)
    };
    match options.threads {
        Some(1) => jobs
            .into_iter()
            .map(&work)
            .fold(BatchStats::default(), BatchStats::merge),
        Some(t) => match rayon::ThreadPoolBuilder::new().num_threads(t).build() {
            Ok(pool) => pool.install(|| par(jobs)),
            // No pool (e.g. threads cannot be spawned here): the global one gives the same results.
            Err(_) => par(jobs),
        },
        None => par(jobs),
    }
}
