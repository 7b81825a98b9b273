//! The eight dimensionless derivatives of Eq. (1) and the model the solvers take (the derivatives, C_D/C_L
//! and the reference scales). Their reduction from dimensional data, Eq. (4), is [`crate::case::reduce`].

use crate::error::{finite, positive, InputError};
use crate::longitudinal::{FullDerivatives, ModelKind};
use crate::units::ReferenceScales;

/// The dimensionless derivatives on the right-hand side of Eq. (1).
///
/// `rx`, `rz`, `rm` are the changes of axial force, normal force and pitching moment with forward velocity;
/// `rx_alpha`, `rz_alpha`, `rm_alpha` with angle of attack; `rm_q` with pitch rate (the paper's R_M,w-bar);
/// `rg = g cbar / 2 V0^2` is the dimensionless gravity.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Derivatives {
    /// R_x.
    pub rx: f64,
    /// R_z.
    pub rz: f64,
    /// R_M.
    pub rm: f64,
    /// R_g.
    pub rg: f64,
    /// R_x,alpha.
    pub rx_alpha: f64,
    /// R_z,alpha.
    pub rz_alpha: f64,
    /// R_M,alpha.
    pub rm_alpha: f64,
    /// R_M,q (R_M,w-bar).
    pub rm_q: f64,
}

impl Derivatives {
    /// Names in the order of [`Derivatives::to_array`], as used by case files, CSV columns and Python.
    pub const NAMES: [&'static str; 8] = [
        "rx", "rz", "rm", "rg", "rx_alpha", "rz_alpha", "rm_alpha", "rm_q",
    ];

    /// The derivatives as printed in the paper's Results section (rounded to the printed digits).
    pub const PAPER: Derivatives = Derivatives {
        rx: -0.00071,
        rz: -0.00556,
        rm: 0.0,
        rg: 0.00278,
        rx_alpha: 0.00030,
        rz_alpha: -0.03151,
        rm_alpha: -0.00220,
        rm_q: -0.03212,
    };

    /// All finite, and `rg > 0` (gravity and airspeed are positive, and every approximation scales by it).
    pub fn validate(&self) -> Result<(), InputError> {
        // The field name is formatted only on failure: this runs once per point in batch evaluation.
        for (name, value) in Self::NAMES.iter().zip(self.to_array()) {
            if !value.is_finite() {
                return Err(InputError::new(
                    format!("derivatives.{name}"),
                    value,
                    "a finite number",
                ));
            }
        }
        positive("derivatives.rg", self.rg)?;
        Ok(())
    }

    /// `[rx, rz, rm, rg, rx_alpha, rz_alpha, rm_alpha, rm_q]`.
    pub fn to_array(&self) -> [f64; 8] {
        [
            self.rx,
            self.rz,
            self.rm,
            self.rg,
            self.rx_alpha,
            self.rz_alpha,
            self.rm_alpha,
            self.rm_q,
        ]
    }

    /// The inverse of [`Derivatives::to_array`].
    pub fn from_array(a: [f64; 8]) -> Self {
        Self {
            rx: a[0],
            rz: a[1],
            rm: a[2],
            rg: a[3],
            rx_alpha: a[4],
            rz_alpha: a[5],
            rm_alpha: a[6],
            rm_q: a[7],
        }
    }

    /// `R_M,alpha - R_z,alpha R_M,q`, the denominator shared by Eqs. (25)-(28) and (35)-(37).
    pub fn pitch_denominator(&self) -> f64 {
        pitch_denominator(self.rz_alpha, self.rm_alpha, self.rm_q)
    }
}

/// [`Derivatives::pitch_denominator`] of one airplane or lanes of them.
#[inline(always)]
pub(crate) fn pitch_denominator<T: crate::simd::Real>(rz_alpha: T, rm_alpha: T, rm_q: T) -> T {
    rm_alpha - rz_alpha * rm_q
}

/// The input of every solver: the derivatives of Eq. (1) and the full model's terms, optionally the
/// drag-to-lift ratio C_D/C_L (needed by Eqs. 11 and 38) and the reference scales (needed for anything in
/// seconds).
///
/// `extras` are the terms Eq. (1) neglects (speed parts of R_x, R_z, R_M, pitch-rate forces, alpha-dot and
/// the climb angle) in the order of [`FullDerivatives::EXTRA_NAMES`]; all zero is the paper's model and
/// gives its results bit for bit. [`Model::full`] is the typed view of both.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Model {
    /// The eight derivatives of Eq. (4) (R_x, R_z, R_M without their speed-derivative parts).
    pub derivatives: Derivatives,
    /// The full model's terms, in the order of [`FullDerivatives::EXTRA_NAMES`].
    pub extras: [f64; 8],
    /// C_D/C_L at equilibrium, when known.
    pub cd_over_cl: Option<f64>,
    /// V0 and cbar, when known.
    pub scales: Option<ReferenceScales>,
}

impl Model {
    /// A model from derivatives alone (the paper's model: every new term zero).
    pub fn from_derivatives(derivatives: Derivatives) -> Self {
        Self {
            derivatives,
            extras: [0.0; 8],
            cd_over_cl: None,
            scales: None,
        }
    }

    /// A model from the full model's derivatives alone.
    pub fn from_full(d: &FullDerivatives) -> Self {
        Self {
            extras: d.extras(),
            ..Self::from_derivatives(d.base)
        }
    }

    /// The paper's Results example: printed derivatives, printed C_D/C_L = 0.050/0.393, V0 = 54.864 m/s,
    /// cbar = 1.709 m.
    pub fn paper() -> Self {
        Self {
            derivatives: Derivatives::PAPER,
            extras: [0.0; 8],
            cd_over_cl: Some(0.050 / 0.393),
            scales: Some(ReferenceScales {
                airspeed: crate::units::MetersPerSecond(54.864),
                chord: crate::units::Meters(1.709),
            }),
        }
    }

    /// The derivatives of the full model (the paper's eight and `extras`).
    pub fn full(&self) -> FullDerivatives {
        FullDerivatives::from_parts(self.derivatives, self.extras)
    }

    /// `"phillips2000"` when every new term is zero, else `"full"`.
    pub fn kind(&self) -> ModelKind {
        self.full().kind()
    }

    /// The model the paper's approximations are evaluated on: the eight entries of Eq. (1) in the full
    /// model's matrix ([`FullDerivatives::effective`]: R_x, R_z, R_M with their speed parts), no new terms.
    /// For the paper's model it is `self` bit for bit.
    pub fn effective(&self) -> Model {
        Self {
            derivatives: self.full().effective(),
            extras: [0.0; 8],
            ..*self
        }
    }

    /// Derivatives finite (`rg > 0`), the new terms finite with a regular mass matrix
    /// (`1 - R_z,alphadot != 0`), C_D/C_L finite, scales positive.
    pub fn validate(&self) -> Result<(), InputError> {
        self.full().validate()?;
        if let Some(r) = self.cd_over_cl {
            finite("derivatives.cd_over_cl", r)?;
        }
        if let Some(s) = &self.scales {
            ReferenceScales::new(s.airspeed, s.chord)?;
        }
        Ok(())
    }
}
