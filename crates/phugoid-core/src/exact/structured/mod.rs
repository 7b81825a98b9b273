//! The structured exact solution of Eq. (1): the characteristic quartic in closed form, its phugoid factor
//! by Bairstow's iteration from the low-frequency quadratic, the short period by deflation, the
//! eigenvectors in closed form.
//!
//! # The structure used
//! In Eq. (1) the positions Δξ and Δζ feed nothing back (columns 4 and 5 of the matrix are zero), so
//! `det(lambda I - A) = lambda^2 P(lambda)`: two rigid-body roots at zero exactly and the quartic
//! `P(lambda) = det(lambda I - B)` of the 4x4 block `B` in `(v, alpha, q, theta)`. Expanding along the row
//! `theta' = q` gives, with `s = R_z,alpha + R_M,q` and `p = R_z,alpha R_M,q - R_M,alpha`,
//!
//! ```text
//! P(lambda) = lambda [(lambda - R_x) D(lambda) - R_x,alpha (R_z (lambda - R_M,q) + R_M)]
//!           + R_g (R_M (lambda - R_z,alpha) + R_z R_M,alpha),      D(lambda) = lambda^2 - s lambda + p,
//!
//! P(lambda) = lambda^4 + c3 lambda^3 + c2 lambda^2 + c1 lambda + c0,
//!   c3 = -(s + R_x)
//!   c2 = p + R_x s - R_x,alpha R_z
//!   c1 = -R_x p + R_x,alpha (R_z R_M,q - R_M) + R_g R_M
//!   c0 = R_g (R_z R_M,alpha - R_M R_z,alpha).
//! ```
//!
//! # The eigenvector
//! Rows 4-6 of Eq. (1) give `xi = v / lambda`, `theta = q / lambda`, `zeta = (alpha - theta) / lambda`;
//! rows 2-3 fix `alpha` and `q` in proportion to `v` (Cramer's rule on the 2x2 system), which, scaled by the
//! determinant `D(lambda)`, is
//!
//! ```text
//! v = D(lambda),   alpha = R_z (lambda - R_M,q) + R_M,   q = R_M (lambda - R_z,alpha) + R_z R_M,alpha.
//! ```
//!
//! Row 1 is then satisfied exactly when `P(lambda) = 0` (its residual is `P(lambda) / lambda`). Where
//! `D(lambda)` cancels (a short-period root near a root of `D`: weak coupling to the speed), row 1 gives
//! `v = (R_x,alpha alpha - R_g theta) / (lambda - R_x)` instead, the same at an eigenvalue and without the
//! cancellation. The vector is normalized as the paper prints it (unit 2-norm, Δζ real and positive).
//!
//! # The roots
//! The roots are found as two real quadratic factors `P = (lambda^2 + u lambda + v)(lambda^2 + q1 lambda +
//! q0)`, which covers an oscillatory phugoid, one split into two real roots and four real roots alike, with
//! no branch. The phugoid factor starts from the low-frequency quadratic of the quartic, `c2 l^2 + c1 l +
//! c0` (the two high-order terms dropped: off by about `(omega_ph / omega_sp)^2`, 1e-4 for a conventional
//! airplane), and Bairstow's iteration (Newton on `(u, v)` for a zero remainder of `P / (l^2 + u l + v)`)
//! converges quadratically to full double precision, also at a double root (a critically damped phugoid,
//! where Newton on `P` itself is only linear). Phillips' Eq. (34) is within about 1% of the phugoid root
//! too, but it is no better a start here and does not exist for a statically unstable airplane. The
//! short-period factor is the deflated quartic (the small roots deflated first: the stable order),
//! polished by the same iteration when both modes are wanted or the modes are not well separated.
//!
//! The iteration is straight-line code over lanes of airplanes (selects, not branches) with a fixed number of
//! steps, in [`Stage`](kernel::Stage)s: a short first stage for every airplane, then, only for the airplanes it declines
//! (gathered into full lane groups by the batch), more steps with the short-period factor polished, then a
//! start from the dominant root; a point's result depends on its own inputs only.
//!
//! The phugoid is the factor of lower undamped frequency `sqrt|v|` (the iteration may have found the other
//! one where the modes are close) and, with four real roots, the pair of smaller magnitude, as in
//! [`super::identify_modes`], so both paths identify the modes alike.
//!
//! # When it does not apply
//! The solver reports a [`Fallback`] reason and [`super::solve`] hands the airplane to the second tier,
//! [`solve_polished`] (the four roots from closed-form or Schur starts, each quadratic factor polished by
//! Bairstow's method, the same closed-form eigenvectors), and only where that declines too to the generic
//! path. Reasons: no low-frequency quadratic (`c2 = 0`); the iteration did not converge (last step above
//! [`STEP_TOLERANCE`] of the factor's scale, or not contracting by [`CONTRACTION`] without being at
//! rounding level; or the phugoid root's residual above its rounding bound), typically a statically
//! unstable airplane whose phugoid lies among three small roots; a real phugoid root within 1e-3 of the
//! short-period frequency of zero (ill-conditioned in the 6x6 problem, where the generic path cannot be
//! matched); frequencies or magnitudes equal to rounding, so that the identification is undecided, or the
//! factors not multiplying back to the quartic; anything not finite; the eigenvector formula cancelling
//! ([`Fallback::DegenerateVector`]).

// Lane loops index several arrays in step: the plain form the vectorizer turns into SIMD.
#![allow(clippy::needless_range_loop)]

mod fallback;
mod full;
mod kernel;
mod polished;
mod quartic;
mod vector;

pub use fallback::Fallback;
pub(crate) use full::{
    full_quartic_lanes, plus, Extras, FullInput, KernelInput, Prepared, VectorInput,
};
pub(crate) use kernel::{kernel, kernel_from, kernel_stage, KernelRoots, Stage};
pub use polished::{
    bairstow, block_eigenvalues, full_polished_roots, polished_roots, solve_polished,
};
pub use quartic::quartic;
pub(crate) use vector::{anchored, normalization, normalized, rotated};
pub use vector::{eigenvector, full_eigenvector};

use super::ExactSolution;
use crate::mode::{ModeSolution, Roots};
use crate::Derivatives;
use num_complex::Complex64;

/// The exact solution of Eq. (1) by the structured path, or why it does not apply. Unvalidated input gives
/// [`Fallback::NonFinite`] or another reason, never a wrong answer; [`super::solve`] validates first.
pub fn solve(d: &Derivatives) -> Result<ExactSolution, Fallback> {
    let k = kernel::<_, true>(&d.to_array());
    if let Some(reason) = Fallback::from_code(k.reason as u8) {
        return Err(reason);
    }
    assemble(d, k.phugoid(), k.short_period()).ok_or(Fallback::DegenerateVector)
}

/// The solution from the two identified pairs: the rigid pair as exact zeros and the closed-form
/// eigenvector of each pair's dominant root; `None` where an eigenvector formula cancels.
fn assemble(d: &Derivatives, phugoid: Roots, short_period: Roots) -> Option<ExactSolution> {
    let ph_vector = eigenvector(d, phugoid.dominant())?;
    let sp_vector = eigenvector(d, short_period.dominant())?;
    let [p1, p2] = phugoid.both();
    let [s1, s2] = short_period.both();
    let zero = Complex64::new(0.0, 0.0);
    Some(ExactSolution {
        eigenvalues: [zero, zero, p1, p2, s1, s2],
        phugoid: ModeSolution {
            roots: phugoid,
            eigenvector: Some(ph_vector),
        },
        short_period: ModeSolution {
            roots: short_period,
            eigenvector: Some(sp_vector),
        },
    })
}
