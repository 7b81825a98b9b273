//! The full model's derivatives from dimensional data: (a) a case's coefficients with the full model's extra
//! coefficients, (b) the dimensional derivatives per unit mass and inertia that textbooks print.

use super::derivatives::{singular_mass_matrix, FullDerivatives};
use crate::case::Case;
use crate::error::{finite, positive, InputError};
use crate::units::{Meters, MetersPerSecond, MetersPerSecondSquared, Radians, ReferenceScales};
use crate::Derivatives;

/// The coefficients the full model adds to a [`Case`]'s (all default to zero, the paper's model).
///
/// Rates are per unit dimensionless rate (`q cbar / 2V0`, `alphadot cbar / 2V0`), speed derivatives
/// `C_x,u = V0 dC_x/dV` (`M dC_x/dM` for compressibility). Signs are not forced: C_L,alphadot is printed with
/// either sign in the literature and both are accepted.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ExtraCoefficients {
    /// C_L,q.
    pub cl_q: f64,
    /// C_D,q.
    pub cd_q: f64,
    /// C_L,alphadot.
    pub cl_alpha_dot: f64,
    /// C_m,alphadot.
    pub cm_alpha_dot: f64,
    /// C_L,u.
    pub cl_u: f64,
    /// C_D,u.
    pub cd_u: f64,
    /// C_m,u.
    pub cm_u: f64,
    /// Flight-path angle gamma0, positive climbing.
    pub climb_angle: Radians,
}

impl ExtraCoefficients {
    /// Names (as case-file keys) in the order of [`ExtraCoefficients::to_array`].
    pub const NAMES: [&'static str; 8] = [
        "aero.cl_q",
        "aero.cd_q",
        "aero.cl_alpha_dot",
        "aero.cm_alpha_dot",
        "aero.cl_u",
        "aero.cd_u",
        "aero.cm_u",
        "condition.climb_angle",
    ];

    /// The values in the order of [`ExtraCoefficients::NAMES`].
    pub fn to_array(&self) -> [f64; 8] {
        [
            self.cl_q,
            self.cd_q,
            self.cl_alpha_dot,
            self.cm_alpha_dot,
            self.cl_u,
            self.cd_u,
            self.cm_u,
            self.climb_angle.0,
        ]
    }
}

/// The trimmed lift coefficient in a climb: `C_L = W cos(gamma0) / (q A_w)` (lift balances the weight's
/// component normal to the flight path; thrust aligned with it).
pub fn trimmed_lift_coefficient(
    weight: f64,
    dynamic_pressure: f64,
    wing_area: f64,
    climb: Radians,
) -> f64 {
    weight * climb.0.cos() / (dynamic_pressure * wing_area)
}

/// (a) The full model's derivatives of `case` and `extra`, validated: Eq. (4) for the eight, and
/// (`k = rho A_w cbar / 2m`, `k_M = rho A_w cbar^3 / 8 I_yy`)
/// `R_x,u = (k/2)(-C_D,u)`, `R_z,u = (k/2)(-C_L,u)`, `R_M,u = k_M C_m,u`, `R_x,q = (k/2)(-C_D,q)`,
/// `R_z,q = (k/2)(-C_L,q)`, `R_z,alphadot = (k/2)(-C_L,alphadot)`, `R_M,alphadot = k_M C_m,alphadot`.
///
/// Errors: any input not finite or out of its domain ([`Case::validate`]), or `C_L,alphadot = 4m / (rho A_w
/// cbar)`, where `m - Z_wdot = 0` and the model is singular (named `aero.cl_alpha_dot`).
pub fn from_case(case: &Case, extra: &ExtraCoefficients) -> Result<FullDerivatives, InputError> {
    with_base(case, case.derivatives()?, extra)
}

/// [`from_case`] for a case already validated ([`Case::validate`], as [`crate::DimensionalSpec::case`]
/// returns it): the same answer without validating the case a second time.
pub(crate) fn from_valid_case(
    case: &Case,
    extra: &ExtraCoefficients,
) -> Result<FullDerivatives, InputError> {
    with_base(case, crate::case::reduce(case), extra)
}

/// The full model of `case` on its Eq. (4) derivatives `base`.
fn with_base(
    case: &Case,
    base: crate::Derivatives,
    extra: &ExtraCoefficients,
) -> Result<FullDerivatives, InputError> {
    for (name, value) in ExtraCoefficients::NAMES.iter().zip(extra.to_array()) {
        finite(name, value)?;
    }
    let a = &case.airplane;
    let rho = case.condition.density.0;
    let s = a.wing_area.0;
    let cbar = a.chord.0;
    let half_k = 0.25 * rho * s * cbar / a.mass.0;
    let k_m = rho * s * cbar.powi(3) / (8.0 * a.iyy.0);
    // `0.0 - x` rather than `-x`: an absent coefficient gives +0.0, as the paper's model prints it.
    let d = FullDerivatives {
        base,
        rx_u: 0.0 - half_k * extra.cd_u,
        rz_u: 0.0 - half_k * extra.cl_u,
        rm_u: k_m * extra.cm_u,
        rx_q: 0.0 - half_k * extra.cd_q,
        rz_q: 0.0 - half_k * extra.cl_q,
        rz_alpha_dot: 0.0 - half_k * extra.cl_alpha_dot,
        rm_alpha_dot: k_m * extra.cm_alpha_dot,
        climb_angle: extra.climb_angle.0,
    };
    if d.mass_factor() == 0.0 {
        return Err(singular_mass_matrix(
            "aero.cl_alpha_dot",
            extra.cl_alpha_dot,
        ));
    }
    d.validate()?;
    Ok(d)
}

/// Dimensional stability derivatives per unit mass (X, Z) or per unit pitch inertia (M), SI, stability
/// axes, as textbooks print them: `x_u = X_u / m` (1/s), `x_w` (1/s), `x_q` (m/s), `z_u`, `z_w` (1/s),
/// `z_wdot` (dimensionless), `z_q` (m/s), `m_u`, `m_w` (1/(m s)), `m_wdot` (1/m), `m_q` (1/s).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct DimensionalDerivatives {
    /// X_u / m.
    pub x_u: f64,
    /// X_w / m.
    pub x_w: f64,
    /// X_q / m.
    pub x_q: f64,
    /// Z_u / m.
    pub z_u: f64,
    /// Z_w / m.
    pub z_w: f64,
    /// Z_wdot / m.
    pub z_wdot: f64,
    /// Z_q / m.
    pub z_q: f64,
    /// M_u / I_yy.
    pub m_u: f64,
    /// M_w / I_yy.
    pub m_w: f64,
    /// M_wdot / I_yy.
    pub m_wdot: f64,
    /// M_q / I_yy.
    pub m_q: f64,
    /// Equilibrium airspeed V0.
    pub airspeed: MetersPerSecond,
    /// Mean chord cbar (defines the dimensionless rates and time, Eq. 3).
    pub chord: Meters,
    /// Gravity g.
    pub gravity: MetersPerSecondSquared,
    /// Flight-path angle gamma0, positive climbing.
    pub climb_angle: Radians,
}

impl DimensionalDerivatives {
    /// Names (as case-file keys) in the order of [`DimensionalDerivatives::to_array`].
    pub const NAMES: [&'static str; 15] = [
        "dimensional_derivatives.x_u",
        "dimensional_derivatives.x_w",
        "dimensional_derivatives.x_q",
        "dimensional_derivatives.z_u",
        "dimensional_derivatives.z_w",
        "dimensional_derivatives.z_wdot",
        "dimensional_derivatives.z_q",
        "dimensional_derivatives.m_u",
        "dimensional_derivatives.m_w",
        "dimensional_derivatives.m_wdot",
        "dimensional_derivatives.m_q",
        "dimensional_derivatives.airspeed",
        "dimensional_derivatives.chord",
        "dimensional_derivatives.gravity",
        "dimensional_derivatives.climb_angle",
    ];

    /// The values in the order of [`DimensionalDerivatives::NAMES`].
    pub fn to_array(&self) -> [f64; 15] {
        [
            self.x_u,
            self.x_w,
            self.x_q,
            self.z_u,
            self.z_w,
            self.z_wdot,
            self.z_q,
            self.m_u,
            self.m_w,
            self.m_wdot,
            self.m_q,
            self.airspeed.0,
            self.chord.0,
            self.gravity.0,
            self.climb_angle.0,
        ]
    }

    /// The reference scales V0 and cbar (Eq. 3).
    pub fn scales(&self) -> ReferenceScales {
        ReferenceScales {
            airspeed: self.airspeed,
            chord: self.chord,
        }
    }

    /// (b) The dimensionless derivatives, validated. With `t = cbar / 2V0` (seconds per unit tau):
    /// `R_x = t x_u`, `R_x,alpha = t x_w`, `R_x,q = x_q / V0`, `R_z = t z_u`, `R_z,alpha = t z_w`,
    /// `R_z,q = z_q / V0`, `R_z,alphadot = z_wdot`, `R_M,u = t^2 V0 m_u`, `R_M,alpha = t^2 V0 m_w`,
    /// `R_M,q = t m_q`, `R_M,alphadot = t V0 m_wdot`, `R_g = g cbar / 2V0^2`.
    ///
    /// `x_u`, `z_u` are whole (thrust and aerodynamic parts cannot be told apart in such data): they go
    /// to R_x, R_z, and their speed-derivative parts are zero. `m_u` goes to R_M,u: Eq. (1)'s R_M is the
    /// thrust's moment (Eq. 4), which the paper's approximations assume zero (thrust through the center of
    /// gravity, Eq. 14); under that assumption a table's M_u is aerodynamic (C_m,u), and `phillips_full`,
    /// which keeps R_M,u, sees it. The exact solution sees the same R_M either way. So a table without
    /// `m_u`, `x_q`, `z_q`, `z_wdot`, `m_wdot` and climb is the paper's model.
    ///
    /// Errors: a value not finite, airspeed, chord or gravity not positive, or `z_wdot = 1` (`m - Z_wdot =
    /// 0`: the mass matrix is singular; named `dimensional_derivatives.z_wdot`).
    pub fn reduce(&self) -> Result<FullDerivatives, InputError> {
        for (name, value) in Self::NAMES.iter().zip(self.to_array()) {
            finite(name, value)?;
        }
        let v0 = positive(Self::NAMES[11], self.airspeed.0)?;
        let cbar = positive(Self::NAMES[12], self.chord.0)?;
        let g = positive(Self::NAMES[13], self.gravity.0)?;
        if 1.0 - self.z_wdot == 0.0 {
            return Err(singular_mass_matrix(Self::NAMES[5], self.z_wdot));
        }
        let t = cbar / (2.0 * v0);
        let base = Derivatives {
            rx: t * self.x_u,
            rz: t * self.z_u,
            rm: 0.0,
            rg: g * cbar / (2.0 * v0 * v0),
            rx_alpha: t * self.x_w,
            rz_alpha: t * self.z_w,
            rm_alpha: t * t * v0 * self.m_w,
            rm_q: t * self.m_q,
        };
        let d = FullDerivatives {
            rm_u: t * t * v0 * self.m_u,
            rx_q: self.x_q / v0,
            rz_q: self.z_q / v0,
            rz_alpha_dot: self.z_wdot,
            rm_alpha_dot: t * v0 * self.m_wdot,
            climb_angle: self.climb_angle.0,
            ..FullDerivatives::paper(base)
        };
        d.validate()?;
        Ok(d)
    }
}
