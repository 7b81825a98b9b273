//! What a case file or a sweep describes, before it becomes a [`Model`]: a dimensional case whose density
//! may come from the standard atmosphere and whose lift and drag may come from trim and a drag polar, or the
//! eight derivatives directly, or the dimensional stability derivatives textbooks print.
//!
//! A trimmed case (the paper's Discussion) has no C_L of its own: at every airspeed
//! `C_L = W cos(gamma0) / (q A_w)` (level flight: `W / (q A_w)`),
//! `C_D = C_Dp + C_L^2 / (pi e R_A)` and `C_D,alpha` comes from Eq. (44).

use crate::case::{AeroCoefficients, Airplane, Case, DragPolar, FlightCondition, Thrust};
use crate::error::{finite, InputError};
use crate::longitudinal::reduce::{self, trimmed_lift_coefficient};
use crate::longitudinal::{DimensionalDerivatives, ExtraCoefficients};
use crate::units::{KilogramsPerCubicMeter, Meters, MetersPerSecond, MetersPerSecondSquared};
use crate::{atmosphere, Model};

/// Where the density comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Air {
    /// Given directly.
    Density(KilogramsPerCubicMeter),
    /// From the standard atmosphere at this geopotential altitude.
    Altitude(Meters),
}

/// Where lift and drag come from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LiftDrag {
    /// C_L, C_D and C_D,alpha given.
    Given {
        /// C_L.
        cl: f64,
        /// C_D.
        cd: f64,
        /// C_D,alpha.
        cd_alpha: f64,
    },
    /// C_L from trim (`W cos(gamma0) / (q A_w)`), C_D and C_D,alpha from the polar (Eqs. 41, 44). If `cl` is given it is
    /// used instead of trim.
    Polar {
        /// The drag polar.
        polar: DragPolar,
        /// A fixed C_L; `None` trims (`C_L = W / q A_w`).
        cl: Option<f64>,
    },
}

/// A dimensional case in its most general form.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DimensionalSpec {
    /// Mass, wing, inertia.
    pub airplane: Airplane,
    /// Equilibrium airspeed.
    pub airspeed: MetersPerSecond,
    /// Density or altitude.
    pub air: Air,
    /// Gravity.
    pub gravity: MetersPerSecondSquared,
    /// Lift and drag.
    pub lift_drag: LiftDrag,
    /// C_L,alpha.
    pub cl_alpha: f64,
    /// C_M,alpha.
    pub cm_alpha: f64,
    /// C_M,q.
    pub cm_q: f64,
    /// Thrust, if any.
    pub thrust: Option<Thrust>,
    /// The full model's coefficients and climb angle (all zero: the paper's model).
    pub extra: ExtraCoefficients,
}

/// A case as a user gives it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CaseSpec {
    /// Dimensional data (SI).
    Dimensional(DimensionalSpec),
    /// The eight derivatives and the full model's terms (with optional C_D/C_L and scales).
    Derivatives(Model),
    /// Dimensional stability derivatives per unit mass and inertia (`[dimensional_derivatives]`).
    DimensionalDerivatives(DimensionalDerivatives),
}

impl DimensionalSpec {
    /// A spec that is exactly `case`.
    pub fn from_case(case: &Case) -> Self {
        Self {
            airplane: case.airplane,
            airspeed: case.condition.airspeed,
            air: Air::Density(case.condition.density),
            gravity: case.condition.gravity,
            lift_drag: LiftDrag::Given {
                cl: case.aero.cl,
                cd: case.aero.cd,
                cd_alpha: case.aero.cd_alpha,
            },
            cl_alpha: case.aero.cl_alpha,
            cm_alpha: case.aero.cm_alpha,
            cm_q: case.aero.cm_q,
            thrust: case.thrust,
            extra: ExtraCoefficients::default(),
        }
    }

    /// The density, from the atmosphere where an altitude is given.
    pub fn density(&self) -> Result<KilogramsPerCubicMeter, InputError> {
        match self.air {
            Air::Density(d) => Ok(d),
            Air::Altitude(h) => Ok(atmosphere::standard(h)?.density),
        }
    }

    /// The concrete [`Case`]: density resolved, C_L trimmed and drag from the polar where asked, validated.
    pub fn case(&self) -> Result<Case, InputError> {
        self.case_with_density(self.density()?)
    }

    /// [`DimensionalSpec::case`] with the density already resolved from `self.air` (by
    /// [`DimensionalSpec::density`]): a sweep resolves it once for the points that share their air.
    pub(crate) fn case_with_density(
        &self,
        density: KilogramsPerCubicMeter,
    ) -> Result<Case, InputError> {
        let condition = FlightCondition {
            airspeed: self.airspeed,
            density,
            gravity: self.gravity,
        };
        condition.validate()?;
        self.airplane.validate()?;
        let (cl, cd, cd_alpha) = match self.lift_drag {
            LiftDrag::Given { cl, cd, cd_alpha } => (cl, cd, cd_alpha),
            LiftDrag::Polar { polar, cl } => {
                polar.validate()?;
                let cl = match cl {
                    Some(cl) => finite("aero.cl", cl)?,
                    None => trimmed_lift_coefficient(
                        self.airplane.mass.0 * condition.gravity.0,
                        condition.dynamic_pressure(),
                        self.airplane.wing_area.0,
                        self.extra.climb_angle,
                    ),
                };
                finite("aero.cl_alpha", self.cl_alpha)?;
                (cl, polar.cd(cl), polar.cd_alpha(cl, self.cl_alpha))
            }
        };
        let case = Case {
            airplane: self.airplane,
            condition,
            aero: AeroCoefficients {
                cl,
                cd,
                cl_alpha: self.cl_alpha,
                cd_alpha,
                cm_alpha: self.cm_alpha,
                cm_q: self.cm_q,
            },
            thrust: self.thrust,
        };
        // The condition and the airplane are checked above (before the polar uses them).
        case.validate_coefficients()?;
        Ok(case)
    }

    /// The model: [`DimensionalSpec::case`] reduced by Eq. (4) and, for the full model's coefficients,
    /// [`reduce::from_case`].
    pub fn model(&self) -> Result<Model, InputError> {
        let case = self.case()?;
        let full = reduce::from_case(&case, &self.extra)?;
        Ok(Model {
            extras: full.extras(),
            ..case.model()?
        })
    }
}

impl CaseSpec {
    /// The model the solvers take (Eq. 1, or the full model where its terms are given).
    pub fn model(&self) -> Result<Model, InputError> {
        match self {
            CaseSpec::Dimensional(spec) => spec.model(),
            CaseSpec::Derivatives(model) => {
                model.validate()?;
                Ok(*model)
            }
            CaseSpec::DimensionalDerivatives(d) => Ok(Model {
                scales: Some(d.scales()),
                ..Model::from_full(&d.reduce()?)
            }),
        }
    }
}
