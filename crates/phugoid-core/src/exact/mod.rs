//! The exact solution of Eq. (1): all six eigenvalues, the phugoid and short-period pairs, their eigenvectors.
//!
//! Two solvers, one answer:
//! - [`structured`]: the characteristic quartic of the 4x4 block in closed form, its phugoid factor by
//!   Bairstow's iteration from the low-frequency quadratic, the short period by deflation, eigenvectors in
//!   closed form. Tens of times faster, and it reports a [`Fallback`] reason wherever a case is outside
//!   what it covers.
//! - [`generic`]: nalgebra's real Schur decomposition and a complex-SVD null vector, making no use of the
//!   structure; the reference the structured solver is tested against, and its fallback.
//!
//! [`solve`] runs in three tiers, each only where the one before declines:
//! 1. the fast structured kernel (straight-line Bairstow iteration, [`structured::solve`]);
//! 2. [`structured::solve_polished`]: all four roots of the quartic from the Schur decomposition of the
//!    balanced 4x4 block, each quadratic factor polished by Bairstow's method on the closed-form quartic
//!    (quadratically convergent even at a double root, so a nearly critically damped phugoid is solved to
//!    rounding where the 6x6 Schur leaves about 1e-10), the closed-form eigenvectors; it checks the factors
//!    multiply back to the quartic and each root's residual is at rounding level, else declines;
//! 3. the generic 6x6 path.
//!
//! So it is never less accurate than the generic path; [`solve_with_path`] also says which tier answered.
//!
//! Identification is the same on both paths: two roots at zero are the rigid-body modes (Δξ and Δζ feed
//! nothing back); of the two remaining pairs the phugoid is the one with the lower undamped natural
//! frequency `sqrt(|lambda_1 lambda_2|)` (see [`identify_modes`]).

#[cfg(target_arch = "x86_64")]
pub(crate) mod avx512;
pub mod generic;
pub mod structured;

pub use generic::{eigenvalues, identify_modes, identify_pairs, null_vector};
pub use structured::Fallback;

use crate::error::Error;
use crate::mode::ModeSolution;
use crate::Derivatives;
use num_complex::Complex64;

/// The exact solution of Eq. (1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExactSolution {
    /// All six eigenvalues per unit tau: `[rigid, rigid, phugoid pair, short-period pair]` with each pair
    /// ordered as [`crate::Roots::both`] gives it. The structured path gives the rigid pair as exact zeros,
    /// the generic one as what the Schur decomposition leaves (about 1e-15).
    pub eigenvalues: [Complex64; 6],
    /// The phugoid pair and its eigenvector.
    pub phugoid: ModeSolution,
    /// The short-period pair and its eigenvector.
    pub short_period: ModeSolution,
}

/// Which solver answered.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Path {
    /// The structured solver (the fast kernel).
    Structured,
    /// The second tier ([`structured::solve_polished`]: 4x4 Schur + Bairstow polish + closed-form
    /// vectors), because the fast kernel did not apply for this reason.
    Polished(Fallback),
    /// The generic solver, because the fast kernel did not apply for this reason and the second tier
    /// declined too.
    Fallback(Fallback),
}

/// The exact solution of Eq. (1): structured, with the generic path as fallback.
///
/// Errors: a derivative not finite or `rg <= 0` ([`crate::InputError`] naming the field), or the generic
/// eigen-solver not converging.
pub fn solve(d: &Derivatives) -> Result<ExactSolution, Error> {
    solve_with_path(d).map(|(solution, _)| solution)
}

/// [`solve`], and which solver answered (for fallback statistics).
pub fn solve_with_path(d: &Derivatives) -> Result<(ExactSolution, Path), Error> {
    // The cheap test first; `validate` (which formats field names) only to name what is wrong.
    let valid = d.to_array().iter().all(|x| x.is_finite()) && d.rg > 0.0;
    if !valid {
        d.validate()?;
    }
    match structured::solve(d) {
        Ok(solution) => Ok((solution, Path::Structured)),
        Err(reason) => match structured::solve_polished(d) {
            Some(solution) => Ok((solution, Path::Polished(reason))),
            None => generic::solve(d).map(|s| (s, Path::Fallback(reason))),
        },
    }
}

/// The generic path alone (nalgebra Schur + SVD null vectors): the reference.
pub fn solve_generic(d: &Derivatives) -> Result<ExactSolution, Error> {
    generic::solve(d)
}
