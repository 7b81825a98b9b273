//! One airplane, every method: the exact phugoid and short period, each approximation beside it, the
//! ratios and the damping split. This is what `phugoid analyze` and the Python result object show.

use crate::approx::{estimate, Method, NotApplicable};
use crate::damping::{DampingSplit, PhugoidRatios};
use crate::error::Error;
use crate::exact::{self, ExactSolution};
use crate::mode::{ModeCharacteristics, ModeSolution};
use crate::units::{PerSecondRate, ReferenceScales};
use crate::Model;

/// The phugoid by one approximation, or why there is none.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Approximation {
    /// The method.
    pub method: Method,
    /// Its phugoid, or why the method does not apply.
    pub result: Result<ModeSolution, NotApplicable>,
}

/// Everything known about one model's phugoid.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// The model analysed.
    pub model: Model,
    /// The exact solution of Eq. (1).
    pub exact: ExactSolution,
    /// Every approximation, in the order of [`Method::APPROXIMATIONS`].
    pub approximations: Vec<Approximation>,
    /// Eqs. (35)-(37), where defined.
    pub ratios: Result<PhugoidRatios, NotApplicable>,
    /// The damping split per unit tau: Eq. (38) form when C_D/C_L is known, Eq. (34) form otherwise.
    pub damping: Result<DampingSplit<f64>, NotApplicable>,
}

impl Analysis {
    /// Analyse a validated model.
    pub fn new(model: &Model) -> Result<Self, Error> {
        model.validate()?;
        let d = &model.derivatives;
        let exact = exact::solve(d)?;
        let approximations = Method::APPROXIMATIONS
            .into_iter()
            .map(|method| Approximation {
                method,
                result: estimate(method, model),
            })
            .collect();
        let ratios = PhugoidRatios::new(d);
        let damping = ratios.map(|r| match model.cd_over_cl {
            Some(cdcl) => DampingSplit::level(d, &r, cdcl),
            None => DampingSplit::general(d, &r),
        });
        Ok(Self {
            model: *model,
            exact,
            approximations,
            ratios,
            damping,
        })
    }

    /// The phugoid by `method` (`exact` included).
    pub fn phugoid(&self, method: Method) -> Result<ModeSolution, NotApplicable> {
        if method == Method::Exact {
            return Ok(self.exact.phugoid);
        }
        self.approximations
            .iter()
            .find(|a| a.method == method)
            .map(|a| a.result)
            .unwrap_or(Err(NotApplicable::Singular("method not evaluated")))
    }

    /// The reference scales, when the model has them.
    pub fn scales(&self) -> Option<ReferenceScales> {
        self.model.scales
    }

    /// Dimensional characteristics of a mode, when the scales are known.
    pub fn characteristics(&self, mode: &ModeSolution) -> Option<ModeCharacteristics> {
        self.model
            .scales
            .map(|s| ModeCharacteristics::new(&mode.roots, &s))
    }

    /// The damping split in 1/s, when the scales are known.
    pub fn damping_per_second(&self) -> Option<DampingSplit<PerSecondRate>> {
        let scales = self.model.scales?;
        self.damping.ok().map(|d| d.per_second(&scales))
    }
}
