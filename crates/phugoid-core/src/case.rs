//! Dimensional inputs (SI units): airplane, flight condition, aerodynamic coefficients and thrust.
//!
//! A [`Case`] is what a designer has; [`Case::derivatives`] reduces it by Eq. (4) to the eight
//! dimensionless derivatives of Eq. (1). Angles are in radians and coefficient slopes per radian.

use crate::derivatives::Derivatives;
use crate::error::{finite, positive, InputError};
use crate::units::*;

/// Standard gravity, m/s^2, the default of [`FlightCondition::gravity`].
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// Mass, wing and pitch inertia of the airplane.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Airplane {
    /// Mass m.
    pub mass: Kilograms,
    /// Wing planform area A_w (S).
    pub wing_area: SquareMeters,
    /// Mean chord cbar.
    pub chord: Meters,
    /// Pitching moment of inertia I_yy in body-fixed coordinates.
    pub iyy: KilogramSquareMeters,
}

impl Airplane {
    /// An airplane given by its weight instead of its mass (`m = W / g`).
    pub fn from_weight(
        weight: Newtons,
        gravity: MetersPerSecondSquared,
        wing_area: SquareMeters,
        chord: Meters,
        iyy: KilogramSquareMeters,
    ) -> Result<Self, InputError> {
        positive("aircraft.weight", weight.0)?;
        positive("condition.gravity", gravity.0)?;
        let airplane = Self {
            mass: Kilograms(weight.0 / gravity.0),
            wing_area,
            chord,
            iyy,
        };
        airplane.validate()?;
        Ok(airplane)
    }

    /// Every field finite and positive.
    pub fn validate(&self) -> Result<(), InputError> {
        positive("aircraft.mass", self.mass.0)?;
        positive("aircraft.wing_area", self.wing_area.0)?;
        positive("aircraft.chord", self.chord.0)?;
        positive("aircraft.iyy", self.iyy.0)?;
        Ok(())
    }
}

/// The equilibrium flight condition (level flight, Eq. 1).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FlightCondition {
    /// Equilibrium airspeed V0.
    pub airspeed: MetersPerSecond,
    /// Air density rho.
    pub density: KilogramsPerCubicMeter,
    /// Acceleration of gravity g.
    pub gravity: MetersPerSecondSquared,
}

impl FlightCondition {
    /// A condition at standard gravity.
    pub fn new(airspeed: MetersPerSecond, density: KilogramsPerCubicMeter) -> Self {
        Self {
            airspeed,
            density,
            gravity: MetersPerSecondSquared(STANDARD_GRAVITY),
        }
    }

    /// Every field finite and positive.
    pub fn validate(&self) -> Result<(), InputError> {
        positive("condition.airspeed", self.airspeed.0)?;
        positive("condition.density", self.density.0)?;
        positive("condition.gravity", self.gravity.0)?;
        Ok(())
    }

    /// Dynamic pressure `q = rho V0^2 / 2`, Pa.
    pub fn dynamic_pressure(&self) -> f64 {
        0.5 * self.density.0 * self.airspeed.0 * self.airspeed.0
    }
}

/// Aerodynamic coefficients at equilibrium; slopes per radian, `cm_q` per unit dimensionless pitch rate
/// `q cbar / 2V0` (the paper's C_M,w-bar).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AeroCoefficients {
    /// Lift coefficient C_L.
    pub cl: f64,
    /// Drag coefficient C_D.
    pub cd: f64,
    /// Lift slope C_L,alpha.
    pub cl_alpha: f64,
    /// Drag slope C_D,alpha.
    pub cd_alpha: f64,
    /// Pitch-stability derivative C_M,alpha (negative when statically stable).
    pub cm_alpha: f64,
    /// Pitch-damping derivative C_M,q (negative).
    pub cm_q: f64,
}

impl AeroCoefficients {
    /// Every coefficient finite, and C_L > 0 (the airplane must be lifting: CD/CL and Eq. 8 divide by it).
    /// A positive `cm_alpha` (statically unstable) is allowed: it is physics to report, not an error.
    pub fn validate(&self) -> Result<(), InputError> {
        positive("aero.cl", self.cl)?;
        finite("aero.cd", self.cd)?;
        finite("aero.cl_alpha", self.cl_alpha)?;
        finite("aero.cd_alpha", self.cd_alpha)?;
        finite("aero.cm_alpha", self.cm_alpha)?;
        finite("aero.cm_q", self.cm_q)?;
        Ok(())
    }

    /// The drag-to-lift ratio C_D/C_L used by Eqs. (11) and (38).
    pub fn cd_over_cl(&self) -> f64 {
        self.cd / self.cl
    }
}

/// Thrust at equilibrium and its offsets from the center of gravity (Eq. 4).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Thrust {
    /// Thrust force F_T.
    pub thrust: Newtons,
    /// Change of thrust with airspeed, dF_T/dV.
    pub dthrust_dv: NewtonSecondsPerMeter,
    /// Thrust angle alpha_T from the body x axis (the nomenclature's sigma_T).
    pub angle: Radians,
    /// Axial thrust offset x_T in body-fixed coordinates.
    pub x_offset: Meters,
    /// Normal thrust offset z_T in body-fixed coordinates.
    pub z_offset: Meters,
}

impl Thrust {
    /// Every field finite.
    pub fn validate(&self) -> Result<(), InputError> {
        finite("thrust.thrust", self.thrust.0)?;
        finite("thrust.dthrust_dv", self.dthrust_dv.0)?;
        finite("thrust.angle", self.angle.0)?;
        finite("thrust.x_offset", self.x_offset.0)?;
        finite("thrust.z_offset", self.z_offset.0)?;
        Ok(())
    }
}

/// A parabolic drag polar `C_D = C_Dp + C_L^2 / (pi e R_A)`, as used by Eqs. (41) and (44)-(46).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct DragPolar {
    /// Parasitic drag coefficient C_Dp.
    pub cd0: f64,
    /// Oswald efficiency factor e.
    pub oswald: f64,
    /// Aspect ratio R_A.
    pub aspect_ratio: f64,
}

impl DragPolar {
    /// `cd0` finite and not negative, `oswald` and `aspect_ratio` finite and positive.
    pub fn validate(&self) -> Result<(), InputError> {
        crate::error::non_negative("aero.cd0", self.cd0)?;
        positive("aero.oswald", self.oswald)?;
        positive("aero.aspect_ratio", self.aspect_ratio)?;
        Ok(())
    }

    /// `1 / (pi e R_A)`, the induced-drag factor.
    pub fn induced_factor(&self) -> f64 {
        1.0 / (std::f64::consts::PI * self.oswald * self.aspect_ratio)
    }

    /// Drag coefficient at lift coefficient `cl` (the polar in Eq. 41).
    pub fn cd(&self, cl: f64) -> f64 {
        self.cd0 + cl * cl * self.induced_factor()
    }

    /// `C_D,alpha = 2 C_L,alpha C_L / (pi e R_A)`, Eq. (44).
    pub fn cd_alpha(&self, cl: f64, cl_alpha: f64) -> f64 {
        2.0 * cl_alpha * cl * self.induced_factor()
    }
}

/// Everything Eq. (4) needs: a dimensional case.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Case {
    /// The airplane.
    pub airplane: Airplane,
    /// The equilibrium condition.
    pub condition: FlightCondition,
    /// The aerodynamic coefficients.
    pub aero: AeroCoefficients,
    /// Thrust; `None` is thrust aligned with the center of gravity and independent of airspeed.
    pub thrust: Option<Thrust>,
}

impl Case {
    /// All inputs checked (see each part's `validate`).
    pub fn validate(&self) -> Result<(), InputError> {
        self.airplane.validate()?;
        self.condition.validate()?;
        self.validate_coefficients()
    }

    /// The checks of [`Case::validate`] after the airplane's and the condition's, for a caller that has
    /// checked those two itself (in that order or the other: an error found there comes first either way).
    pub(crate) fn validate_coefficients(&self) -> Result<(), InputError> {
        self.aero.validate()?;
        if let Some(thrust) = &self.thrust {
            thrust.validate()?;
        }
        Ok(())
    }

    /// The reference scales V0 and cbar of this case (Eq. 3).
    pub fn scales(&self) -> ReferenceScales {
        ReferenceScales {
            airspeed: self.condition.airspeed,
            chord: self.airplane.chord,
        }
    }

    /// The dimensionless derivatives of Eq. (4), validated.
    pub fn derivatives(&self) -> Result<Derivatives, InputError> {
        self.validate()?;
        Ok(reduce(self))
    }

    /// The model Eq. (1) is built from: the derivatives, C_D/C_L and the reference scales.
    pub fn model(&self) -> Result<crate::Model, InputError> {
        Ok(self.model_of(self.derivatives()?))
    }

    /// [`Case::model`] from this case's derivatives already computed (by [`Case::derivatives`]), so a
    /// caller that needs them for more than the model resolves them once.
    pub(crate) fn model_of(&self, derivatives: Derivatives) -> crate::Model {
        crate::Model {
            derivatives,
            extras: [0.0; 8],
            cd_over_cl: Some(self.aero.cd_over_cl()),
            scales: Some(self.scales()),
        }
    }

    /// The Mechanics of Flight general-aviation airplane behind the paper's Results (W = 2800 lbf,
    /// S = 185 ft^2, b = 33 ft, cbar = S/b, I_yy = 3000 slug ft^2, sea level, 180 ft/s), in SI units.
    /// C_L is the printed 0.393 (trim gives 0.39304).
    pub fn mechanics_of_flight() -> Self {
        const FT: f64 = 0.3048;
        const LBF: f64 = 4.448_221_615_260_5;
        const SLUG: f64 = LBF / FT;
        let wing_area = 185.0 * FT * FT;
        let span = 33.0 * FT;
        Self {
            airplane: Airplane {
                mass: Kilograms(2800.0 * LBF / STANDARD_GRAVITY),
                wing_area: SquareMeters(wing_area),
                chord: Meters(wing_area / span),
                iyy: KilogramSquareMeters(3000.0 * SLUG * FT * FT),
            },
            condition: FlightCondition::new(
                MetersPerSecond(180.0 * FT),
                KilogramsPerCubicMeter(0.002377 * SLUG / (FT * FT * FT)),
            ),
            aero: AeroCoefficients {
                cl: 0.393,
                cd: 0.050,
                cl_alpha: 4.40,
                cd_alpha: 0.35,
                cm_alpha: -0.68,
                cm_q: -9.95,
            },
            thrust: None,
        }
    }
}

/// Eq. (4): the dimensionless derivatives of a dimensional case.
///
/// With `k = rho A_w cbar / 2m` and `k_M = rho A_w cbar^3 / 8 I_yy`:
/// `R_x = k [-C_D + cos(alpha_T) F_T,V / (rho A_w V0)]`,
/// `R_z = k [-C_L - sin(alpha_T) F_T,V / (rho A_w V0)]`,
/// `R_M = 2 k_M (-F_T / (rho V0^2 A_w / 2) + F_T,V / (rho V0 A_w)) (z_T cos alpha_T + x_T sin alpha_T) / cbar`,
/// `R_g = g cbar / 2V0^2`, `R_x,alpha = k (C_L - C_D,alpha) / 2`, `R_z,alpha = k (-C_L,alpha - C_D) / 2`,
/// `R_M,alpha = k_M C_M,alpha`, `R_M,q = k_M C_M,q`.
///
/// The case is not validated here; [`Case::derivatives`] is the checked entry point.
pub fn reduce(case: &Case) -> Derivatives {
    let a = &case.airplane;
    let c = &case.condition;
    let aero = &case.aero;
    let rho = c.density.0;
    let s = a.wing_area.0;
    let cbar = a.chord.0;
    let v0 = c.airspeed.0;
    let k = rho * s * cbar / (2.0 * a.mass.0);
    let k_m = rho * s * cbar.powi(3) / (8.0 * a.iyy.0);

    let (dtdv_x, dtdv_z, rm) = match &case.thrust {
        None => (0.0, 0.0, 0.0),
        Some(t) => {
            let (sin, cos) = t.angle.0.sin_cos();
            let dtdv = t.dthrust_dv.0 / (rho * s * v0);
            let arm = (t.z_offset.0 * cos + t.x_offset.0 * sin) / cbar;
            let rm = 2.0 * k_m * (-t.thrust.0 / (0.5 * rho * v0 * v0 * s) + dtdv) * arm;
            (cos * dtdv, sin * dtdv, rm)
        }
    };

    Derivatives {
        rx: k * (-aero.cd + dtdv_x),
        rz: k * (-aero.cl - dtdv_z),
        rm,
        rg: c.gravity.0 * cbar / (2.0 * v0 * v0),
        rx_alpha: 0.5 * k * (aero.cl - aero.cd_alpha),
        rz_alpha: 0.5 * k * (-aero.cl_alpha - aero.cd),
        rm_alpha: k_m * aero.cm_alpha,
        rm_q: k_m * aero.cm_q,
    }
}
