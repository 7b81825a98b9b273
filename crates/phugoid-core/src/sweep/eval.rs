//! Evaluation of grid points in parallel, written to rows and then turned into columns.

use super::approx_block::block_roots;
use super::kernel::block_eigenvalues;
use super::table::{Column, ColumnKind, PointFailure, Status, StatusColumn, SweepTable};
use super::{track_pass, Sweep, SweepError};
use crate::analysis::damping_split;
use crate::batch::ModelColumns;
use crate::handling::{self, Category};
use crate::mode::Roots;
use crate::units::ReferenceScales;
use crate::{Method, Model};
use num_complex::Complex64;
use rayon::prelude::*;
use std::ops::Range;

/// Cells of what a dimensional point resolved to: density, C_L, C_D, C_D,alpha, n/alpha.
const POINT_CELLS: usize = 5;

/// Cells per method: re, im, dominant_re, oscillatory, divergent, damping_ratio (+ period_s with scales).
const MODE_CELLS: usize = 6;

/// Where each quantity goes in a row (a row excludes the swept parameters, which come from the grid).
pub(crate) struct Layout {
    pub(super) axes: usize,
    pub(super) dimensional: bool,
    pub(super) scales: bool,
    pub(super) methods: Vec<Method>,
    pub(super) mode_width: usize,
    /// Offset of the first method block.
    pub(super) modes: usize,
    /// Offset of exact_real_root_1.
    pub(super) real_roots: usize,
    /// Offset of stability_ratio.
    pub(super) ratios: usize,
    /// Offset of damping_drag.
    pub(super) damping: usize,
    /// Offset of damping_drag_per_s (when scales).
    pub(super) damping_s: usize,
    /// Offset of exact_phugoid_level (when scales), followed by the short-period level columns.
    pub(super) levels: usize,
    /// The categories of the short-period level columns, with their column names.
    pub(super) level_categories: Vec<(Category, String)>,
    /// Row width.
    pub(super) width: usize,
}

impl Layout {
    pub(crate) fn new(sweep: &Sweep) -> Self {
        let dimensional = matches!(sweep.spec().case, crate::CaseSpec::Dimensional(_));
        let scales = sweep.has_scales();
        let methods = sweep.methods().to_vec();
        let mode_width = MODE_CELLS + usize::from(scales);
        let modes = if dimensional { POINT_CELLS } else { 0 };
        let real_roots = modes + methods.len() * mode_width;
        let ratios = real_roots + 2;
        let damping = ratios + 3;
        let damping_s = damping + 4;
        let levels = damping_s + if scales { 4 } else { 0 };
        let level_categories: Vec<(Category, String)> =
            match (scales, sweep.spec().handling.category) {
                (false, _) => Vec::new(),
                (true, Some(c)) => vec![(c, "exact_short_period_level".to_owned())],
                (true, None) => Category::ALL
                    .iter()
                    .map(|c| (*c, format!("exact_short_period_level_{}", c.name())))
                    .collect(),
            };
        let width = levels
            + if scales {
                1 + level_categories.len()
            } else {
                0
            };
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
            levels,
            level_categories,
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
            out.push(col(
                "point_n_alpha".into(),
                "g/rad",
                "n/alpha = qbar S C_L,alpha / W at the point".into(),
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
            "phugoid stability ratio R_s, Eq. (35) (a full-model point: Eq. (35'), phillips_full)"
                .into(),
            real,
        ));
        out.push(col(
            "pitch_damping_ratio".into(),
            "-",
            "phugoid pitch-damping ratio R_d, Eq. (36) (a full-model point: Eq. (36'), phillips_full)".into(),
            real,
        ));
        out.push(col(
            "phase_divergence_ratio".into(),
            "-",
            "phugoid phase-divergence ratio R_p, Eq. (37) (a full-model point: Eq. (37'), phillips_full)".into(),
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
            out.push(col(
                "exact_phugoid_level".into(),
                "-",
                "MIL-F-8785C level of the exact phugoid, 3.2.1.2 (4: worse than Level 3)".into(),
                real,
            ));
            for (c, name) in &self.level_categories {
                out.push(col(
                    name.clone(),
                    "-",
                    format!(
                        "MIL-F-8785C level of the exact short period, category {c}: the worse of Table IV and \
                         Figures 1-3 (Table IV alone without n/alpha; 4: worse than Level 3)"
                    ),
                    real,
                ));
            }
        }
        out
    }

    /// The columns a point's row buffer writes: all but the approximations' blocks ([`mode_columns`]).
    fn row_columns(&self) -> Vec<usize> {
        let approximations = self.block(1).start..self.real_roots;
        (0..self.width)
            .filter(|c| !approximations.contains(c))
            .collect()
    }

    pub(super) fn block(&self, k: usize) -> Range<usize> {
        let start = self.modes + k * self.mode_width;
        start..start + self.mode_width
    }
}

/// Cell `C` of a mode's block (re, im, dominant_re, oscillatory, divergent, damping_ratio, then period_s
/// with scales): the one rule of [`fill_mode`] (a point's block) and [`mode_columns`] (a block of points'
/// columns). NaN where the cell has no value.
#[inline(always)]
fn mode_cell<const C: usize>(roots: &Roots, scales: Option<&ReferenceScales>) -> f64 {
    let flag = |b: bool| if b { 1.0 } else { 0.0 };
    match (C, roots) {
        (0, Roots::Oscillatory(l)) => l.0.re,
        (1, Roots::Oscillatory(l)) => l.0.im,
        (2, _) => roots.dominant().re,
        (3, _) => flag(roots.is_oscillatory()),
        (4, _) => flag(roots.is_divergent()),
        (5, _) => roots.damping_ratio().unwrap_or(f64::NAN),
        (MODE_CELLS, Roots::Oscillatory(l)) => match scales {
            Some(s) => 2.0 * std::f64::consts::PI / s.rate_per_second(l.0.im).0,
            None => f64::NAN,
        },
        _ => f64::NAN,
    }
}

/// Write a mode's cells (`cells.len()` of them: [`MODE_CELLS`], with scales one more); returns its status.
pub(super) fn fill_mode(
    cells: &mut [f64],
    roots: &Roots,
    scales: Option<&ReferenceScales>,
) -> Status {
    for (c, cell) in cells.iter_mut().enumerate().take(MODE_CELLS + 1) {
        *cell = match c {
            0 => mode_cell::<0>(roots, scales),
            1 => mode_cell::<1>(roots, scales),
            2 => mode_cell::<2>(roots, scales),
            3 => mode_cell::<3>(roots, scales),
            4 => mode_cell::<4>(roots, scales),
            5 => mode_cell::<5>(roots, scales),
            _ => mode_cell::<MODE_CELLS>(roots, scales),
        };
    }
    Status::of_roots(roots)
}

/// A method's block of columns over a block of points, column by column: `columns[c][j]` is cell `c` of
/// [`fill_mode`] for `roots[j]` (with `scales[j]`), NaN where the method has no roots there.
fn mode_columns(
    columns: &mut [&mut [f64]],
    roots: &[Option<Roots>],
    scales: &[Option<ReferenceScales>],
) {
    fn fill<const C: usize>(
        column: &mut [f64],
        roots: &[Option<Roots>],
        scales: &[Option<ReferenceScales>],
    ) {
        for ((cell, r), s) in column.iter_mut().zip(roots).zip(scales) {
            *cell = match r {
                Some(r) => mode_cell::<C>(r, s.as_ref()),
                None => f64::NAN,
            };
        }
    }
    for (c, column) in columns.iter_mut().enumerate().take(MODE_CELLS + 1) {
        match c {
            0 => fill::<0>(column, roots, scales),
            1 => fill::<1>(column, roots, scales),
            2 => fill::<2>(column, roots, scales),
            3 => fill::<3>(column, roots, scales),
            4 => fill::<4>(column, roots, scales),
            5 => fill::<5>(column, roots, scales),
            _ => fill::<MODE_CELLS>(column, roots, scales),
        }
    }
}

pub(super) fn fill_real_roots(cells: &mut [f64], roots: &Roots) {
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

/// A point's cells other than the methods' (the exact method's are the tracking pass's, the
/// approximations' [`mode_columns`]): what a dimensional point resolved to, the ratios and the damping
/// split; and the approximations' statuses (`approx[k - 1]` the roots of method `k`, `None` where it does
/// not apply: [`block_roots`]).
fn other_cells(
    layout: &Layout,
    model: &Model,
    case: Option<&crate::Case>,
    approx: impl Iterator<Item = Option<Roots>>,
    row: &mut [f64],
    statuses: &mut [Status],
) {
    if let Some(case) = case {
        point_cells(case, row);
    }
    let scales = model.scales;
    for (k, roots) in (1..layout.methods.len()).zip(approx) {
        statuses[k] = match roots {
            Some(roots) => Status::of_roots(&roots),
            None => Status::NotApplicable,
        };
    }
    if let Ok((r, split)) = damping_split(model) {
        row[layout.ratios] = r.stability;
        row[layout.ratios + 1] = r.pitch_damping;
        row[layout.ratios + 2] = r.phase_divergence;
        let cells = [split.drag, split.pitch, split.phase, split.total()];
        row[layout.damping..layout.damping + 4].copy_from_slice(&cells);
        if let (true, Some(s)) = (layout.scales, scales) {
            for (k, c) in cells.iter().enumerate() {
                row[layout.damping_s + k] = s.rate_per_second(*c).0;
            }
        }
    }
}

/// What a dimensional point resolved to: density, C_L, C_D, C_D,alpha, n/alpha.
fn point_cells(case: &crate::Case, row: &mut [f64]) {
    row[0] = case.condition.density.0;
    row[1] = case.aero.cl;
    row[2] = case.aero.cd;
    row[3] = case.aero.cd_alpha;
    row[4] = handling::n_alpha(case);
}

/// Points per parallel work item: small enough to balance two or more threads on short sweeps, large
/// enough that the per-block bookkeeping is negligible; a block's row buffer stays in cache.
const BLOCK: usize = 256;

/// Points whose row buffers a block holds before copying them into the columns: a few cache lines of
/// each column at a time, the buffers within the first-level cache.
const ROWS: usize = 32;

/// The raw exact eigenvalues of a point and its scales, kept for the tracking pass.
pub(super) type Raw = Option<([Complex64; 6], Option<ReferenceScales>)>;

/// One work item's slices of every numeric column and every status column.
type BlockSlices<'a> = (Vec<&'a mut [f64]>, Vec<&'a mut [Status]>);

/// Evaluate `range` of `sweep` (checked by the caller).
///
/// Each column is allocated once and split into blocks of [`BLOCK`] points; every block is one rayon work
/// item that computes its points into a small row buffer and writes them into its own slices of the
/// columns. No two work items share a cell, and nothing depends on which thread runs which block, so the
/// table is the same for any thread count.
pub(crate) fn evaluate(sweep: &Sweep, range: Range<usize>) -> SweepTable {
    let layout = Layout::new(sweep);
    let n = range.len();
    let w = layout.width;
    let m = layout.methods.len();
    let start = range.start;
    // Every cell of every point is written by its block (the exact method's again by the tracking pass),
    // so the columns start as zeroed allocations: fresh pages, faulted in by the threads that write them.
    let mut cells: Vec<Vec<f64>> = (0..w).map(|_| vec![0.0; n]).collect();
    // (Placeholders: every point writes all its statuses.)
    let mut status: Vec<Vec<Status>> = vec![vec![Status::SolverFailed; n]; m];
    let mut raw: Vec<Raw> = vec![None; n];
    let mut failures: Vec<Option<String>> = vec![None; n];
    let grid_values = sweep.grid().values_over(&range);

    {
        let blocks = n.div_ceil(BLOCK);
        let mut work: Vec<BlockSlices> = (0..blocks)
            .map(|_| (Vec::with_capacity(w), Vec::with_capacity(m)))
            .collect();
        for column in cells.iter_mut() {
            for (b, slice) in column.chunks_mut(BLOCK).enumerate() {
                work[b].0.push(slice);
            }
        }
        for column in status.iter_mut() {
            for (b, slice) in column.chunks_mut(BLOCK).enumerate() {
                work[b].1.push(slice);
            }
        }
        work.into_par_iter()
            .zip(raw.par_chunks_mut(BLOCK))
            .zip(failures.par_chunks_mut(BLOCK))
            .enumerate()
            .for_each(|(b, (((mut cols, mut stats), raw), failures))| {
                let first = start + b * BLOCK;
                let mut values = vec![0.0; layout.axes];
                let mut density = None;
                // Each point resolved to its model (or the error why it does not resolve).
                let resolved: Vec<Result<(Model, Option<crate::Case>), SweepError>> = (0..raw
                    .len())
                    .map(|j| {
                        grid_values.point_into(first + j, &mut values);
                        sweep.resolve_with(&values, &mut density)
                    })
                    .collect();
                // The block's models as columns, read by the exact kernel and the approximations.
                let resolved_models: Vec<Option<&Model>> = resolved
                    .iter()
                    .map(|r| r.as_ref().ok().map(|(m, _)| m))
                    .collect();
                let table = ModelColumns::from_models(resolved_models.iter().copied());
                // The exact eigenvalues of the block's points in lane groups.
                let mut exact_ev = vec![None; raw.len()];
                block_eigenvalues(&table, &resolved_models, &mut exact_ev);
                // The approximations of the points with an exact solution (the others report none).
                let models: Vec<Option<&Model>> = resolved_models
                    .iter()
                    .zip(&exact_ev)
                    .map(|(m, ev)| m.filter(|_| matches!(ev, Some(Ok(_)))))
                    .collect();
                let approx = block_roots(&layout.methods[1..], &models, &table);
                // The approximations' columns, method by method (`None` roots where a point has no exact
                // solution: [`block_roots`] of no model).
                let scales: Vec<Option<ReferenceScales>> =
                    models.iter().map(|m| m.and_then(|m| m.scales)).collect();
                for (k, roots) in (1..m).zip(&approx) {
                    mode_columns(&mut cols[layout.block(k)], roots, &scales);
                }
                let row_columns = layout.row_columns();
                // The rows of up to ROWS points, then copied column by column: each column's cells
                // written in a run (a store per point into every column would touch as many pages).
                let mut rows = vec![f64::NAN; ROWS * w];
                let mut st = vec![Status::SolverFailed; m];
                for (j, r) in resolved.iter().enumerate() {
                    let t = j % ROWS;
                    let row = &mut rows[t * w..(t + 1) * w];
                    row.fill(f64::NAN);
                    failures[j] = match (r, exact_ev[j].take()) {
                        (Err(e), _) => {
                            // The point's inputs resolve to no valid airplane: an input error for
                            // every method.
                            st.fill(Status::InvalidInput);
                            Some(e.to_string())
                        }
                        (Ok((model, case)), Some(Ok(ev))) => {
                            // Exact: the raw eigenvalues are kept for the tracking pass, which writes
                            // the exact method's cells and status.
                            let roots = approx.iter().map(|a| a[j]);
                            other_cells(&layout, model, case.as_ref(), roots, row, &mut st);
                            raw[j] = Some((ev, model.scales));
                            None
                        }
                        (Ok((_, case)), result) => {
                            // Without the exact solution no method is reported, only the point.
                            if let Some(case) = case {
                                point_cells(case, row);
                            }
                            let e = match result {
                                Some(Err(e)) => e,
                                _ => crate::Error::NoConvergence {
                                    what: "the exact eigenvalues of the point",
                                },
                            };
                            st.fill(Status::of_error(&e));
                            Some(format!("exact: {e}"))
                        }
                    };
                    if t + 1 == ROWS || j + 1 == resolved.len() {
                        let first = j - t;
                        for &c in &row_columns {
                            let column = &mut cols[c][first..=j];
                            for (cell, row) in column.iter_mut().zip(rows.chunks_exact(w)) {
                                *cell = row[c];
                            }
                        }
                    }
                    for (col, value) in stats.iter_mut().zip(&st) {
                        col[j] = *value;
                    }
                }
            });
    }

    // The exact method along each line of the last axis (continuity), with the level columns.
    track_pass::track_exact(&layout, sweep, start, &raw, &mut cells, &mut status[0]);

    // Columns: the swept parameters from the grid, then the cells.
    let axes = sweep.grid().axes();
    let mut parameters: Vec<Vec<f64>> = vec![Vec::with_capacity(n); axes.len()];
    let mut values = vec![0.0; axes.len()];
    for i in range.clone() {
        grid_values.point_into(i, &mut values);
        for (column, value) in parameters.iter_mut().zip(&values) {
            column.push(*value);
        }
    }
    let mut columns = Vec::with_capacity(layout.axes + w);
    for (axis, values) in axes.iter().zip(parameters) {
        columns.push(Column {
            name: axis.parameter.name().to_string(),
            unit: axis.parameter.unit(),
            description: axis.parameter.description().to_string(),
            kind: ColumnKind::Real,
            values,
        });
    }
    for (mut column, values) in layout.columns_without_parameters().into_iter().zip(cells) {
        column.values = values;
        columns.push(column);
    }
    let statuses = layout
        .methods
        .iter()
        .zip(status)
        .map(|(method, values)| StatusColumn {
            name: format!("{}_status", method.name()),
            method: *method,
            values,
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
