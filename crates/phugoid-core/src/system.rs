//! The longitudinal system of Eq. (1) and what every solver shares: its matrix, eigenvector normalization
//! and residual.

use crate::Derivatives;
use nalgebra::{Matrix6, Vector6};
use num_complex::Complex64;

/// An eigenvector of Eq. (1) in the order `(v, alpha, q, xi, zeta, theta)`.
pub type Eigenvector = Vector6<Complex64>;

/// Index of each state in an [`Eigenvector`].
pub mod state {
    /// Forward velocity deviation Δv = ΔV_xb / V0.
    pub const V: usize = 0;
    /// Angle of attack deviation Δα.
    pub const ALPHA: usize = 1;
    /// Dimensionless pitch rate Δq = Δω_yb cbar / 2V0.
    pub const Q: usize = 2;
    /// Dimensionless horizontal position Δξ = 2Δx_f / cbar.
    pub const XI: usize = 3;
    /// Dimensionless vertical position Δζ = 2Δz_f / cbar.
    pub const ZETA: usize = 4;
    /// Pitch attitude Δθ.
    pub const THETA: usize = 5;
    /// State names in order, as used in reports and column names.
    pub const NAMES: [&str; 6] = ["v", "alpha", "q", "xi", "zeta", "theta"];
}

/// The 6x6 matrix of Eq. (1).
pub fn system_matrix(d: &Derivatives) -> Matrix6<f64> {
    #[rustfmt::skip]
    let m = Matrix6::new(
        d.rx, d.rx_alpha, 0.0,      0.0, 0.0, -d.rg,
        d.rz, d.rz_alpha, 1.0,      0.0, 0.0, 0.0,
        d.rm, d.rm_alpha, d.rm_q,   0.0, 0.0, 0.0,
        1.0,  0.0,        0.0,      0.0, 0.0, 0.0,
        0.0,  1.0,        0.0,      0.0, 0.0, -1.0,
        0.0,  0.0,        1.0,      0.0, 0.0, 0.0,
    );
    m
}

/// The paper's normalization of an eigenvector: unit 2-norm, altitude component Δζ real and positive.
///
/// Where Δζ vanishes (to rounding) the largest component is made real and positive instead, so the result is
/// always defined for a nonzero vector. Returns `None` for a zero or non-finite vector.
pub fn normalize(v: &Eigenvector) -> Option<Eigenvector> {
    let norm = v.norm();
    if !(norm.is_finite() && norm > 0.0) {
        return None;
    }
    let anchor = if v[state::ZETA].norm() > 1e-12 * norm {
        state::ZETA
    } else {
        v.icamax()
    };
    let phase = v[anchor].conj() / v[anchor].norm();
    let mut out = v * (phase / norm);
    // Real by construction; clear what rounding leaves in the imaginary part.
    out[anchor].im = 0.0;
    Some(out)
}

/// `|A v - lambda v| / (|A| |v|)`, the relative residual of an eigenpair (Frobenius norm of A).
pub fn relative_residual(a: &Matrix6<f64>, lambda: Complex64, v: &Eigenvector) -> f64 {
    let ac = a.map(|x| Complex64::new(x, 0.0));
    let r = ac * v - v * lambda;
    r.norm() / (a.norm() * v.norm())
}
