//! Lanchester's frequency and the classic constant-angle-of-attack approximation, Eqs. (11)-(12).

use crate::mode::{ModeSolution, PairLanes, Roots};
use crate::simd::Real;
use crate::system::{normalize, Eigenvector};
use crate::Derivatives;
use num_complex::Complex64;

/// Lanchester's undamped phugoid: `lambda = ± i sqrt(2) R_g` (Eq. 11 with C_D/C_L = 0 under the root and no
/// damping term). Speed is the only thing it depends on: `omega = sqrt(2) g / V0`. No eigenvector.
pub fn lanchester(d: &Derivatives) -> ModeSolution {
    ModeSolution {
        roots: lanchester_roots(d),
        eigenvector: None,
    }
}

/// The roots of [`lanchester`].
pub fn lanchester_roots(d: &Derivatives) -> Roots {
    lanchester_pair(d.rg).roots()
}

/// [`lanchester_roots`] of one airplane or lanes of them.
#[inline(always)]
pub(crate) fn lanchester_pair<T: Real>(rg: T) -> PairLanes<T> {
    PairLanes::oscillatory(T::splat(0.0), T::splat(std::f64::consts::SQRT_2) * rg)
}

/// Eq. (11): `lambda = R_g [-(C_D/C_L) ± i sqrt(2 - (C_D/C_L)^2)]`, with the eigenvector of Eq. (12),
/// `(lambda, 0, 2 R_g lambda, 1, -2 R_g / lambda, 2 R_g)`.
///
/// This is Eqs. (6)-(7) after Eqs. (8)-(10) (`R_z = -2 R_g`, `R_x = -2 R_g C_D/C_L`, `R_M = 0`); it is what
/// the paper printed as the "Eqs. (6) and (7)" solution of its Results example.
pub fn classic(d: &Derivatives, cd_over_cl: f64) -> ModeSolution {
    let roots = classic_roots(d, cd_over_cl);
    ModeSolution {
        roots,
        eigenvector: eigenvector(d.rg, roots.dominant()),
    }
}

/// The roots of Eq. (11) alone (no eigenvector).
pub fn classic_roots(d: &Derivatives, cd_over_cl: f64) -> Roots {
    classic_pair(d.rg, cd_over_cl).roots()
}

/// [`classic_roots`] of one airplane or lanes of them.
#[inline(always)]
pub(crate) fn classic_pair<T: Real>(rg: T, cd_over_cl: T) -> PairLanes<T> {
    PairLanes::from_discriminant(
        -rg * cd_over_cl,
        rg * rg * (cd_over_cl * cd_over_cl - T::splat(2.0)),
    )
}

/// Eq. (12) for the eigenvalue `lambda`.
pub fn eigenvector(rg: f64, lambda: Complex64) -> Option<Eigenvector> {
    let zero = Complex64::new(0.0, 0.0);
    let one = Complex64::new(1.0, 0.0);
    normalize(&Eigenvector::new(
        lambda,
        zero,
        lambda * (2.0 * rg),
        one,
        -2.0 * rg / lambda,
        Complex64::new(2.0 * rg, 0.0),
    ))
}
