//! The derivatives of the full longitudinal model: the paper's eight (Eq. 4) and the terms Eq. (1) neglects.
//!
//! The model (stability axes at trim, climb angle gamma0, the paper's variables of Eqs. 2-3):
//!
//! ```text
//! v'                        = R_x v + R_x,alpha alpha + R_x,q q             - R_g cos(gamma0) theta
//! (1 - R_z,alphadot) alpha' = R_z v + R_z,alpha alpha + (1 + R_z,q) q       - R_g sin(gamma0) theta
//! q'                        = R_M v + R_M,alpha alpha + R_M,q q + R_M,alphadot alpha'
//! xi'   =  cos(gamma0) v + sin(gamma0) (alpha - theta)
//! zeta' = -sin(gamma0) v + cos(gamma0) (alpha - theta)
//! theta' = q
//! ```
//!
//! where R_x, R_z, R_M include their speed-derivative parts (`R_x = R_x(Eq. 4) + R_x,u`, ...). With every
//! new term zero this is Eq. (1). Definitions, with `k = rho A_w cbar / 2m` and `k_M = rho A_w cbar^3 / 8 I_yy`
//! as in Eq. (4) (see `docs/full-model.md` for the derivation from the dimensional equations):
//!
//! ```text
//! R_x,u        = (k/2) (-C_D,u)            R_x,q = (k/2) (-C_D,q)
//! R_z,u        = (k/2) (-C_L,u)            R_z,q = (k/2) (-C_L,q)
//! R_M,u        = k_M C_m,u                 R_z,alphadot = (k/2) (-C_L,alphadot)
//! R_M,alphadot = k_M C_m,alphadot
//! ```
//!
//! Rates are per `q cbar / 2V0` and `alphadot cbar / 2V0` (C_L,q, C_m,alphadot), speed derivatives are
//! `C_x,u = V0 dC_x/dV`. All are dimensionless; `climb_angle` is gamma0 in radians, positive climbing.

use crate::error::{finite, InputError};
use crate::simd::Real;
use crate::Derivatives;

/// Which model a set of derivatives is: the paper's Eq. (1), or the full model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ModelKind {
    /// Every new term zero: Eq. (1) with the derivatives of Eq. (4).
    Phillips2000,
    /// At least one new term non-zero.
    Full,
}

impl ModelKind {
    /// The name used in reports: `"phillips2000"` or `"full"`.
    pub fn name(self) -> &'static str {
        match self {
            ModelKind::Phillips2000 => "phillips2000",
            ModelKind::Full => "full",
        }
    }
}

/// The paper's eight derivatives and the terms of the full model (all dimensionless; see the module
/// documentation for their definitions). All new terms zero is the paper's model.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FullDerivatives {
    /// The derivatives of Eq. (4) (R_x, R_z, R_M without their speed-derivative parts).
    pub base: Derivatives,
    /// R_x,u = (k/2)(-C_D,u), the speed-derivative part of R_x.
    pub rx_u: f64,
    /// R_z,u = (k/2)(-C_L,u), the speed-derivative part of R_z.
    pub rz_u: f64,
    /// R_M,u = k_M C_m,u, the speed-derivative part of R_M.
    pub rm_u: f64,
    /// R_x,q = (k/2)(-C_D,q): axial force with pitch rate.
    pub rx_q: f64,
    /// R_z,q = (k/2)(-C_L,q): normal force with pitch rate (adds to the 1 of row 2).
    pub rz_q: f64,
    /// R_z,alphadot = (k/2)(-C_L,alphadot): normal force with the rate of angle of attack (mass matrix).
    pub rz_alpha_dot: f64,
    /// R_M,alphadot = k_M C_m,alphadot: pitching moment with the rate of angle of attack (mass matrix).
    pub rm_alpha_dot: f64,
    /// Flight-path angle gamma0 at trim, rad, positive climbing.
    pub climb_angle: f64,
}

impl FullDerivatives {
    /// Names of the new terms in the order of [`FullDerivatives::extras`].
    pub const EXTRA_NAMES: [&'static str; 8] = [
        "rx_u",
        "rz_u",
        "rm_u",
        "rx_q",
        "rz_q",
        "rz_alpha_dot",
        "rm_alpha_dot",
        "climb_angle",
    ];

    /// The paper's model: `base` with every new term zero.
    pub fn paper(base: Derivatives) -> Self {
        Self::from_parts(base, [0.0; 8])
    }

    /// `base` and the new terms in the order of [`FullDerivatives::EXTRA_NAMES`].
    pub fn from_parts(base: Derivatives, extras: [f64; 8]) -> Self {
        let [rx_u, rz_u, rm_u, rx_q, rz_q, rz_alpha_dot, rm_alpha_dot, climb_angle] = extras;
        Self {
            base,
            rx_u,
            rz_u,
            rm_u,
            rx_q,
            rz_q,
            rz_alpha_dot,
            rm_alpha_dot,
            climb_angle,
        }
    }

    /// The new terms in the order of [`FullDerivatives::EXTRA_NAMES`].
    pub fn extras(&self) -> [f64; 8] {
        [
            self.rx_u,
            self.rz_u,
            self.rm_u,
            self.rx_q,
            self.rz_q,
            self.rz_alpha_dot,
            self.rm_alpha_dot,
            self.climb_angle,
        ]
    }

    /// [`ModelKind::Phillips2000`] when every new term is zero, else [`ModelKind::Full`].
    pub fn kind(&self) -> ModelKind {
        if self.extras().iter().all(|&x| x == 0.0) {
            ModelKind::Phillips2000
        } else {
            ModelKind::Full
        }
    }

    /// `1 - R_z,alphadot`, the mass-matrix entry of the alpha row (`(m - Z_wdot) / m` dimensionally).
    pub fn mass_factor(&self) -> f64 {
        Self::mass_factor_of(self.rz_alpha_dot)
    }

    /// [`FullDerivatives::mass_factor`] of an `R_z,alphadot` alone.
    pub(crate) fn mass_factor_of(rz_alpha_dot: f64) -> f64 {
        1.0 - rz_alpha_dot
    }

    /// The eight entries Eq. (1) has in the full model's matrix: R_x, R_z, R_M with their speed-derivative
    /// parts added (each exactly the base value where its part is zero).
    pub fn effective(&self) -> Derivatives {
        let b = &self.base;
        Derivatives {
            rx: plus(b.rx, self.rx_u),
            rz: plus(b.rz, self.rz_u),
            rm: plus(b.rm, self.rm_u),
            ..*b
        }
    }

    /// The derivatives of an Eq. (1) with the same matrix, where there is one: when the pitch-rate,
    /// alpha-dot and climb terms are zero (speed derivatives only change R_x, R_z, R_M). `None` otherwise.
    pub fn folded(&self) -> Option<Derivatives> {
        let structural = [
            self.rx_q,
            self.rz_q,
            self.rz_alpha_dot,
            self.rm_alpha_dot,
            self.climb_angle,
        ];
        structural
            .iter()
            .all(|&x| x == 0.0)
            .then(|| self.effective())
    }

    /// `(sin gamma0, cos gamma0)` by [`sin_cos`], exactly `(0, 1)` in level flight.
    pub fn climb_sin_cos(&self) -> (f64, f64) {
        sin_cos(self.climb_angle)
    }

    /// The eight derivatives as [`Derivatives::validate`] checks them, every new term finite, and a
    /// regular mass matrix (`1 - R_z,alphadot != 0`).
    pub fn validate(&self) -> Result<(), InputError> {
        self.base.validate()?;
        for (name, value) in Self::EXTRA_NAMES.iter().zip(self.extras()) {
            // The field's name is formatted only for the error (this runs for every valid point of a sweep).
            if !value.is_finite() {
                finite(&format!("derivatives.{name}"), value)?;
            }
        }
        if self.mass_factor() == 0.0 {
            return Err(singular_mass_matrix(
                "derivatives.rz_alpha_dot",
                self.rz_alpha_dot,
            ));
        }
        Ok(())
    }
}

/// The error for a singular mass matrix: `m - Z_wdot = 0`, i.e. `1 - R_z,alphadot = 0`.
pub(crate) fn singular_mass_matrix(field: &str, value: f64) -> InputError {
    InputError::new(
        field,
        value,
        "a value that keeps m - Z_wdot != 0 (1 - R_z,alphadot = 0 makes the mass matrix singular)",
    )
}

/// `(sin x, cos x)` of a climb angle: exactly `(0, 1)` at zero; Taylor polynomials where `|x| <= pi/4` (every
/// climb or descent a trimmed case describes; truncation below 2e-19 relative, a few ulp of rounding);
/// the library's `sin_cos` beyond.
///
/// Why: the scalar solve and the batch both take the climb through one rule ([`sin_cos_lanes`], of which
/// this is the one-lane case), so they see the same bits; and it is a fraction of the library call's cost.
#[inline]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    sin_cos_lanes(x)
}

/// (-1)^k / (2k+1)!, through x^17 (17! is exact in f64).
const SIN: [f64; 9] = [
    1.0,
    -1.0 / 6.0,
    1.0 / 120.0,
    -1.0 / 5040.0,
    1.0 / 362880.0,
    -1.0 / 39916800.0,
    1.0 / 6227020800.0,
    -1.0 / 1307674368000.0,
    1.0 / 355687428096000.0,
];

/// (-1)^k / (2k)!, through x^18 (18! is exact in f64).
const COS: [f64; 10] = [
    1.0,
    -1.0 / 2.0,
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40320.0,
    -1.0 / 3628800.0,
    1.0 / 479001600.0,
    -1.0 / 87178291200.0,
    1.0 / 20922789888000.0,
    -1.0 / 6402373705728000.0,
];

/// `sum c[k] x2^k` by Horner, highest power first (the one order of [`sin_cos_lanes`]' polynomials).
#[inline(always)]
fn horner<T: Real>(c: &[f64], x2: T) -> T {
    c.iter()
        .rev()
        .fold(T::splat(0.0), |acc, &k| acc * x2 + T::splat(k))
}

/// [`sin_cos`] of the lanes of `x` side by side, bit for bit: the polynomials in every lane (vectorized by
/// the compiler), `(0, 1)` where an angle is zero, and the library's `sin` and `cos` (which are what
/// `f64::sin_cos` returns) in a lane beyond `pi/4` (or not finite), one by one.
#[inline(always)]
pub(crate) fn sin_cos_lanes<T: Real>(x: T) -> (T, T) {
    let x2 = x * x;
    let zero = T::splat(0.0);
    let sin = T::select(x.ne(zero), x * horner(&SIN, x2), zero);
    let cos = horner(&COS, x2);
    // Not `>`: a NaN lane takes the library's answer too, as in `sin_cos`.
    let polynomial = x.abs().le(T::splat(std::f64::consts::FRAC_PI_4));
    if T::all(polynomial) {
        return (sin, cos);
    }
    (
        T::select(polynomial, sin, x.map(f64::sin)),
        T::select(polynomial, cos, x.map(f64::cos)),
    )
}

/// `a + b`, and `a` itself where `b` is zero.
///
/// Why: a new term that is zero must leave the paper's value bit for bit. `a + 0.0` is `a` except for
/// `a = -0.0` (which gives `+0.0`); returning `a` makes the reduction exact for every input.
#[inline]
pub(crate) fn plus(a: f64, b: f64) -> f64 {
    if b == 0.0 {
        a
    } else {
        a + b
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn sin_cos_is_the_library_s_to_rounding() {
        let mut worst = 0.0f64;
        for i in -2000..=2000 {
            let x = i as f64 * 1e-3;
            let (s, c) = super::sin_cos(x);
            let (s0, c0) = x.sin_cos();
            worst = worst.max((s - s0).abs()).max((c - c0).abs());
        }
        assert!(worst <= 4.0 * f64::EPSILON, "{worst:e}");
        assert_eq!(super::sin_cos(0.0), (0.0, 1.0));
        assert_eq!(super::sin_cos(1.5), 1.5f64.sin_cos());
    }

    #[test]
    fn sin_cos_lanes_is_sin_cos_bit_for_bit() {
        use crate::simd::Lanes;
        let q = std::f64::consts::FRAC_PI_4;
        let mut x: Vec<f64> = (-4000..=4000).map(|i| i as f64 * 2.7e-4).collect();
        x.extend([
            0.0,
            -0.0,
            q,
            -q,
            f64::from_bits(q.to_bits() + 1),
            -f64::from_bits(q.to_bits() + 1),
            1e-300,
            -5e-324,
            3.0,
            -1e6,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ]);
        while !x.len().is_multiple_of(8) {
            x.push(0.1);
        }
        for g in x.chunks_exact(8) {
            let (s, c) = super::sin_cos_lanes(Lanes::<8>::load(g));
            for (l, &x) in g.iter().enumerate() {
                let (s0, c0) = super::sin_cos(x);
                assert_eq!(
                    (s.0[l].to_bits(), c.0[l].to_bits()),
                    (s0.to_bits(), c0.to_bits()),
                    "{x}"
                );
            }
        }
    }
}
