//! Evaluation of grid points in parallel, written to rows and then turned into columns.

use super::table::{Column, ColumnKind, PointFailure, Status, StatusColumn, SweepTable};
use super::{track, Sweep};
use crate::damping::{DampingSplit, PhugoidRatios};
use crate::mode::Roots;
use crate::units::ReferenceScales;
use crate::{estimate, exact, Method, Model};
use num_complex::Complex64;
use rayon::prelude::*;
use std::ops::Range;

/// Cells per method: re, im, dominant_re, oscillatory, divergent, damping_ratio (+ period_s with scales).
const MODE_CELLS: usize = 6;

/// Where each quantity goes in a row (a row excludes the swept parameters, which come from the grid).
pub(crate) struct Layout {
    axes: usize,
    dimensional: bool,
    scales: bool,
    methods: Vec<Method>,
    mode_width: usize,
    /// Offset of the first method block.
    modes: usize,
    /// Offset of exact_real_root_1.
    real_roots: usize,
    /// Offset of stability_ratio.
    ratios: usize,
    /// Offset of damping_drag.
    damping: usize,
    /// Offset of damping_drag_per_s (when scales).
    damping_s: usize,
    /// Row width.
    width: usize,
}

impl Layout {
    pub(crate) fn new(sweep: &Sweep) -> Self {
        let dimensional = matches!(sweep.spec().case, crate::CaseSpec::Dimensional(_));
        let scales = sweep.has_scales();
        let methods = sweep.methods().to_vec();
        let mode_width = MODE_CELLS + usize::from(scales);
        let modes = if dimensional { 4 } else { 0 };
        let real_roots = modes + methods.len() * mode_width;
        let ratios = real_roots + 2;
        let damping = ratios + 3;
        let damping_s = damping + 4;
        let width = damping_s + if scales { 4 } else { 0 };
        Self {
            axes: sweep.grid().axes().len(),
            dimensional,
            scales,
            methods,
            mode_width,
            modes,
            real_roots,
            ratios,
            damping,
            damping_s,
            width,
        }
    }

    /// The columns (empty values) in output order, the swept parameters first.
    pub(crate) fn columns_without_parameters(&self) -> Vec<Column> {
        let col = |name: String, unit: &'static str, description: String, kind| Column {
            name,
            unit,
            description,
            kind,
            values: Vec::new(),
        };
        let real = ColumnKind::Real;
        let mut out = Vec::with_capacity(self.width);
        if self.dimensional {
            out.push(col(
                "point_density".into(),
                "kg/m^3",
                "air density at the point".into(),
                real,
            ));
            out.push(col(
                "point_cl".into(),
                "-",
                "C_L at the point (after trim where trimmed)".into(),
                real,
            ));
            out.push(col(
                "point_cd".into(),
                "-",
                "C_D at the point (after the polar where given)".into(),
                real,
            ));
            out.push(col(
                "point_cd_alpha".into(),
                "1/rad",
                "C_D,alpha at the point (Eq. 44 where a polar is given)".into(),
                real,
            ));
        }
        for m in &self.methods {
            let n = m.name();
            let eq = m.equations();
            out.push(col(
                format!("{n}_re"),
                "1/tau",
                format!("Re of the phugoid eigenvalue (upper half-plane), {eq}"),
                real,
            ));
            out.push(col(
                format!("{n}_im"),
                "1/tau",
                format!("Im of the phugoid eigenvalue (upper half-plane), {eq}"),
                real,
            ));
            out.push(col(
                format!("{n}_dominant_re"),
                "1/tau",
                format!("Re of the dominant phugoid root, {eq}"),
                real,
            ));
            out.push(col(
                format!("{n}_oscillatory"),
                "-",
                format!("phugoid pair complex, {eq}"),
                ColumnKind::Flag,
            ));
            out.push(col(
                format!("{n}_divergent"),
                "-",
                format!("phugoid grows, {eq}"),
                ColumnKind::Flag,
            ));
            out.push(col(
                format!("{n}_damping_ratio"),
                "-",
                format!("phugoid damping ratio (signed), {eq}"),
                real,
            ));
            if self.scales {
                out.push(col(
                    format!("{n}_period_s"),
                    "s",
                    format!("phugoid period 2 pi/omega_d, {eq}"),
                    real,
                ));
            }
        }
        out.push(col(
            "exact_real_root_1".into(),
            "1/tau",
            "smaller real root of a real exact phugoid pair".into(),
            real,
        ));
        out.push(col(
            "exact_real_root_2".into(),
            "1/tau",
            "larger real root of a real exact phugoid pair".into(),
            real,
        ));
        out.push(col(
            "stability_ratio".into(),
            "-",
            "phugoid stability ratio R_s, Eq. (35)".into(),
            real,
        ));
        out.push(col(
            "pitch_damping_ratio".into(),
            "-",
            "phugoid pitch-damping ratio R_d, Eq. (36)".into(),
            real,
        ));
        out.push(col(
            "phase_divergence_ratio".into(),
            "-",
            "phugoid phase-divergence ratio R_p, Eq. (37)".into(),
            real,
        ));
        let split = ["drag", "pitch", "phase", "total"];
        let eqs = ["Eq. (40)", "Eq. (42)", "Eq. (47)", "sum"];
        for (s, e) in split.iter().zip(eqs) {
            out.push(col(
                format!("damping_{s}"),
                "1/tau",
                format!("{s} damping -Re(lambda) per unit tau, {e}"),
                real,
            ));
        }
        if self.scales {
            for (s, e) in split.iter().zip(eqs) {
                out.push(col(
                    format!("damping_{s}_per_s"),
                    "1/s",
                    format!("{s} damping in 1/s, {e}"),
                    real,
                ));
            }
        }
        out
    }

    fn block(&self, k: usize) -> Range<usize> {
        let start = self.modes + k * self.mode_width;
        start..start + self.mode_width
    }
}

/// Write a mode's cells; returns its status.
pub(crate) fn fill_mode(
    cells: &mut [f64],
    roots: &Roots,
    scales: Option<&ReferenceScales>,
) -> Status {
    cells.fill(f64::NAN);
    let flag = |b: bool| if b { 1.0 } else { 0.0 };
    if let Roots::Oscillatory(l) = roots {
        cells[0] = l.0.re;
        cells[1] = l.0.im;
    }
    cells[2] = roots.dominant().re;
    cells[3] = flag(roots.is_oscillatory());
    cells[4] = flag(roots.is_divergent());
    if let Some(z) = roots.damping_ratio() {
        cells[5] = z;
    }
    if let (Some(s), Roots::Oscillatory(l)) = (scales, roots) {
        if cells.len() > MODE_CELLS {
            cells[MODE_CELLS] = 2.0 * std::f64::consts::PI / s.rate_per_second(l.0.im).0;
        }
    }
    if roots.is_oscillatory() {
        Status::Oscillatory
    } else {
        Status::NotOscillatory
    }
}

fn fill_real_roots(cells: &mut [f64], roots: &Roots) {
    match roots {
        Roots::Real([a, b]) => {
            cells[0] = *a;
            cells[1] = *b;
        }
        Roots::Oscillatory(_) => {
            cells[0] = f64::NAN;
            cells[1] = f64::NAN;
        }
    }
}

/// Everything but the exact roots' choice, which tracking may revise.
fn point(
    sweep: &Sweep,
    layout: &Layout,
    index: usize,
    row: &mut [f64],
    statuses: &mut [Status],
    eigenvalues: &mut Option<([Complex64; 6], Option<ReferenceScales>)>,
) -> Option<String> {
    row.fill(f64::NAN);
    let values = sweep.grid().point(index);
    let (model, case): (Model, _) = match sweep.resolve(&values) {
        Ok(x) => x,
        Err(e) => {
            statuses.fill(Status::Failed);
            return Some(e.to_string());
        }
    };
    if let Some(case) = case {
        row[0] = case.condition.density.0;
        row[1] = case.aero.cl;
        row[2] = case.aero.cd;
        row[3] = case.aero.cd_alpha;
    }
    let scales = model.scales;
    let d = &model.derivatives;
    // Exact: the raw eigenvalues are kept so tracking can re-pair them.
    match track::six_eigenvalues(d) {
        Ok(ev) => {
            let (phugoid, _) = exact::identify_modes(&ev);
            statuses[0] = fill_mode(&mut row[layout.block(0)], &phugoid, scales.as_ref());
            fill_real_roots(&mut row[layout.real_roots..layout.real_roots + 2], &phugoid);
            *eigenvalues = Some((ev, scales));
        }
        Err(e) => {
            statuses[0] = Status::Failed;
            return Some(format!("exact: {e}"));
        }
    }
    for (k, m) in layout.methods.iter().enumerate().skip(1) {
        statuses[k] = match estimate(*m, &model) {
            Ok(sol) => fill_mode(&mut row[layout.block(k)], &sol.roots, scales.as_ref()),
            Err(why) => Status::NotApplicable(why),
        };
    }
    if let Ok(r) = PhugoidRatios::new(d) {
        row[layout.ratios] = r.stability;
        row[layout.ratios + 1] = r.pitch_damping;
        row[layout.ratios + 2] = r.phase_divergence;
        let split = match model.cd_over_cl {
            Some(cdcl) => DampingSplit::level(d, &r, cdcl),
            None => DampingSplit::general(d, &r),
        };
        let cells = [split.drag, split.pitch, split.phase, split.total()];
        row[layout.damping..layout.damping + 4].copy_from_slice(&cells);
        if let (true, Some(s)) = (layout.scales, scales) {
            for (k, c) in cells.iter().enumerate() {
                row[layout.damping_s + k] = s.rate_per_second(*c).0;
            }
        }
    }
    None
}

/// Evaluate `range` of `sweep` (checked by the caller).
pub(crate) fn evaluate(sweep: &Sweep, range: Range<usize>) -> SweepTable {
    let layout = Layout::new(sweep);
    let n = range.len();
    let w = layout.width;
    let m = layout.methods.len();
    let mut rows = vec![f64::NAN; n * w];
    let mut statuses = vec![Status::Failed; n * m];
    let mut eigen: Vec<Option<([Complex64; 6], Option<ReferenceScales>)>> = vec![None; n];
    let mut failures: Vec<Option<String>> = vec![None; n];
    let start = range.start;
    rows.par_chunks_mut(w.max(1))
        .zip(statuses.par_chunks_mut(m))
        .zip(eigen.par_iter_mut())
        .zip(failures.par_iter_mut())
        .enumerate()
        .for_each(|(i, (((row, st), ev), fail))| {
            *fail = point(sweep, &layout, start + i, row, st, ev);
        });

    // Mode tracking along the last axis, sequential (cheap: no solve, only re-pairing).
    let line = sweep.grid().axes().last().map_or(1, |a| a.steps).max(1);
    let mut history: Vec<Roots> = Vec::new();
    for i in 0..n {
        let position_in_line = (start + i) % line;
        if position_in_line == 0 {
            history.clear();
        }
        let Some((ev, scales)) = &eigen[i] else {
            history.clear();
            continue;
        };
        let (phugoid, _) = track::follow(&history, ev);
        let row = &mut rows[i * w..(i + 1) * w];
        statuses[i * m] = fill_mode(&mut row[layout.block(0)], &phugoid, scales.as_ref());
        fill_real_roots(&mut row[layout.real_roots..layout.real_roots + 2], &phugoid);
        history.push(phugoid);
    }

    // Columns: parameters from the grid, then the row cells.
    let mut columns = Vec::with_capacity(layout.axes + w);
    for (k, axis) in sweep.grid().axes().iter().enumerate() {
        let values = (start..range.end)
            .map(|i| axis.value(sweep.grid().indices(i)[k]))
            .collect();
        columns.push(Column {
            name: axis.parameter.name().to_string(),
            unit: axis.parameter.unit(),
            description: axis.parameter.description().to_string(),
            kind: ColumnKind::Real,
            values,
        });
    }
    for (c, mut column) in layout.columns_without_parameters().into_iter().enumerate() {
        column.values = (0..n).map(|r| rows[r * w + c]).collect();
        columns.push(column);
    }
    let statuses = layout
        .methods
        .iter()
        .enumerate()
        .map(|(k, method)| StatusColumn {
            name: format!("{}_status", method.name()),
            method: *method,
            values: (0..n).map(|r| statuses[r * m + k]).collect(),
        })
        .collect();
    let failures = failures
        .into_iter()
        .enumerate()
        .filter_map(|(i, f)| {
            f.map(|message| PointFailure {
                index: start + i,
                values: sweep.grid().point(start + i),
                message,
            })
        })
        .collect();
    SweepTable {
        start,
        rows: n,
        columns,
        statuses,
        failures,
    }
}
