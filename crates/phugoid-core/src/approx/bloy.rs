//! Bloy's approximation, Eqs. (6)-(7): Eq. (1) with every time derivative in the pitching-moment equation
//! neglected (Eq. 5).

use super::NotApplicable;
use crate::applicability::{is_zero, Verdict};
use crate::mode::{ModeSolution, PairLanes, Roots};
use crate::system::{normalize, Eigenvector};
use crate::Derivatives;
use num_complex::Complex64;

/// Eq. (6): `lambda = b ± i sqrt(R_g (-R_z + R_M R_z,alpha / R_M,alpha) - b^2)` with
/// `b = R_x/2 - R_M (R_x,alpha - R_g) / (2 R_M,alpha)`, and the eigenvector of Eq. (7).
pub fn bloy(d: &Derivatives) -> Result<ModeSolution, NotApplicable> {
    let roots = roots(d)?;
    Ok(ModeSolution {
        roots,
        eigenvector: eigenvector(d, roots.dominant()),
    })
}

/// The roots of Eq. (6) alone (no eigenvector).
pub fn roots(d: &Derivatives) -> Result<Roots, NotApplicable> {
    let (pair, why) = pair(&d.to_array(), Ok(()));
    why.map(|()| pair.roots())
}

/// [`roots`] of one airplane or lanes of them (`d` in the order of [`Derivatives::to_array`]).
#[inline(always)]
pub(crate) fn pair<T: Verdict>(d: &[T; 8], why: T::Why) -> (PairLanes<T>, T::Why) {
    let [rx, rz, rm, rg, rx_alpha, rz_alpha, rm_alpha, _] = *d;
    let why = T::unless(
        why,
        is_zero(rm_alpha),
        NotApplicable::Singular("R_M,alpha = 0 in Eq. (6)"),
    );
    let half = T::splat(0.5);
    let m = rm / rm_alpha;
    let b = half * rx - half * m * (rx_alpha - rg);
    let pair = PairLanes::from_discriminant(b, b * b - rg * (-rz + m * rz_alpha));
    (pair, why)
}

/// Eq. (7) for the eigenvalue `lambda`: with `m = R_M / R_M,alpha`,
/// `(lambda, -m lambda, [-R_z + (R_z,alpha - lambda) m] lambda, 1, (R_z - R_z,alpha m) / lambda,
/// -R_z + (R_z,alpha - lambda) m)`.
pub fn eigenvector(d: &Derivatives, lambda: Complex64) -> Option<Eigenvector> {
    let m = d.rm / d.rm_alpha;
    let theta = -d.rz + (d.rz_alpha - lambda) * m;
    normalize(&Eigenvector::new(
        lambda,
        -m * lambda,
        theta * lambda,
        Complex64::new(1.0, 0.0),
        (d.rz - d.rz_alpha * m) / lambda,
        theta,
    ))
}
