//! One chunk of rows through the core: the rows' models as the batch's columns (a table of derivative
//! columns read column by column, [`DerivativeTable`]; another form row by row, each row's case), every
//! method over the chunk's columns with the core's structure-of-arrays batch functions
//! ([`phugoid_core::batch`], parallel inside), and the bad rows (a row without a model, or whose exact
//! eigen-solver did not converge).

use super::header::Header;
use crate::UserError;
use phugoid_core::batch::{self, BatchOptions, ModeOutput, ModelColumns};
use phugoid_core::case_file::{CaseColumn, DerivativeTable};
use phugoid_core::Status;
use phugoid_core::{Method, Model};
use std::borrow::Cow;

/// A chunk of input rows as a source read them: what the sink carries through, each row's line in the
/// file, and each row's model.
pub trait Rows: Send + Sync {
    /// The number of rows.
    fn len(&self) -> usize;
    /// The line of row `i` in the file (1-based; the header is line 1).
    fn line(&self, i: usize) -> u64;
    /// Each row's model, or a message naming the column, the value and what was expected (parallel).
    fn models(&self, header: &Header) -> Vec<Result<Model, String>>;
    /// The values of the case columns ([`Header::case_columns`]), column by column, with each row's first
    /// error of its own (a cell that is not a number, a record of the wrong length) as [`Rows::models`]
    /// would give it.
    fn case_values(&self, header: &Header) -> CaseValues<'_>;
}

/// One case column of a chunk as numbers: made from its cells, or the chunk's own numbers borrowed.
#[derive(Default)]
pub struct ValueColumn<'a> {
    /// The values (any value where not given).
    pub values: Cow<'a, [f64]>,
    /// Whether each row gives a value; `None`: every row does.
    pub given: Option<Cow<'a, [bool]>>,
}

impl ValueColumn<'_> {
    /// A column of cells, each a value, not given, or the message of a bad cell (then not given); the bad
    /// cells as `(row, message)`.
    pub fn collect(
        cells: impl ExactSizeIterator<Item = Result<Option<f64>, String>>,
    ) -> (Self, Vec<(usize, String)>) {
        let mut values = Vec::with_capacity(cells.len());
        let mut given = Vec::with_capacity(cells.len());
        let mut bad = Vec::new();
        for (i, cell) in cells.enumerate() {
            let v = cell.unwrap_or_else(|message| {
                bad.push((i, message));
                None
            });
            values.push(v.unwrap_or(0.0));
            given.push(v.is_some());
        }
        let given = given.contains(&false).then_some(Cow::Owned(given));
        let values = Cow::Owned(values);
        (Self { values, given }, bad)
    }
}

/// The case columns of a chunk, and the rows whose cells already make them bad.
pub struct CaseValues<'a> {
    /// In the order of [`Header::case_columns`].
    pub columns: Vec<ValueColumn<'a>>,
    /// Per row, the message of its first bad cell in column order (or of its length).
    pub errors: Vec<Option<String>>,
}

impl<'a> CaseValues<'a> {
    /// Columns built one by one (`column(j)` for the `j`-th case column: its values and the bad cells'
    /// `(row, message)` in row order), in parallel; a row of `errors` keeps its first message, in column
    /// order after the ones already there.
    pub fn by_column(
        cases: usize,
        mut errors: Vec<Option<String>>,
        column: impl Fn(usize) -> (ValueColumn<'a>, Vec<(usize, String)>) + Sync + Send,
    ) -> Self {
        use rayon::prelude::*;
        let built: Vec<(ValueColumn<'a>, Vec<(usize, String)>)> =
            (0..cases).into_par_iter().map(column).collect();
        let mut columns = Vec::with_capacity(cases);
        for (c, bad) in built {
            for (i, message) in bad {
                errors[i].get_or_insert(message);
            }
            columns.push(c);
        }
        Self { columns, errors }
    }
}

/// A row that cannot be evaluated: its line in the file and why.
pub struct BadRow {
    pub line: u64,
    pub message: String,
}

/// The results of one method, dimensionless, one value per row.
pub struct MethodColumns {
    pub method: Method,
    pub re: Vec<f64>,
    pub im: Vec<f64>,
    pub status: Vec<u8>,
}

impl MethodColumns {
    /// Room for `n` rows' results of `method` (zero until written).
    fn new(method: Method, n: usize) -> Self {
        Self {
            method,
            re: vec![0.0; n],
            im: vec![0.0; n],
            status: vec![0; n],
        }
    }
}

/// A chunk evaluated: its rows, which of them are good, every method's results, the bad rows by line.
pub struct Evaluated<R> {
    pub rows: R,
    pub good: Vec<bool>,
    /// In the order of the methods asked for (`exact` first).
    pub results: Vec<MethodColumns>,
    pub bad: Vec<BadRow>,
}

/// One added column of the output: `<method>_re`, `<method>_im` per method, then the exact solution's two
/// flags.
pub struct ResultColumn {
    pub name: String,
    /// A flag (`true`/`false`) rather than a number.
    pub flag: bool,
    pub unit: &'static str,
    pub description: String,
}

/// The added columns, in output order, for `methods`.
pub fn result_columns(methods: &[Method]) -> Vec<ResultColumn> {
    let mut out = Vec::with_capacity(2 * methods.len() + 2);
    for m in methods {
        for part in ["re", "im"] {
            out.push(ResultColumn {
                name: format!("{}_{part}", m.name()),
                flag: false,
                unit: "1/tau",
                description: format!(
                    "{} of the phugoid eigenvalue (upper half-plane), {}; empty where the method does not \
apply or the mode is not oscillatory",
                    if part == "re" { "Re" } else { "Im" },
                    m.equations()
                ),
            });
        }
    }
    for (name, description) in [
        ("exact_oscillatory", "the exact phugoid pair is complex"),
        ("exact_divergent", "the exact phugoid's dominant root grows"),
    ] {
        out.push(ResultColumn {
            name: name.into(),
            flag: true,
            unit: "-",
            description: description.into(),
        });
    }
    out
}

/// Whether a row's eigenvalue is reported: a good row whose pair is oscillatory (no branch: the Parquet
/// sink tests every row of a column with it).
#[inline]
pub fn reports_eigenvalue(good: bool, status: u8) -> bool {
    good & (status == Status::Oscillatory.code())
}

impl<R> Evaluated<R> {
    /// Method `k`'s eigenvalue `(re, im)` at row `i`, where it is reported: a good row whose pair is
    /// oscillatory.
    pub fn eigenvalue(&self, k: usize, i: usize) -> Option<(f64, f64)> {
        let mc = &self.results[k];
        reports_eigenvalue(self.good[i], mc.status[i]).then(|| (mc.re[i], mc.im[i]))
    }

    /// The exact solution's flags `(oscillatory, divergent)` at row `i`, where it is reported (a good row
    /// with a complex or real pair). `exact` is [`Evaluated::exact`].
    pub fn exact_flags(&self, exact: &MethodColumns, i: usize) -> Option<(bool, bool)> {
        let ok = self.good[i]
            && matches!(
                Status::from_code(exact.status[i]),
                Some(Status::Oscillatory | Status::Real)
            );
        // The dominant root (the larger real part) decides: growing when it is positive.
        ok.then(|| {
            (
                exact.status[i] == Status::Oscillatory.code(),
                exact.re[i] > 0.0,
            )
        })
    }

    /// The exact solution's results (always evaluated: the flags and the solver-failed rule read them).
    pub fn exact(&self) -> Result<&MethodColumns, UserError> {
        self.results
            .iter()
            .find(|m| m.method == Method::Exact)
            .ok_or_else(|| UserError("internal: exact results missing".into()))
    }
}

/// Evaluate a chunk: `methods` must contain [`Method::Exact`].
pub fn evaluate<R: Rows>(
    rows: R,
    header: &Header,
    methods: &[Method],
) -> Result<Evaluated<R>, UserError> {
    let (results, mut good, mut bad) = match header.derivative_table() {
        Some(table) => over_parts(&rows, header, table, methods)?,
        None => {
            let (columns, good, bad) = from_models(&rows, header);
            (methods_over(&columns, methods)?, good, bad)
        }
    };
    // A finite row whose exact eigen-solver did not converge is a bad row too.
    let exact = results
        .iter()
        .find(|m| m.method == Method::Exact)
        .ok_or_else(|| UserError("internal: exact results missing".into()))?;
    for (i, g) in good.iter_mut().enumerate() {
        if *g && exact.status[i] == Status::SolverFailed.code() {
            *g = false;
            bad.push(BadRow {
                line: rows.line(i),
                message: "the eigen-solver of Eq. (1) did not converge".into(),
            });
        }
    }
    bad.sort_by_key(|b| b.line);
    Ok(Evaluated {
        rows,
        good,
        results,
        bad,
    })
}

/// The chunk's columns, which rows are good and the bad ones, row by row: each row's case.
fn from_models<R: Rows>(rows: &R, header: &Header) -> (ModelColumns, Vec<bool>, Vec<BadRow>) {
    let parsed = rows.models(header);
    let bad = parsed
        .iter()
        .enumerate()
        .filter_map(|(i, p)| {
            p.as_ref().err().map(|message| BadRow {
                line: rows.line(i),
                message: message.clone(),
            })
        })
        .collect();
    let good = parsed.iter().map(Result::is_ok).collect();
    let columns = ModelColumns::from_models(parsed.iter().map(|p| p.as_ref().ok()));
    (columns, good, bad)
}

/// Every method's results over a chunk's rows, which rows are good, and the bad rows.
type ChunkResults = (Vec<MethodColumns>, Vec<bool>, Vec<BadRow>);

/// Every method's results over a chunk's rows, which rows are good and the bad ones, column by column:
/// the case columns' values through the core's [`DerivativeTable`], the rows with a bad cell left out.
///
/// The rows are read and evaluated in parts, in parallel: the core's [`DerivativeTable::read`] takes one
/// row after another, so a chunk read as one part would leave the other threads idle meanwhile. A part
/// is the core batch's own chunk ([`BatchOptions::chunk_size`]), so that every method is called on the
/// same ranges of rows as over the whole chunk at once.
fn over_parts<R: Rows>(
    rows: &R,
    header: &Header,
    table: &DerivativeTable,
    methods: &[Method],
) -> Result<ChunkResults, UserError> {
    use rayon::prelude::*;
    let values = rows.case_values(header);
    let skip: Vec<bool> = values.errors.iter().map(Option::is_some).collect();
    let n = skip.len();
    let part_rows = BatchOptions::default().chunk_size.max(1);
    let starts: Vec<usize> = (0..n).step_by(part_rows).collect();
    let mut results: Vec<MethodColumns> =
        methods.iter().map(|&m| MethodColumns::new(m, n)).collect();
    // Each part's rows of every method's output, written in place by that part.
    let mut outputs: Vec<Vec<ModeOutput>> = starts.iter().map(|_| Vec::new()).collect();
    for mc in &mut results {
        let parts = mc
            .re
            .chunks_mut(part_rows)
            .zip(mc.im.chunks_mut(part_rows))
            .zip(mc.status.chunks_mut(part_rows));
        for (target, ((re, im), status)) in outputs.iter_mut().zip(parts) {
            target.push(ModeOutput {
                re,
                im,
                status,
                vector: None,
            });
        }
    }
    let parts = starts
        .par_iter()
        .zip(outputs)
        .map(|(&start, targets)| {
            let end = (start + part_rows).min(n);
            let cols: Vec<CaseColumn> = values
                .columns
                .iter()
                .map(|c| CaseColumn {
                    values: &c.values[start..end],
                    given: c.given.as_deref().map(|g| &g[start..end]),
                })
                .collect();
            let chunk = table.read(&cols, &skip[start..end]);
            methods_into(&chunk.columns, methods, targets)?;
            Ok((start, chunk.errors))
        })
        .collect::<Result<Vec<_>, UserError>>()?;
    let mut good: Vec<bool> = skip.iter().map(|s| !s).collect();
    let mut bad: Vec<BadRow> = values
        .errors
        .into_iter()
        .enumerate()
        .filter_map(|(i, e)| {
            e.map(|message| BadRow {
                line: rows.line(i),
                message,
            })
        })
        .collect();
    for (start, errors) in parts {
        for (i, e) in errors {
            good[start + i] = false;
            bad.push(BadRow {
                line: rows.line(start + i),
                message: header.with_column(e.to_string()),
            });
        }
    }
    Ok((results, good, bad))
}

/// Evaluate `methods` on a chunk's `columns` (rows without a model hold NaN, which the core marks invalid;
/// their results are ignored).
fn methods_over(
    columns: &ModelColumns,
    methods: &[Method],
) -> Result<Vec<MethodColumns>, UserError> {
    let n = columns.len();
    let mut out: Vec<MethodColumns> = methods.iter().map(|&m| MethodColumns::new(m, n)).collect();
    let targets = out
        .iter_mut()
        .map(|mc| ModeOutput {
            re: &mut mc.re,
            im: &mut mc.im,
            status: &mut mc.status,
            vector: None,
        })
        .collect();
    methods_into(columns, methods, targets)?;
    Ok(out)
}

/// Evaluate `methods` on a chunk's `columns` into `targets`, one per method, of the columns' length.
fn methods_into(
    columns: &ModelColumns,
    methods: &[Method],
    targets: Vec<ModeOutput>,
) -> Result<(), UserError> {
    let derivatives = columns.columns()?;
    let options = BatchOptions::default();
    for (&method, target) in methods.iter().zip(targets) {
        // Only the methods that use C_D/C_L get it: the core treats a NaN there as invalid input.
        let cdcl = columns.cd_over_cl().filter(|_| method.needs_drag_to_lift());
        batch::approx_phugoid(method, &derivatives, cdcl, target, &options)?;
    }
    Ok(())
}
