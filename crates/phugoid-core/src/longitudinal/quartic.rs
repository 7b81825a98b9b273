//! The characteristic quartic of the full model's 4x4 block in closed form.
//!
//! With `E lambda x = A x` on `(v, alpha, q, theta)` (the mass matrix `E` has `1 - R_z,alphadot` on the
//! alpha row and `-R_M,alphadot` in the q row's alpha column), `det(lambda E - A) = m P(lambda)` with
//! `m = 1 - R_z,alphadot` and the monic `P(lambda) = lambda^4 + c3 lambda^3 + c2 lambda^2 + c1 lambda + c0`.
//! Writing `s = R_z,alpha + R_M,q`, `p = R_z,alpha R_M,q - R_M,alpha`, `z = 1 + R_z,q`,
//! `(S, C) = (sin gamma0, cos gamma0)` and R_x, R_z, R_M with their speed parts:
//!
//! ```text
//! m c3 = -(s + R_x) + R_z,ad (R_x + R_M,q) - R_M,ad z
//! m c2 = p + R_x s - R_x,alpha R_z
//!        - R_z,ad R_x R_M,q - R_z,q R_M,alpha - m R_x,q R_M + R_M,ad (R_x z - R_x,q R_z + R_g S)
//! m c1 = -R_x p + R_x,alpha (R_z R_M,q - R_M) + R_g C m R_M
//!        + R_z,q (R_x R_M,alpha - R_x,alpha R_M) + R_x,q (R_z,alpha R_M - R_z R_M,alpha)
//!        + R_g (C R_M,ad R_z + S (R_M,alpha - R_M,ad R_x))
//! m c0 = R_g [C (R_z R_M,alpha - R_M R_z,alpha) + S (R_M R_x,alpha - R_M,alpha R_x)]
//! ```
//!
//! (`ad` for alphadot). The first line of each is the quartic of Eq. (1) (`exact::structured`'s); a point
//! whose new terms are all zero gets that quartic itself, bit for bit. R_M,alphadot does not enter c0: the
//! static balance does not see alpha-dot.

use super::derivatives::FullDerivatives;
use crate::exact::structured::{full_quartic_lanes, FullInput};

/// `[c3, c2, c1, c0]` of the monic characteristic quartic of [`super::system::block`], per unit tau (the
/// structured solver's own coefficients: it computes them by the same function, lane-wise).
pub fn quartic(d: &FullDerivatives) -> [f64; 4] {
    full_quartic_lanes(&FullInput::of(d))
}
