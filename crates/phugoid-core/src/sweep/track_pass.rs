//! The exact method's cells of an evaluated range: its phugoid followed by continuity along each line of
//! the last axis ([`track::follow`]), and the handling levels of the followed modes.
//!
//! Lines are independent (the history starts again at each line, and at the range's first point), so
//! each line is one parallel work item writing only its own rows of the columns: the table is the same
//! for any thread count.

use super::eval::{fill_mode, fill_real_roots, Layout, Raw};
use super::table::Status;
use super::{track, Sweep};
use crate::handling::{self, Category, ModeColumns, NOT_JUDGED};
use crate::mode::Roots;
use crate::units::ReferenceScales;
use rayon::prelude::*;
use std::ops::Range;

/// One line's rows of the columns the pass writes.
struct Line<'a> {
    /// The exact method's block (re, im, dominant_re, flags, damping ratio, period).
    mode: Vec<&'a mut [f64]>,
    /// exact_real_root_1 and _2.
    real_roots: Vec<&'a mut [f64]>,
    status: &'a mut [Status],
    /// exact_phugoid_level, then the short-period level columns (empty without scales).
    levels: Vec<&'a mut [f64]>,
    n_alpha: Option<&'a [f64]>,
    raw: &'a [Raw],
}

/// The rows of the lines of `n` points from `start`: a new line wherever the position along the last axis
/// (of `line` points) is zero, and at the first point.
fn line_ranges(start: usize, n: usize, line: usize) -> Vec<Range<usize>> {
    let mut out = Vec::with_capacity(n / line + 2);
    let mut i = 0;
    while i < n {
        let end = (i + line - (start + i) % line).min(n);
        out.push(i..end);
        i = end;
    }
    out
}

/// `column` cut into the rows of `lines` (consecutive, covering it).
fn cut<'a, T>(mut column: &'a mut [T], lines: &[Range<usize>]) -> Vec<&'a mut [T]> {
    let mut out = Vec::with_capacity(lines.len());
    for r in lines {
        let (head, tail) = column.split_at_mut(r.len());
        out.push(head);
        column = tail;
    }
    out
}

/// Write the exact method's cells, its status and the level columns of every point of `raw` (the range
/// from `start` that [`super::eval::evaluate`] computed), following the phugoid along each line.
pub(crate) fn track_exact(
    layout: &Layout,
    sweep: &Sweep,
    start: usize,
    raw: &[Raw],
    cells: &mut [Vec<f64>],
    status: &mut [Status],
) {
    let n = raw.len();
    let line = sweep.grid().axes().last().map_or(1, |a| a.steps).max(1);
    let lines = line_ranges(start, n, line);
    let mut work: Vec<Line> = Vec::with_capacity(lines.len());
    let mut status = cut(status, &lines).into_iter();
    let mut raw_lines = lines.iter().map(|r| &raw[r.clone()]);
    for _ in &lines {
        let (Some(status), Some(raw)) = (status.next(), raw_lines.next()) else {
            break;
        };
        work.push(Line {
            mode: Vec::new(),
            real_roots: Vec::new(),
            status,
            levels: Vec::new(),
            n_alpha: None,
            raw,
        });
    }
    let mode = layout.block(0);
    let real_roots = layout.real_roots..layout.real_roots + 2;
    let levels = layout.levels..layout.width;
    for (c, column) in cells.iter_mut().enumerate() {
        if layout.scales && layout.dimensional && c == 4 {
            // n/alpha, read by the level columns.
            let column: &[f64] = column;
            for (w, r) in work.iter_mut().zip(&lines) {
                w.n_alpha = Some(&column[r.clone()]);
            }
            continue;
        }
        let target = if mode.contains(&c) {
            0
        } else if real_roots.contains(&c) {
            1
        } else if layout.scales && levels.contains(&c) {
            2
        } else {
            continue;
        };
        for (w, rows) in work.iter_mut().zip(cut(column, &lines)) {
            match target {
                0 => w.mode.push(rows),
                1 => w.real_roots.push(rows),
                _ => w.levels.push(rows),
            }
        }
    }
    work.into_par_iter()
        .for_each(|w| track_line(layout, sweep, w));
}

/// One line: the followed pair at each point, then the line's levels.
fn track_line(layout: &Layout, sweep: &Sweep, mut w: Line<'_>) {
    let n = w.raw.len();
    let mut history: Vec<Roots> = Vec::new();
    let mut mode_cells = vec![f64::NAN; w.mode.len()];
    let mut roots_cells = [f64::NAN; 2];
    let mut tracked = TrackedModes::new(if layout.scales { n } else { 0 });
    for (i, raw) in w.raw.iter().enumerate() {
        let Some((ev, scales)) = raw else {
            history.clear();
            continue;
        };
        // Without history, `follow` is `identify_modes`: the first point of a line, or after a failure.
        let (phugoid, short_period) = track::follow(&history, ev);
        if let (true, Some(s)) = (layout.scales, scales) {
            tracked.set(i, &phugoid, &short_period, s);
        }
        w.status[i] = fill_mode(&mut mode_cells, &phugoid, scales.as_ref());
        fill_real_roots(&mut roots_cells, &phugoid);
        for (col, value) in w.mode.iter_mut().zip(&mode_cells) {
            col[i] = *value;
        }
        for (col, value) in w.real_roots.iter_mut().zip(&roots_cells) {
            col[i] = *value;
        }
        history.push(phugoid);
    }
    if layout.scales {
        tracked.levels(layout, w.n_alpha, sweep, &mut w.levels);
    }
}

/// The tracked exact modes of a line in 1/s, as the level columns' input (NaN where a point failed).
struct TrackedModes {
    phugoid: [Vec<f64>; 3],
    short_period: [Vec<f64>; 3],
}

impl TrackedModes {
    fn new(n: usize) -> Self {
        let nan = || [vec![f64::NAN; n], vec![f64::NAN; n], vec![f64::NAN; n]];
        Self {
            phugoid: nan(),
            short_period: nan(),
        }
    }

    /// Point `i`'s modes: the upper root (or larger real root), the imaginary part, the smaller real root.
    fn set(&mut self, i: usize, phugoid: &Roots, short_period: &Roots, s: &ReferenceScales) {
        for (cols, roots) in [
            (&mut self.phugoid, phugoid),
            (&mut self.short_period, short_period),
        ] {
            let (re, im, other) = match roots {
                Roots::Oscillatory(l) => (l.0.re, l.0.im.abs(), f64::NAN),
                Roots::Real([a, b]) => (*b, 0.0, *a),
            };
            cols[0][i] = s.rate_per_second(re).0;
            cols[1][i] = s.rate_per_second(im).0;
            cols[2][i] = s.rate_per_second(other).0;
        }
    }

    /// The level columns (`levels[0]` the phugoid's, then one per short-period category of `layout`), a
    /// level code of [`NOT_JUDGED`] as an empty cell.
    fn levels(
        &self,
        layout: &Layout,
        n_alpha: Option<&[f64]>,
        sweep: &Sweep,
        levels: &mut [&mut [f64]],
    ) {
        let n = self.phugoid[0].len();
        fn mode(c: &[Vec<f64>; 3]) -> ModeColumns<'_> {
            let [re, im, other] = c;
            ModeColumns {
                re,
                im,
                smaller_real: Some(other),
            }
        }
        let categories: Vec<Category> = layout.level_categories.iter().map(|(c, _)| *c).collect();
        let mut ph = vec![NOT_JUDGED; n];
        let mut sp: Vec<Vec<u8>> = categories.iter().map(|_| vec![NOT_JUDGED; n]).collect();
        let mut sp_out: Vec<&mut [u8]> = sp.iter_mut().map(Vec::as_mut_slice).collect();
        // The columns are built here with equal lengths, one per category: the only errors cannot occur.
        if handling::levels_by_category(
            mode(&self.phugoid),
            mode(&self.short_period),
            n_alpha,
            &categories,
            sweep.spec().handling.class,
            &mut ph,
            &mut sp_out,
        )
        .is_err()
        {
            return;
        }
        let code = |c: u8| {
            if c == NOT_JUDGED {
                f64::NAN
            } else {
                f64::from(c)
            }
        };
        for (column, codes) in levels.iter_mut().zip(std::iter::once(&ph).chain(&sp)) {
            for (cell, c) in column.iter_mut().zip(codes) {
                *cell = code(*c);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::line_ranges;

    #[test]
    fn lines_start_at_the_range_and_at_each_line_of_the_last_axis() {
        assert_eq!(line_ranges(0, 7, 3), vec![0..3, 3..6, 6..7]);
        assert_eq!(line_ranges(5, 7, 3), vec![0..1, 1..4, 4..7]);
        assert_eq!(line_ranges(4, 2, 10), vec![0..2]);
        assert_eq!(line_ranges(0, 0, 3), Vec::<std::ops::Range<usize>>::new());
        assert_eq!(line_ranges(2, 5, 1), vec![0..1, 1..2, 2..3, 3..4, 4..5]);
    }
}
