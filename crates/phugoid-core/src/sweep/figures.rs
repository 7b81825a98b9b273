//! The sweeps behind the paper's Figures 1-3: Eq. (11) (`classic`), Eq. (38) (`phillips_level`) and the
//! exact solution against C_M,alpha, L/D and C_M,q, every other input held at the Results example
//! ([`crate::Case::mechanics_of_flight`], dimensional, so each swept coefficient enters the derivatives
//! through Eq. 4).

use super::{Axis, Parameter, SweepError, SweepSpec};
use crate::spec::{CaseSpec, DimensionalSpec};
use crate::{Case, Method};

/// The figures available: `(number, parameter, caption)`.
pub const FIGURES: [(u32, Parameter, &str); 3] = [
    (
        1,
        Parameter::CmAlpha,
        "Effect of pitch stability on the dimensionless phugoid eigenvalues",
    ),
    (
        2,
        Parameter::LiftToDrag,
        "Effect of lift-to-drag ratio on the dimensionless phugoid eigenvalues",
    ),
    (
        3,
        Parameter::CmQ,
        "Effect of pitch damping on the dimensionless phugoid eigenvalues",
    ),
];

/// The methods a figure compares: exact, Eq. (11), Eq. (38).
pub const FIGURE_METHODS: [Method; 3] = [Method::Exact, Method::Classic, Method::PhillipsLevel];

fn base() -> CaseSpec {
    CaseSpec::Dimensional(DimensionalSpec::from_case(&Case::mechanics_of_flight()))
}

/// The axis of figure `n` (see [`figure`]).
fn axis(n: u32) -> Result<Axis, SweepError> {
    match n {
        1 => Axis::log(Parameter::CmAlpha, -0.01, -10.0, 201),
        2 => Axis::linear(Parameter::LiftToDrag, 2.0, 30.0, 141),
        3 => Axis::log(Parameter::CmQ, -1.0, -100.0, 201),
        other => Err(SweepError::UnknownFigure(other)),
    }
}

/// The sweep of the paper's Figure `n` (1, 2 or 3) with the methods of [`FIGURE_METHODS`] (the others can
/// be added with [`SweepSpec::with_methods`]).
pub fn figure(n: u32) -> Result<SweepSpec, SweepError> {
    let axis = axis(n)?;
    let caption = FIGURES.iter().find(|f| f.0 == n).map_or("", |f| f.2);
    let mut spec = SweepSpec::new(base(), vec![axis]).with_methods(&FIGURE_METHODS);
    spec.title = format!("Fig. {n}: {caption} (exact, Eq. 11, Eq. 38)");
    Ok(spec)
}

/// What `phugoid sweep` runs without arguments: Figure 1.
pub fn default_sweep() -> SweepSpec {
    // Figure 1 is defined by constants known to be valid.
    match figure(1) {
        Ok(spec) => spec,
        Err(_) => unreachable!("figure 1 is a valid constant sweep"),
    }
}
