//! One airplane, every method: the exact phugoid and short period, each approximation beside it, the
//! ratios and the damping split. This is what `phugoid analyze` and the Python result object show.

use crate::approx::{estimate, Method, NotApplicable};
use crate::damping::{DampingSplit, PhugoidRatios};
use crate::error::Error;
use crate::exact::ExactSolution;
use crate::longitudinal::{phillips_full, ModelKind};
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
    /// The exact solution of Eq. (1), of the full model where its terms are given.
    pub exact: ExactSolution,
    /// Every approximation, in the order of [`Method::APPROXIMATIONS`].
    pub approximations: Vec<Approximation>,
    /// Eqs. (35)-(37), where defined: of the paper's model, or `phillips_full`'s for the full model
    /// ([`damping_split`]).
    pub ratios: Result<PhugoidRatios, NotApplicable>,
    /// The damping split per unit tau ([`damping_split`]).
    pub damping: Result<DampingSplit<f64>, NotApplicable>,
}

impl Analysis {
    /// Analyse a validated model.
    pub fn new(model: &Model) -> Result<Self, Error> {
        model.validate()?;
        let exact = crate::longitudinal::exact::solve(&model.full())?;
        let approximations = Method::APPROXIMATIONS
            .into_iter()
            .map(|method| Approximation {
                method,
                result: estimate(method, model),
            })
            .collect();
        let split = damping_split(model);
        let ratios = split.map(|(r, _)| r);
        let damping = split.map(|(_, s)| s);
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

/// Eqs. (35)-(37) and the damping split per unit tau. For the paper's model (every new term zero): of its
/// derivatives, Eq. (38) form when C_D/C_L is known, Eq. (34) form otherwise. For the full model:
/// `phillips_full`'s ratios (Eqs. 35'-37', `docs/phillips-full.md`) in the Eq. (34) form, so that the
/// three parts are the terms of the approximation that keeps the full model's terms and sum to minus its
/// real part (Eq. 38's drag term `R_g C_D/C_L` assumes level flight with `R_z = -2 R_g`, Eqs. 8-9, which
/// a climb or a C_L,u breaks).
pub fn damping_split(model: &Model) -> Result<(PhugoidRatios, DampingSplit<f64>), NotApplicable> {
    let full = model.full();
    if full.kind() == ModelKind::Full {
        let r = phillips_full::ratios(&full)?;
        return Ok((r, DampingSplit::general(&full.effective(), &r)));
    }
    let d = &model.derivatives;
    let r = PhugoidRatios::new(d)?;
    let split = match model.cd_over_cl {
        Some(cdcl) => DampingSplit::level(d, &r, cdcl),
        None => DampingSplit::general(d, &r),
    };
    Ok((r, split))
}

/// The equations behind an analysis's derived figures ([`damping_split`], [`natural_frequency`]), as
/// reports label them: one rule for the JSON report, the text report and the sweep's help.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Equations {
    /// The ratios R_s, R_d, R_p: [`PAPER_RATIOS`] or [`FULL_RATIOS`].
    pub ratios: &'static str,
    /// The damping split's form as a value (`"Eq. (38)"` or `"Eq. (34)"`).
    pub damping_form: &'static str,
    /// The damping split's form as a phrase, with whose ratios it is written in.
    pub split: &'static str,
    /// The undamped natural frequency ([`natural_frequency`]).
    pub natural_frequency: &'static str,
}

/// The ratios' equations of the paper's model.
pub const PAPER_RATIOS: &str = "Eqs. 35-37";
/// The ratios' equations of the full model (`docs/phillips-full.md`).
pub const FULL_RATIOS: &str = "Eqs. 35'-37', phillips_full";

/// Where [`damping_split`]'s and [`natural_frequency`]'s numbers come from, for reports.
pub fn equations(model: &Model) -> Equations {
    if model.full().kind() == ModelKind::Full {
        Equations {
            ratios: FULL_RATIOS,
            damping_form: "Eq. (34)",
            split: "Eq. (34) form, phillips_full",
            natural_frequency: "Eq. (33'), phillips_full",
        }
    } else if model.cd_over_cl.is_some() {
        Equations {
            ratios: PAPER_RATIOS,
            damping_form: "Eq. (38)",
            split: "Eq. (38) form",
            natural_frequency: "Eqs. (33), (39)",
        }
    } else {
        Equations {
            ratios: PAPER_RATIOS,
            damping_form: "Eq. (34)",
            split: "Eq. (34) form",
            natural_frequency: "Eqs. (33), (39)",
        }
    }
}

/// The phugoid's undamped natural frequency of the approximation whose ratios [`damping_split`] gives,
/// per unit tau and in rad/s (where the scales are known), each where it is real. For the paper's model
/// Eq. (33), `sqrt(R_g R_z,alpha)`, and Eq. (39) in rad/s as the paper writes it, `(2 V0 / cbar) R_g
/// sqrt(2 R_s)`; for the full model `phillips_full`'s Eq. (33') ([`phillips_full::natural_frequency`]),
/// in rad/s times `2 V0 / cbar` (Eq. 39's level-flight `R_z = -2 R_g` does not hold in a climb or with
/// C_L,u).
pub fn natural_frequency(model: &Model) -> NaturalFrequency {
    let full = model.full();
    if full.kind() == ModelKind::Full {
        let w = phillips_full::natural_frequency(&full).ok();
        return NaturalFrequency {
            per_tau: w,
            per_second: w.zip(model.scales).map(|(w, s)| s.rate_per_second(w).0),
        };
    }
    let d = &model.derivatives;
    NaturalFrequency {
        per_tau: crate::approx::phillips::natural_frequency(d).ok(),
        per_second: model
            .scales
            .and_then(|s| crate::damping::natural_frequency_per_second(d, &s).ok())
            .map(|w| w.0),
    }
}

/// [`natural_frequency`]'s values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NaturalFrequency {
    /// Per unit tau, where real.
    pub per_tau: Option<f64>,
    /// In rad/s, where real and the scales are known.
    pub per_second: Option<f64>,
}
