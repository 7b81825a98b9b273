//! Parameter sweeps: any input of a case over a linear or logarithmic grid (or a cartesian grid of
//! several), every point evaluated in parallel by the exact solution of Eq. (1) and every approximation,
//! the phugoid branch followed by continuity, and the points where the phugoid turns real or divergent.
//!
//! ```
//! use phugoid_core::sweep::{self, Axis, Parameter, SweepSpec};
//! use phugoid_core::{Case, CaseSpec, DimensionalSpec};
//! let case = CaseSpec::Dimensional(DimensionalSpec::from_case(&Case::mechanics_of_flight()));
//! let axis = Axis::log(Parameter::CmAlpha, -0.05, -5.0, 21).unwrap();
//! let table = SweepSpec::new(case, vec![axis]).run().unwrap();
//! let exact_im = table.values("exact_im").unwrap();
//! let eq38_im = table.values("phillips_level_im").unwrap();
//! assert!((exact_im[20] - eq38_im[20]).abs() < 0.01 * exact_im[20]);
//! ```
//!
//! # What a point is
//! See [`parameter`]: dimensional parameters are written into the dimensional spec, the spec is resolved
//! (atmosphere, trim, polar) and reduced by Eq. (4), then derivative parameters override the model.
//! [`Parameter::effect`] states, per parameter, what is held fixed and what is recomputed; [`Sweep::header`]
//! collects those sentences for an output header.
//!
//! # Columns of a [`SweepTable`]
//! In this order (units in parentheses; `1/tau` is per unit dimensionless time, Eq. 3):
//! 1. the swept parameters, by their input names ([`Parameter::name`], unit [`Parameter::unit`]);
//! 2. for dimensional cases, what the point resolved to: `point_density` (kg/m^3), `point_cl`, `point_cd`,
//!    `point_cd_alpha` (-, -, 1/rad) (C_L after trim, C_D and C_D,alpha after the polar), `point_n_alpha`
//!    (g/rad, `qbar S C_L,alpha / W`, [`crate::handling::n_alpha`]);
//! 3. for each method `m` (`exact` first, then [`crate::Method::APPROXIMATIONS`] in that order, restricted
//!    to [`SweepSpec::methods`]):
//!    - `m_re`, `m_im` (1/tau): the upper-half-plane eigenvalue of the phugoid pair; empty when the pair is
//!      real or the method does not apply;
//!    - `m_dominant_re` (1/tau): the real part of the dominant root (the larger real root of a real pair),
//!      filled whenever the method applies;
//!    - `m_oscillatory`, `m_divergent` (flag);
//!    - `m_damping_ratio` (-): `-(l1 + l2) / (2 sqrt(l1 l2))` with its sign (negative when divergent);
//!      empty for real roots of opposite sign;
//!    - `m_period_s` (s) (only when the scales V0, cbar are known): `2 pi / omega_d`;
//! 4. `exact_real_root_1`, `exact_real_root_2` (1/tau): the two real roots of a real exact phugoid pair
//!    (smaller first), empty when oscillatory;
//! 5. `stability_ratio`, `pitch_damping_ratio`, `phase_divergence_ratio` (-): R_s, R_d, R_p of Eqs. (35)-(37);
//! 6. `damping_drag`, `damping_pitch`, `damping_phase`, `damping_total` (1/tau): the split of phugoid damping
//!    `-Re(lambda)` of Eq. (38) (drag `R_g C_D/C_L`, pitch `R_g R_d`, phase `-R_g R_p`) when C_D/C_L is
//!    known, of Eq. (34) otherwise;
//! 7. when the scales are known, the same in 1/s: `damping_drag_per_s`, `damping_pitch_per_s`,
//!    `damping_phase_per_s`, `damping_total_per_s` (Eqs. 40, 42, 47);
//! 8. when the scales are known, the MIL-F-8785C levels (1-4, 4 worse than Level 3; empty where not
//!    judged) of the tracked exact modes ([`crate::handling::levels`]): `exact_phugoid_level`, and
//!    `exact_short_period_level` for the category of [`SweepSpec::handling`], or
//!    `exact_short_period_level_A`, `_B`, `_C` when no category is chosen (the worse of Table IV and,
//!    with n/alpha, Figures 1-3).
//!
//! Every method also has a status column `m_status` ([`table::Status`]), so a consumer can print an empty
//! cell and say why. `NaN` in a numeric column always means "not available", never a computed value.
//!
//! # Mode tracking
//! The exact phugoid is followed by continuity along the last axis of the grid (see [`track`]): at each
//! point the pair among the four dynamic roots of Eq. (1) closest to the extrapolation of the previous two
//! points is taken, so a curve never jumps to the short-period branch where the modes come close. The
//! first point of each line of the last axis (and of each evaluated range) is identified by
//! [`crate::exact::identify_modes`] (the pair of lower natural frequency).
//!
//! # Determinism and parallelism
//! Points are evaluated in parallel with rayon (the global pool, or the pool the caller installs). Each
//! point is computed independently of the others and written to its own row, and tracking is a sequential
//! pass afterwards, so the table is bit-for-bit the same for any number of threads.

mod apply;
mod approx_block;
mod eval;
pub mod figures;
#[cfg(test)]
mod follow_tests;
pub mod grid;
mod kernel;
#[cfg(test)]
mod kernel_tests;
pub mod parameter;
pub mod table;
#[cfg(test)]
mod tests;
pub mod track;
mod track_pass;

pub use figures::{default_sweep, discussion, figure, FIGURES};
pub use grid::{Axis, Grid};
pub use parameter::Parameter;
pub use table::{Column, ColumnKind, PointFailure, Status, StatusColumn, SweepTable};
pub use track::{Crossing, Event, Track, Transition};

use crate::error::InputError;
use crate::spec::{Air, CaseSpec, LiftDrag};
use crate::units::KilogramsPerCubicMeter;
use crate::{Method, Model};
use std::ops::Range;

/// The largest table [`Sweep::evaluate`] builds in memory: 2 * 10^6 points (about 0.5 KB per point with
/// every method). Larger grids are evaluated chunk by chunk with [`Sweep::evaluate_range`] or
/// [`Sweep::chunks`].
pub const MAX_TABLE_POINTS: usize = 2_000_000;

/// Everything that can be wrong with a sweep's definition.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SweepError {
    /// A parameter name that does not exist.
    #[error("parameter = {name:?}: unknown{}; expected one of: {}",
        suggestion.map(|p| format!(" (did you mean {:?}?)", p.name())).unwrap_or_default(),
        Parameter::valid_names())]
    UnknownParameter {
        /// The name given.
        name: String,
        /// The closest valid name, when it is close.
        suggestion: Option<Parameter>,
    },
    /// An axis field out of its domain.
    #[error("axis {parameter}: {field} = {value}: expected {expected}")]
    Axis {
        /// The axis' parameter.
        parameter: Parameter,
        /// `from`, `to` or `steps`.
        field: &'static str,
        /// The value given.
        value: f64,
        /// What was expected.
        expected: &'static str,
    },
    /// A grid without axes.
    #[error("a sweep needs at least one axis (--param NAME --from A --to B --steps N)")]
    NoAxes,
    /// The same parameter on two axes.
    #[error("parameter {0} is swept twice")]
    DuplicateParameter(Parameter),
    /// Two parameters that set the same input.
    #[error("parameters {0} and {1} set the same input and cannot be swept together")]
    Conflict(Parameter, Parameter),
    /// Too many points.
    #[error("grid of {points} points: expected at most {limit}")]
    TooManyPoints {
        /// Points in the grid.
        points: u128,
        /// The limit.
        limit: usize,
    },
    /// A table too large to hold in memory at once.
    #[error(
        "sweep of {points} points: a table in memory holds at most {limit}; evaluate it in chunks"
    )]
    TableTooLarge {
        /// Points asked for.
        points: usize,
        /// [`MAX_TABLE_POINTS`].
        limit: usize,
    },
    /// A parameter the case cannot take.
    #[error("parameter {parameter} cannot be swept on this case: {why}")]
    NotApplicable {
        /// The parameter.
        parameter: Parameter,
        /// Why.
        why: &'static str,
    },
    /// An input out of its domain at a point of the grid (checked at every corner of the grid up front).
    #[error("at {}: {source}", format_point(parameters, values))]
    Point {
        /// The swept parameters.
        parameters: Vec<Parameter>,
        /// Their values at the point.
        values: Vec<f64>,
        /// The input error there.
        source: InputError,
    },
    /// A figure number other than 1, 2, 3.
    #[error("figure = {0}: expected 1, 2 or 3")]
    UnknownFigure(u32),
    /// An operation that needs a one-parameter sweep.
    #[error("{what} needs a one-parameter sweep; this one has {axes} axes")]
    NotOneDimensional {
        /// What was asked.
        what: &'static str,
        /// Number of axes.
        axes: usize,
    },
    /// A range of points outside the grid.
    #[error("points {start}..{end}: expected a range within 0..{len}")]
    Range {
        /// Start asked.
        start: usize,
        /// End asked.
        end: usize,
        /// Points in the grid.
        len: usize,
    },
    /// A point given with the wrong number of values.
    #[error("point of {got} values: expected one per axis ({expected})")]
    PointLength {
        /// Number of axes.
        expected: usize,
        /// Number of values given.
        got: usize,
    },
}

fn format_point(parameters: &[Parameter], values: &[f64]) -> String {
    if parameters.is_empty() {
        return "the base case".into();
    }
    parameters
        .iter()
        .zip(values)
        .map(|(p, v)| format!("{} = {v}", p.name()))
        .collect::<Vec<_>>()
        .join(", ")
}

/// What to sweep: a base case, its axes, and the methods to evaluate.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSpec {
    /// The case every point starts from.
    pub case: CaseSpec,
    /// The axes of the cartesian grid (first slowest).
    pub axes: Vec<Axis>,
    /// The methods to evaluate; `exact` is always evaluated (and listed first) whether or not it is here.
    pub methods: Vec<Method>,
    /// A title for plots and headers.
    pub title: String,
    /// What the handling-qualities level columns are judged for (every category when none is chosen).
    pub handling: crate::handling::Criteria,
}

impl SweepSpec {
    /// A sweep of `case` over `axes` with every method.
    pub fn new(case: CaseSpec, axes: Vec<Axis>) -> Self {
        let title = axes
            .iter()
            .map(|a| a.parameter.name())
            .collect::<Vec<_>>()
            .join(" x ");
        Self {
            case,
            axes,
            methods: Method::ALL.to_vec(),
            title: format!("phugoid eigenvalues against {title}"),
            handling: crate::handling::Criteria::default(),
        }
    }

    /// The same sweep restricted to `methods` (`exact` is always kept).
    pub fn with_methods(mut self, methods: &[Method]) -> Self {
        self.methods = methods.to_vec();
        self
    }

    /// The same sweep with its level columns judged for `criteria`.
    pub fn with_handling(mut self, criteria: crate::handling::Criteria) -> Self {
        self.handling = criteria;
        self
    }

    /// Check the definition and build the grid.
    pub fn build(&self) -> Result<Sweep, SweepError> {
        Sweep::new(self.clone())
    }

    /// Build and evaluate the whole grid (at most [`MAX_TABLE_POINTS`] points).
    pub fn run(&self) -> Result<SweepTable, SweepError> {
        self.build()?.evaluate()
    }
}

/// A checked sweep, ready to evaluate.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    spec: SweepSpec,
    grid: Grid,
    methods: Vec<Method>,
    /// Axis indices of dimensional parameters, sorted by [`Parameter::ALL`] order.
    dimensional: Vec<usize>,
    /// Axis indices of model parameters, sorted by [`Parameter::ALL`] order.
    model: Vec<usize>,
}

impl Sweep {
    /// Check `spec`: valid axes (see [`Grid::new`]), every parameter applicable to the case, the case valid
    /// at every corner of the grid (up to 2^12 corners; each axis is monotone, so a domain that is an
    /// interval in each parameter is then respected everywhere).
    pub fn new(spec: SweepSpec) -> Result<Self, SweepError> {
        let grid = Grid::new(spec.axes.clone())?;
        if let CaseSpec::Derivatives(model) = &spec.case {
            model.validate().map_err(|source| SweepError::Point {
                parameters: vec![],
                values: vec![],
                source,
            })?;
        }
        for axis in grid.axes() {
            if let Some(why) = axis.parameter.not_applicable_reason(&spec.case) {
                return Err(SweepError::NotApplicable {
                    parameter: axis.parameter,
                    why,
                });
            }
        }
        let methods = Method::table_columns(&spec.methods);
        let order = |i: &usize| {
            let p = grid.axes()[*i].parameter;
            Parameter::ALL.iter().position(|q| *q == p)
        };
        let mut dimensional: Vec<usize> = (0..grid.axes().len())
            .filter(|i| !grid.axes()[*i].parameter.applies_to_model_of(&spec.case))
            .collect();
        dimensional.sort_by_key(order);
        let mut model: Vec<usize> = (0..grid.axes().len())
            .filter(|i| grid.axes()[*i].parameter.applies_to_model_of(&spec.case))
            .collect();
        model.sort_by_key(order);
        let sweep = Self {
            spec,
            grid,
            methods,
            dimensional,
            model,
        };
        sweep.check_corners()?;
        Ok(sweep)
    }

    fn check_corners(&self) -> Result<(), SweepError> {
        let axes = self.grid.axes();
        let k = axes.len().min(12);
        for mask in 0u32..(1u32 << k) {
            let values: Vec<f64> = axes
                .iter()
                .enumerate()
                .map(|(i, a)| {
                    if i < k && mask & (1 << i) != 0 {
                        a.to
                    } else {
                        a.from
                    }
                })
                .collect();
            self.model_with(&values)?;
        }
        Ok(())
    }

    /// The definition.
    pub fn spec(&self) -> &SweepSpec {
        &self.spec
    }

    /// The grid.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.grid.len()
    }

    /// Never true; for clippy.
    pub fn is_empty(&self) -> bool {
        self.grid.is_empty()
    }

    /// The methods evaluated, `exact` first.
    pub fn methods(&self) -> &[Method] {
        &self.methods
    }

    /// The model at swept values `values` (one per axis, in axis order): see [`parameter`] for the order in
    /// which they are applied.
    pub fn model_with(&self, values: &[f64]) -> Result<Model, SweepError> {
        if values.len() != self.grid.axes().len() {
            return Err(SweepError::PointLength {
                expected: self.grid.axes().len(),
                got: values.len(),
            });
        }
        self.resolve(values).map(|(model, _)| model)
    }

    /// The model at grid point `index` (`index < len()`).
    pub fn model_at(&self, index: usize) -> Result<Model, SweepError> {
        if index >= self.len() {
            return Err(SweepError::Range {
                start: index,
                end: index + 1,
                len: self.len(),
            });
        }
        self.model_with(&self.grid.point(index))
    }

    /// The model and, for a dimensional case, the resolved case (density, C_L, C_D, C_D,alpha).
    pub(crate) fn resolve(
        &self,
        values: &[f64],
    ) -> Result<(Model, Option<crate::Case>), SweepError> {
        self.resolve_with(values, &mut None)
    }

    /// [`Sweep::resolve`] remembering the last air and its density in `density`, so that points sharing
    /// their air (all of them unless density or altitude is swept) resolve the atmosphere once.
    pub(crate) fn resolve_with(
        &self,
        values: &[f64],
        density: &mut Option<(Air, KilogramsPerCubicMeter)>,
    ) -> Result<(Model, Option<crate::Case>), SweepError> {
        let axes = self.grid.axes();
        let point_error = |source: InputError| SweepError::Point {
            parameters: axes.iter().map(|a| a.parameter).collect(),
            values: values.to_vec(),
            source,
        };
        let (mut model, case) = match &self.spec.case {
            CaseSpec::Dimensional(base) => {
                let mut spec = *base;
                for &i in &self.dimensional {
                    axes[i].parameter.apply_dimensional(&mut spec, values[i])?;
                }
                let rho = match density {
                    Some((air, rho)) if same_air(air, &spec.air) => *rho,
                    _ => {
                        let rho = spec.density().map_err(point_error)?;
                        *density = Some((spec.air, rho));
                        rho
                    }
                };
                // `case_with_density` validated the case: `from_valid_case` does not again.
                let case = spec.case_with_density(rho).map_err(point_error)?;
                let full = crate::longitudinal::reduce::from_valid_case(&case, &spec.extra)
                    .map_err(point_error)?;
                // `from_case` validated the case and computed its derivatives: the model is built on
                // them (the same as `case.model()`, without a second reduction).
                let model = Model {
                    extras: full.extras(),
                    ..case.model_of(full.base)
                };
                (model, Some(case))
            }
            CaseSpec::Derivatives(model) => (*model, None),
            CaseSpec::DimensionalDerivatives(base) => {
                let mut d = *base;
                for &i in &self.dimensional {
                    axes[i].parameter.apply_textbook(&mut d, values[i])?;
                }
                let model = CaseSpec::DimensionalDerivatives(d)
                    .model()
                    .map_err(point_error)?;
                (model, None)
            }
        };
        for &i in &self.model {
            axes[i].parameter.apply_model(&mut model, values[i])?;
        }
        if !self.model.is_empty() {
            model.validate().map_err(point_error)?;
        }
        Ok((model, case))
    }

    /// True when results in seconds are available (dimensional case, or derivatives with scales).
    pub fn has_scales(&self) -> bool {
        match &self.spec.case {
            CaseSpec::Dimensional(_) | CaseSpec::DimensionalDerivatives(_) => true,
            CaseSpec::Derivatives(m) => m.scales.is_some(),
        }
    }

    /// Lines for an output header: the case, each axis with its grid and what it holds fixed and
    /// recomputes, the methods, and how to read empty cells.
    pub fn header(&self) -> Vec<String> {
        let lift_drag: Option<&LiftDrag> = match &self.spec.case {
            CaseSpec::Dimensional(d) => Some(&d.lift_drag),
            CaseSpec::Derivatives(_) | CaseSpec::DimensionalDerivatives(_) => None,
        };
        let mut lines = vec![self.spec.title.clone()];
        lines.push(match lift_drag {
            None => "case: given by its dimensionless derivatives".to_string(),
            Some(LiftDrag::Given { cl, cd, cd_alpha }) => format!(
                "case: dimensional, C_L = {cl}, C_D = {cd}, C_D,alpha = {cd_alpha} given (held fixed unless swept)"
            ),
            Some(LiftDrag::Polar { polar, cl: None }) => format!(
                "case: dimensional, trimmed: C_L = W/(q A_w) at every point, C_D = {} + C_L^2/(pi {} {}) (Eq. 41), C_D,alpha by Eq. (44)",
                polar.cd0, polar.oswald, polar.aspect_ratio
            ),
            Some(LiftDrag::Polar { polar, cl: Some(cl) }) => format!(
                "case: dimensional, C_L = {cl} fixed, C_D = {} + C_L^2/(pi {} {}) (Eq. 41), C_D,alpha by Eq. (44)",
                polar.cd0, polar.oswald, polar.aspect_ratio
            ),
        });
        for axis in self.grid.axes() {
            lines.push(format!(
                "axis {} [{}]: {} to {}, {} points, {}; {}",
                axis.parameter.name(),
                axis.parameter.unit(),
                axis.from,
                axis.to,
                axis.steps,
                if axis.log { "logarithmic" } else { "linear" },
                axis.parameter.effect(lift_drag)
            ));
        }
        lines.push(format!(
            "methods: {}",
            self.methods
                .iter()
                .map(|m| format!("{} ({})", m.name(), m.equations()))
                .collect::<Vec<_>>()
                .join(", ")
        ));
        lines.push(
            "eigenvalues per unit dimensionless time tau = 2 V0 t / cbar (Eq. 3); empty cell = not available \
             (method not applicable, or phugoid pair real for _re/_im/_period_s); see <method>_status"
                .into(),
        );
        lines.push(
            "exact phugoid followed by continuity along the last axis (never jumps to the short-period branch)"
                .into(),
        );
        lines
    }

    /// The columns' names, units and descriptions, without values (for a header before any chunk is
    /// evaluated).
    pub fn column_info(&self) -> Vec<Column> {
        let mut out: Vec<Column> = self
            .grid
            .axes()
            .iter()
            .map(|a| Column {
                name: a.parameter.name().to_string(),
                unit: a.parameter.unit(),
                description: a.parameter.description().to_string(),
                kind: ColumnKind::Real,
                values: Vec::new(),
            })
            .collect();
        out.extend(eval::Layout::new(self).columns_without_parameters());
        out
    }

    /// Evaluate every point (at most [`MAX_TABLE_POINTS`]).
    pub fn evaluate(&self) -> Result<SweepTable, SweepError> {
        if self.len() > MAX_TABLE_POINTS {
            return Err(SweepError::TableTooLarge {
                points: self.len(),
                limit: MAX_TABLE_POINTS,
            });
        }
        self.evaluate_range(0..self.len())
    }

    /// Evaluate points `range` of the grid (at most [`MAX_TABLE_POINTS`] at once). Mode tracking restarts
    /// at the start of the range, so chunks whose length is a multiple of the last axis' steps give the same
    /// rows as one whole evaluation.
    pub fn evaluate_range(&self, range: Range<usize>) -> Result<SweepTable, SweepError> {
        if range.start > range.end || range.end > self.len() {
            return Err(SweepError::Range {
                start: range.start,
                end: range.end,
                len: self.len(),
            });
        }
        if range.len() > MAX_TABLE_POINTS {
            return Err(SweepError::TableTooLarge {
                points: range.len(),
                limit: MAX_TABLE_POINTS,
            });
        }
        Ok(eval::evaluate(self, range))
    }

    /// The grid in consecutive chunks of about `chunk` points (rounded up to whole lines of the last axis,
    /// capped at [`MAX_TABLE_POINTS`]), each evaluated when the iterator reaches it.
    pub fn chunks(&self, chunk: usize) -> impl Iterator<Item = SweepTable> + '_ {
        let line = self.grid.axes().last().map_or(1, |a| a.steps).max(1);
        let mut size = chunk.max(1).div_ceil(line) * line;
        if size > MAX_TABLE_POINTS {
            size = (MAX_TABLE_POINTS / line).max(1) * line;
        }
        let size = size.min(MAX_TABLE_POINTS);
        let len = self.len();
        (0..len.div_ceil(size)).map(move |k| {
            let start = k * size;
            eval::evaluate(self, start..(start + size).min(len))
        })
    }

    /// The exact phugoid and short period followed by continuity along a one-parameter sweep, with the
    /// points where the phugoid pair turns real or oscillatory (see [`track`]).
    pub fn track(&self) -> Result<Track, SweepError> {
        track::track(self)
    }

    /// The parameter values where the phugoid turns divergent or convergent ([`Event::Divergence`]) or real
    /// or oscillatory ([`Event::Oscillation`]), for every method, refined by bisection on the parameter
    /// (see [`track`]). Needs a one-parameter sweep.
    pub fn crossings(&self, event: Event) -> Result<Vec<Crossing>, SweepError> {
        track::crossings(self, event)
    }
}

/// The same air bit for bit (so that its density is the same).
fn same_air(a: &Air, b: &Air) -> bool {
    match (a, b) {
        (Air::Density(x), Air::Density(y)) => x.0.to_bits() == y.0.to_bits(),
        (Air::Altitude(x), Air::Altitude(y)) => x.0.to_bits() == y.0.to_bits(),
        _ => false,
    }
}
