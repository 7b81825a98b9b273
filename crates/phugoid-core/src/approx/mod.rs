//! The closed-form phugoid approximations, one file per family, and the [`Method`] names shared by the
//! CLI, JSON, CSV and Python.

pub mod bloy;
pub mod classic;
pub mod phillips;

use crate::damping::PhugoidRatios;
use crate::mode::{ModeSolution, Roots};
use crate::Model;
use std::fmt;
use std::str::FromStr;

/// A way to obtain the phugoid. The names (see [`Method::name`]) are the same everywhere.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Method {
    /// The eigenvalues of Eq. (1).
    Exact,
    /// Lanchester's undamped frequency `sqrt(2) R_g` (the imaginary part of Eq. 11 without drag).
    Lanchester,
    /// The classic constant-angle-of-attack approximation, Eqs. (11)-(12).
    Classic,
    /// Bloy's approximation, Eqs. (6)-(7).
    Bloy,
    /// Phillips' approximation, Eq. (34), with the eigenvector of Eq. (20).
    Phillips,
    /// Phillips' approximation for level flight with speed-independent aligned thrust, Eq. (38), with Eq. (20).
    PhillipsLevel,
    /// The quadratic of Eq. (22) with the complex coefficients of Eqs. (16)-(17) and Eq. (33), with Eq. (20).
    PhillipsQuadratic,
}

impl Method {
    /// Every method, exact first.
    pub const ALL: [Method; 7] = [
        Method::Exact,
        Method::Lanchester,
        Method::Classic,
        Method::Bloy,
        Method::Phillips,
        Method::PhillipsLevel,
        Method::PhillipsQuadratic,
    ];

    /// The approximations (every method but `exact`).
    pub const APPROXIMATIONS: [Method; 6] = [
        Method::Lanchester,
        Method::Classic,
        Method::Bloy,
        Method::Phillips,
        Method::PhillipsLevel,
        Method::PhillipsQuadratic,
    ];

    /// The name used in the CLI, JSON, CSV and Python.
    pub fn name(self) -> &'static str {
        match self {
            Method::Exact => "exact",
            Method::Lanchester => "lanchester",
            Method::Classic => "classic",
            Method::Bloy => "bloy",
            Method::Phillips => "phillips",
            Method::PhillipsLevel => "phillips_level",
            Method::PhillipsQuadratic => "phillips_quadratic",
        }
    }

    /// The paper's equations behind the method.
    pub fn equations(self) -> &'static str {
        match self {
            Method::Exact => "Eq. (1)",
            Method::Lanchester => "Eq. (11), drag neglected",
            Method::Classic => "Eqs. (11)-(12)",
            Method::Bloy => "Eqs. (6)-(7)",
            Method::Phillips => "Eqs. (34), (20)",
            Method::PhillipsLevel => "Eqs. (38), (20)",
            Method::PhillipsQuadratic => "Eqs. (22), (16)-(17), (33), (20)",
        }
    }

    /// True when the method needs C_D/C_L (Eqs. 11 and 38).
    pub fn needs_drag_to_lift(self) -> bool {
        matches!(self, Method::Classic | Method::PhillipsLevel)
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// An unknown method name.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("method = {name:?}: expected one of exact, lanchester, classic, bloy, phillips, phillips_level, phillips_quadratic")]
pub struct UnknownMethod {
    /// The name given.
    pub name: String,
}

impl FromStr for Method {
    type Err = UnknownMethod;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Method::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| UnknownMethod { name: s.to_owned() })
    }
}

/// Why a method gives no result for a model. This is a result to report, not an error.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum NotApplicable {
    /// Eqs. (11) and (38) need C_D/C_L, which the model does not give.
    #[error("needs C_D/C_L")]
    NeedsDragToLift,
    /// A denominator of the closed form vanishes (e.g. `R_M,alpha = 0` in Eq. 6, or
    /// `R_M,alpha - R_z,alpha R_M,q = 0` in Eqs. 35-37).
    #[error("singular: {0}")]
    Singular(&'static str),
    /// Eq. (33) takes the square root of `R_g R_za`, negative here (statically unstable airplane).
    #[error("no natural frequency: R_g R_za < 0 in Eq. (33)")]
    NoNaturalFrequency,
}

/// The phugoid by `method` (any approximation; `Method::Exact` is answered by [`crate::exact::solve`] and
/// here gives the same).
pub fn estimate(method: Method, model: &Model) -> Result<ModeSolution, NotApplicable> {
    let d = &model.derivatives;
    let drag_to_lift = || model.cd_over_cl.ok_or(NotApplicable::NeedsDragToLift);
    let solution = match method {
        Method::Exact => exact_phugoid(model)?,
        Method::Lanchester => classic::lanchester(d),
        Method::Classic => classic::classic(d, drag_to_lift()?),
        Method::Bloy => bloy::bloy(d)?,
        Method::Phillips => phillips::phillips(d)?,
        Method::PhillipsLevel => phillips::phillips_level(d, drag_to_lift()?)?,
        Method::PhillipsQuadratic => phillips::phillips_quadratic(d)?,
    };
    finite(solution.roots)?;
    Ok(solution)
}

/// The phugoid roots by `method`, without the eigenvector: what a sweep or a vectorized call that reports
/// eigenvalues needs, at a fraction of [`estimate`]'s cost. Same roots, same "not applicable" cases.
pub fn estimate_roots(method: Method, model: &Model) -> Result<Roots, NotApplicable> {
    let d = &model.derivatives;
    let drag_to_lift = || model.cd_over_cl.ok_or(NotApplicable::NeedsDragToLift);
    let roots = match method {
        Method::Exact => exact_phugoid(model)?.roots,
        Method::Lanchester => classic::lanchester_roots(d),
        Method::Classic => classic::classic_roots(d, drag_to_lift()?),
        Method::Bloy => bloy::roots(d)?,
        Method::Phillips => phillips::eq34(d, &PhugoidRatios::new(d)?)?,
        Method::PhillipsLevel => phillips::eq38(d, drag_to_lift()?, &PhugoidRatios::new(d)?),
        Method::PhillipsQuadratic => phillips::phillips_quadratic_roots(d)?,
    };
    finite(roots)?;
    Ok(roots)
}

fn exact_phugoid(model: &Model) -> Result<ModeSolution, NotApplicable> {
    crate::exact::solve(&model.derivatives)
        .map(|s| s.phugoid)
        .map_err(|_| NotApplicable::Singular("exact solver failed"))
}

fn finite(roots: Roots) -> Result<(), NotApplicable> {
    if roots.is_finite() {
        Ok(())
    } else {
        Err(NotApplicable::Singular("non-finite result"))
    }
}
