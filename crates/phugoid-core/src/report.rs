//! The result of one analysis as plain data (feature `serde`): what `phugoid analyze --format json` prints
//! and what Python's `Analysis.to_dict()` returns, field for field. Everything is copied from an
//! [`Analysis`]; nothing is computed here that the core does not already compute.
//!
//! Complex numbers are `[re, im]`; per-tau values are dimensionless (tau = 2 V0 t / cbar, Eq. 3), the
//! `*_s` / `*_per_s` values are in seconds and 1/s and present only when the reference scales are known.

use crate::handling::{self, Category, Class, Criteria, HandlingQualities, ModeMeasures};
use crate::import::Provenance;
use crate::longitudinal::{FullDerivatives, ModelKind};
use crate::mode::AmplitudeTime;
use crate::{Analysis, Complex64, Derivatives, Method, ModeSolution};
use serde::ser::{SerializeMap, Serializer};
use serde::Serialize;
use std::collections::BTreeMap;

/// `[re, im]`.
pub type Pair = [f64; 2];

fn pair(z: Complex64) -> Pair {
    [z.re, z.im]
}

/// One mode (a phugoid by one method, or the exact short period).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeReport {
    /// The paper's equations behind the method.
    pub equations: &'static str,
    /// For the full model, the terms the method neglects (absent for the paper's model and for `exact`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub neglects: Option<&'static str>,
    /// The governing root per unit tau: the upper-half-plane one of a complex pair, the larger real root
    /// otherwise.
    pub eigenvalue: Pair,
    /// Both roots per unit tau.
    pub roots: [Pair; 2],
    /// Eigenvector of `eigenvalue` (v, alpha, q, xi, zeta, theta), normalized as the paper prints; `None`
    /// where the method gives none.
    pub eigenvector: Option<Vec<Pair>>,
    /// A complex pair?
    pub oscillatory: bool,
    /// Growing (`Re > 0`)?
    pub divergent: bool,
    /// The eigenvalue in 1/s.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub eigenvalue_per_s: Option<Pair>,
    /// Period `2 pi / omega_d`, s.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub period_s: Option<f64>,
    /// `-(l1 + l2) / (2 sqrt(l1 l2))` with its sign; absent for real roots of opposite signs.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping_ratio: Option<f64>,
    /// Time to half amplitude, s (convergent modes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time_to_half_s: Option<f64>,
    /// Time to double amplitude, s (divergent modes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time_to_double_s: Option<f64>,
    /// Undamped natural frequency per unit tau, `sqrt(|l1 l2|)`.
    pub undamped_frequency: f64,
    /// Damped frequency per unit tau (`Im`, 0 when not oscillatory).
    pub damped_frequency: f64,
    /// `ln 2 / |Re|` in tau (convergent modes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time_to_half: Option<f64>,
    /// `ln 2 / Re` in tau (divergent modes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time_to_double: Option<f64>,
    /// Undamped natural frequency, rad/s.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub undamped_frequency_per_s: Option<f64>,
    /// Damped frequency, rad/s.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damped_frequency_per_s: Option<f64>,
}

fn halves<T>(t: Option<AmplitudeTime<T>>) -> (Option<T>, Option<T>) {
    match t {
        Some(AmplitudeTime::Half(t)) => (Some(t), None),
        Some(AmplitudeTime::Double(t)) => (None, Some(t)),
        None => (None, None),
    }
}

impl ModeReport {
    fn new(analysis: &Analysis, method: Method, mode: &ModeSolution) -> Self {
        let c = analysis.characteristics(mode);
        let r = &mode.roots;
        let [r1, r2] = r.both();
        let (half_s, double_s) = halves(c.and_then(|c| c.amplitude_time));
        let (half, double) = halves(r.amplitude_time());
        let full = analysis.model.kind() == ModelKind::Full;
        Self {
            equations: method.equations(),
            neglects: Some(method.neglects()).filter(|n| full && !n.is_empty()),
            eigenvalue: pair(r.dominant()),
            roots: [pair(r1), pair(r2)],
            eigenvector: mode
                .eigenvector
                .as_ref()
                .map(|v| v.iter().map(|z| pair(*z)).collect()),
            oscillatory: r.is_oscillatory(),
            divergent: r.is_divergent(),
            eigenvalue_per_s: c.map(|c| pair(c.eigenvalue.0)),
            period_s: c.and_then(|c| c.period.map(|p| p.0)),
            // Without scales the damping ratio is still defined (it is dimensionless).
            damping_ratio: r.damping_ratio(),
            time_to_half_s: half_s.map(|t| t.0),
            time_to_double_s: double_s.map(|t| t.0),
            undamped_frequency: r.undamped_frequency(),
            damped_frequency: r.damped_frequency(),
            time_to_half: half,
            time_to_double: double,
            undamped_frequency_per_s: c.map(|c| c.undamped_frequency.0),
            damped_frequency_per_s: c.map(|c| c.damped_frequency.0),
        }
    }
}

/// Methods in the order of [`Method::ALL`], serialized as a map in that order.
#[derive(Debug, Clone, PartialEq)]
pub struct Modes(pub Vec<(&'static str, ModeReport)>);

impl Serialize for Modes {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            map.serialize_entry(k, v)?;
        }
        map.end()
    }
}

/// The derivatives of the model: the eight of Eq. (4) and, for the full model, its new terms by their
/// names ([`FullDerivatives::EXTRA_NAMES`]; absent for the paper's model, so its report is unchanged).
#[derive(Debug, Clone, PartialEq)]
pub struct DerivativesReport {
    /// The eight derivatives (R_x, R_z, R_M without their speed parts).
    pub base: Derivatives,
    /// The new terms, for the full model.
    pub extras: Option<[f64; 8]>,
}

impl Serialize for DerivativesReport {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let extras = self
            .extras
            .map_or(0, |_| FullDerivatives::EXTRA_NAMES.len());
        let mut map = s.serialize_map(Some(Derivatives::NAMES.len() + extras))?;
        for (k, v) in Derivatives::NAMES.iter().zip(self.base.to_array()) {
            map.serialize_entry(k, &v)?;
        }
        if let Some(e) = self.extras {
            for (k, v) in FullDerivatives::EXTRA_NAMES.iter().zip(e) {
                map.serialize_entry(k, &v)?;
            }
        }
        map.end()
    }
}

/// The ratios of Eqs. (35)-(37).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RatiosReport {
    /// R_s, Eq. (35).
    pub stability: f64,
    /// R_d, Eq. (36).
    pub pitch_damping: f64,
    /// R_p, Eq. (37).
    pub phase_divergence: f64,
}

/// The damping split `-Re(lambda)` (Eqs. 40, 42, 47), positive damps.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DampingReport {
    /// From drag (Eq. 40).
    pub drag: f64,
    /// From pitch damping (Eq. 42).
    pub pitch: f64,
    /// From phase (Eq. 47).
    pub phase: f64,
    /// The sum.
    pub total: f64,
}

/// The reference scales of Eq. (3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ScalesReport {
    /// V0, m/s.
    pub airspeed_m_s: f64,
    /// cbar, m.
    pub chord_m: f64,
}

/// What the handling-qualities verdict needs beyond the analysis: n/alpha (known for a dimensional case,
/// [`handling::n_alpha_of`]) and the criteria (every category when none is chosen).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HandlingInputs {
    /// `n/alpha = qbar S C_L,alpha / W`, g/rad, when known.
    pub n_alpha: Option<f64>,
    /// The flight-phase category and airplane class.
    pub criteria: Criteria,
}

/// The handling-qualities levels of the exact phugoid and short period (MIL-F-8785C; see
/// [`handling`]): the verdicts, laid out as `{"phugoid": {...}, "short_period": {"A": ..., "B": ..., "C":
/// ...}}`, with what they were judged against.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HandlingReport {
    /// The verdicts.
    #[serde(flatten)]
    pub verdicts: HandlingQualities,
    /// The category chosen, `None` for every category.
    pub category: Option<Category>,
    /// The airplane class given.
    pub class: Option<Class>,
    /// n/alpha, g/rad, when known and positive.
    pub n_alpha: Option<f64>,
    /// Why the short-period frequency criterion (CAP, Figures 1-3) is absent, when it is.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cap_omitted: Option<String>,
}

impl HandlingReport {
    /// The verdict of the exact modes of `analysis`, `None` without the reference scales (the criteria are
    /// in seconds).
    pub fn new(analysis: &Analysis, inputs: &HandlingInputs) -> Option<Self> {
        let phugoid = analysis.characteristics(&analysis.exact.phugoid)?;
        let short_period = analysis.characteristics(&analysis.exact.short_period)?;
        let (n_alpha, cap_omitted) = match inputs.n_alpha {
            Some(n) if n.is_finite() && n > 0.0 => (Some(n), None),
            Some(n) => (
                None,
                Some(format!(
                    "n/alpha = {n} g/rad is not positive: Figures 1-3 do not apply"
                )),
            ),
            None => (
                None,
                Some(
                    "n/alpha not known: a derivative case has no C_L,alpha, weight or dynamic \
pressure (give the dimensional case)"
                        .to_owned(),
                ),
            ),
        };
        let verdicts = handling::evaluate(
            &ModeMeasures::from(&phugoid),
            &ModeMeasures::from(&short_period),
            n_alpha,
            inputs.criteria,
        )
        .ok()?;
        Some(Self {
            verdicts,
            category: inputs.criteria.category,
            class: inputs.criteria.class,
            n_alpha,
            cap_omitted,
        })
    }
}

/// Everything of one analysis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// What was analysed (a file name, an example), when the caller names it.
    pub case: Option<String>,
    /// Which model: `"phillips2000"` (every new term zero: Eq. 1) or `"full"`.
    pub model: &'static str,
    /// The eight derivatives of Eq. (1), with the full model's new terms where it is the full model.
    pub derivatives: DerivativesReport,
    /// C_D/C_L, when known.
    pub cd_over_cl: Option<f64>,
    /// V0 and cbar, when known.
    pub scales: Option<ScalesReport>,
    /// Eqs. (35)-(37), where defined.
    pub ratios: Option<RatiosReport>,
    /// The damping split in 1/s, when the scales are known.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping_per_s: Option<DampingReport>,
    /// The damping split per unit tau (known when the ratios are).
    pub damping_per_tau: Option<DampingReport>,
    /// The phugoid by every method that applies, `exact` first, in the order of [`Method::ALL`].
    pub modes: Modes,
    /// The exact short period.
    pub short_period: ModeReport,
    /// Why each absent method does not apply, by name.
    pub not_applicable: BTreeMap<&'static str, String>,
    /// The dimensionless undamped natural frequency of the approximation the ratios belong to, where
    /// real: Eq. (33) `sqrt(R_g R_z,alpha)`, or for the full model `phillips_full`'s Eq. (33')
    /// ([`crate::analysis::natural_frequency`]).
    pub natural_frequency: Option<f64>,
    /// The same in rad/s (Eq. 39; the full model: Eq. 33' times `2 V0 / cbar`), where real and the scales
    /// are known.
    pub natural_frequency_per_s: Option<f64>,
    /// The equations of `natural_frequency`: `"Eqs. (33), (39)"` or `"Eq. (33'), phillips_full"`.
    pub natural_frequency_equations: &'static str,
    /// The equations of `ratios`: `"Eqs. 35-37"` or `"Eqs. 35'-37', phillips_full"`.
    pub ratios_equations: &'static str,
    /// Which form the damping split takes: `"Eq. (38)"` (the paper's model with C_D/C_L), `"Eq. (34)"`
    /// otherwise (the full model always: its split is `phillips_full`'s).
    pub damping_form: &'static str,
    /// All six eigenvalues of Eq. (1) per unit tau: two rigid-body zeros, the phugoid pair, the short-period
    /// pair.
    pub eigenvalues: Vec<Pair>,
    /// MIL-F-8785C levels of the exact modes, when the scales are known.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub handling_qualities: Option<HandlingReport>,
    /// The exact modes' sensitivities to every input of the case, by case-file key, when the case is known
    /// ([`Report::with_sensitivities`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sensitivities: Option<crate::sensitivity::Sensitivities>,
    /// Where each key came from, when the case is more than its case file (an AVL import, overrides):
    /// what was imported and how, what the import did not give, its remarks. Values are SI and per radian.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub provenance: Option<Provenance>,
}

impl Report {
    /// The report of `analysis`; `case` names what was analysed. The handling qualities are judged in
    /// every category without n/alpha; see [`Report::with_handling`].
    pub fn new(analysis: &Analysis, case: Option<&str>) -> Self {
        Self::with_handling(analysis, case, &HandlingInputs::default())
    }

    /// The report of `analysis`, with the handling qualities judged for `handling`.
    pub fn with_handling(
        analysis: &Analysis,
        case: Option<&str>,
        handling: &HandlingInputs,
    ) -> Self {
        let m = &analysis.model;
        let mut modes = vec![(
            Method::Exact.name(),
            ModeReport::new(analysis, Method::Exact, &analysis.exact.phugoid),
        )];
        let mut not_applicable = BTreeMap::new();
        for a in &analysis.approximations {
            match &a.result {
                Ok(sol) => modes.push((a.method.name(), ModeReport::new(analysis, a.method, sol))),
                Err(why) => {
                    not_applicable.insert(a.method.name(), why.to_string());
                }
            }
        }
        let d = &m.derivatives;
        let equations = crate::analysis::equations(m);
        let natural = crate::analysis::natural_frequency(m);
        Self {
            case: case.map(str::to_owned),
            model: m.kind().name(),
            derivatives: DerivativesReport {
                base: *d,
                extras: (m.kind() == ModelKind::Full).then_some(m.extras),
            },
            cd_over_cl: m.cd_over_cl,
            scales: m.scales.map(|s| ScalesReport {
                airspeed_m_s: s.airspeed.0,
                chord_m: s.chord.0,
            }),
            ratios: analysis.ratios.ok().map(|r| RatiosReport {
                stability: r.stability,
                pitch_damping: r.pitch_damping,
                phase_divergence: r.phase_divergence,
            }),
            damping_per_s: analysis.damping_per_second().map(|d| DampingReport {
                drag: d.drag.0,
                pitch: d.pitch.0,
                phase: d.phase.0,
                total: d.total().0,
            }),
            damping_per_tau: analysis.damping.ok().map(|d| DampingReport {
                drag: d.drag,
                pitch: d.pitch,
                phase: d.phase,
                total: d.total(),
            }),
            modes: Modes(modes),
            short_period: ModeReport::new(analysis, Method::Exact, &analysis.exact.short_period),
            not_applicable,
            natural_frequency: natural.per_tau,
            natural_frequency_per_s: natural.per_second,
            natural_frequency_equations: equations.natural_frequency,
            ratios_equations: equations.ratios,
            damping_form: equations.damping_form,
            eigenvalues: analysis
                .exact
                .eigenvalues
                .iter()
                .map(|z| pair(*z))
                .collect(),
            handling_qualities: HandlingReport::new(analysis, handling),
            sensitivities: None,
            provenance: None,
        }
    }

    /// The same report with the sensitivities of the case `spec` (the one analysed), where they can be
    /// computed.
    pub fn with_sensitivities(mut self, spec: &crate::CaseSpec) -> Self {
        self.sensitivities = crate::sensitivity::sensitivities(spec).ok();
        self
    }

    /// The report with the provenance of its case (see [`crate::case_file::load`]).
    pub fn with_provenance(mut self, provenance: Option<Provenance>) -> Self {
        self.provenance = provenance;
        self
    }
}
