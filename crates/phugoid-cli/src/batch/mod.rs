//! `phugoid batch TABLE.csv [-o OUT.csv] [--skip-bad]`: every row of a CSV table is a case.
//!
//! Columns are either the derivative names (`rx, rz, rm, rg, rx_alpha, rz_alpha, rm_alpha, rm_q`, optional
//! `cd_over_cl`, `airspeed`, `chord` and the full model's terms, absent = zero), the
//! `[dimensional_derivatives]` names (`x_u, ..., m_q, airspeed, chord`), or the dimensional key names of a case file (`mass` or `weight`,
//! `wing_area`, `chord`, `iyy`, `airspeed`, `density` or `altitude`, `gravity`, `cl`, `cd`, `cl_alpha`,
//! `cd_alpha`, `cm_alpha`, `cm_q`, `cd0`, `oswald`, `aspect_ratio`, `thrust`, ...). An empty cell is a value
//! not given (an error only if the case needs it). Other columns are carried through untouched.
//!
//! The output repeats the input columns and adds, for each method, `<method>_re` and `<method>_im` (the
//! dimensionless eigenvalue in the upper half-plane; empty where the method does not apply or the mode is not
//! oscillatory), then `exact_oscillatory` and `exact_divergent`.
//!
//! The table streams through in chunks ([`DEFAULT_CHUNK_ROWS`] rows), so memory does not grow with its
//! length: a [`Source`] reads a chunk of rows (sequential: the CSV reader is; in a thread of its own, ahead
//! of the rest), [`evaluate::evaluate`] turns the chunk into the core's columns (a table of derivative
//! columns column by column, cells parsed or Parquet numbers taken as they are, through the core's
//! [`phugoid_core::case_file::DerivativeTable`]; a table in another form row by row, each row a core
//! [`Model`], in parallel) and evaluates the methods with the core's structure-of-arrays batch functions ([`phugoid_core::batch`], parallel inside),
//! a [`Sink`] encodes the chunk's rows (CSV text or a Parquet row group, in parallel) while the next chunk
//! is evaluated, and an [`Append`] adds the encoded chunks to the output in order ([`stream`], through
//! the stages of [`crate::pipeline`], which the sweep's Parquet output shares). The CSV source and sink are [`csv_io`]'s.
//!
//! Nothing is written unless every row is good (or `--skip-bad` is given): a file output goes to a
//! temporary file beside it, renamed when complete; standard output (and a pipe or device given as `-o`)
//! gets the table only at the end, spooled meanwhile in memory, then past 16 MiB in an unnamed temporary file
//! of the system's temporary directory ([`crate::output::write_whole`]). A bad row stops the writing, not
//! the reading: the rest of the table is still read and evaluated, so that the message counts every bad row.
//!
//! Test hooks: the environment variable `PHUGOID_BATCH_CHUNK_ROWS` sets the rows per chunk (the tests use
//! small chunks to cross chunk boundaries), and `PHUGOID_BATCH_ROW_BY_ROW` (any value) reads a table of
//! derivative columns row by row, each row as a case, in place of column by column (the tests compare
//! the two); neither changes anything in the output.

mod csv_io;
mod evaluate;
mod header;
mod parquet_io;

use crate::format::TableFormat;
use crate::output::write_whole;
use crate::parquet::{EncodedGroup, Kind};
use crate::pipeline::Stages;
use crate::UserError;
use csv_io::{CsvSink, CsvSource};
use evaluate::{BadRow, Evaluated, Rows};
use header::Header;
use parquet_io::{ParquetSink, ParquetSource};
use phugoid_core::longitudinal::{DimensionalDerivatives, ExtraCoefficients, FullDerivatives};
use phugoid_core::{Derivatives, Method, Model};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// Arguments of `phugoid batch`.
#[derive(clap::Args)]
#[command(after_help = after_help())]
pub struct Args {
    /// The input table: CSV with a header row (CRLF line ends and a UTF-8 byte-order mark are accepted),
    /// or Parquet when the name ends in .parquet (numbers, booleans and strings; nulls are empty cells).
    #[arg(value_name = "TABLE.csv|TABLE.parquet")]
    pub table: PathBuf,
    /// Output file, CSV or Parquet (written whole or not at all); standard output (CSV) if absent.
    #[arg(short = 'o', long = "output", value_name = "OUT.csv|OUT.parquet")]
    pub output: Option<PathBuf>,
    /// Output format (default: by the output file's extension, .csv or .parquet; else csv).
    #[arg(long, value_parser = crate::format::parser(&[TableFormat::Csv, TableFormat::Parquet]))]
    pub format: Option<TableFormat>,
    /// Report bad rows as warnings and leave their results empty, instead of stopping.
    #[arg(long)]
    pub skip_bad: bool,
    /// Methods to evaluate, comma separated (exact is always included). Default: all. Their columns keep
    /// the order of the method table.
    #[arg(long, value_delimiter = ',', value_name = "M,...")]
    pub methods: Vec<String>,
    /// No progress line (shown on a terminal when a table takes more than two seconds).
    #[arg(long, short = 'q')]
    pub quiet: bool,
}

/// The help on columns: the derivative, full-model, textbook and method names from the core's tables.
fn after_help() -> String {
    let last = |name: &'static str| name.rsplit('.').next().unwrap_or(name);
    format!(
        "Columns: the derivative names ({}, optional cd_over_cl and the full model's {}, absent = zero), \
the [dimensional_derivatives] names ({}) or the dimensional key names of a case file (mass or weight, \
wing_area, chord, iyy, airspeed, density or altitude, gravity, cl, cd, cl_alpha, cd_alpha, cm_alpha, cm_q, \
or cd0, oswald, aspect_ratio; thrust, dthrust_dv, angle, x_offset, z_offset; {}), SI units. Other columns \
are carried through. Added columns: <method>_re, <method>_im for {} (dimensionless eigenvalue per unit tau, \
upper half-plane; empty where the method does not apply or the mode is not oscillatory), \
exact_oscillatory, exact_divergent. A bad row stops the run (exit code 2, nothing written) unless \
--skip-bad. The table streams through in chunks: memory does not grow with the number of rows. An output \
file is written beside its target and renamed when complete; standard output receives the table only at \
the end (held meanwhile in memory, past 16 MiB in a temporary file of the system's temporary directory, \
TMPDIR), so a failed run never leaves half a table. A Parquet input (TABLE.parquet) is read chunk by \
chunk: number columns as numbers, string columns as text, nulls as empty cells; its bad rows are named by \
row (1 = the first data row). A Parquet output (-o OUT.parquet or --format parquet) has the input columns \
in their types (text for a CSV input), the results as float64 (null where the CSV cell is empty) and the \
flags as booleans.",
        Derivatives::NAMES.join(", "),
        FullDerivatives::EXTRA_NAMES.join(", "),
        DimensionalDerivatives::NAMES.map(last).join(", "),
        ExtraCoefficients::NAMES.map(last).join(", "),
        Method::ALL.map(Method::name).join(", "),
    )
}

/// Rows per chunk: enough for the core's parallel passes and the parallel formatting to share the work,
/// few enough that a chunk's records, models, results and text stay within tens of MB.
pub const DEFAULT_CHUNK_ROWS: usize = 16_384;

/// Environment variable overriding [`DEFAULT_CHUNK_ROWS`] (a test hook).
const CHUNK_ROWS_VARIABLE: &str = "PHUGOID_BATCH_CHUNK_ROWS";

/// Environment variable making every table read row by row (a test hook).
const ROW_BY_ROW_VARIABLE: &str = "PHUGOID_BATCH_ROW_BY_ROW";

/// The header a run uses: `header`, or read row by row under the test hook.
fn run_header(header: &Header) -> Header {
    match std::env::var_os(ROW_BY_ROW_VARIABLE) {
        Some(_) => header.clone().row_by_row(),
        None => header.clone(),
    }
}

/// Where rows come from, a chunk at a time.
pub trait Source: Send {
    /// A chunk of rows.
    type Rows: Rows;
    /// The next chunk of at most `max_rows` rows, or `None` at the end of the table.
    fn next_chunk(&mut self, max_rows: usize) -> Result<Option<Self::Rows>, UserError>;
    /// How far the reading has come, in bytes of the input (for the progress line).
    fn position(&self) -> u64;
}

/// What the evaluated chunks become: each chunk encoded as the output holds it (formatted or compressed,
/// in parallel, while the chunk before it is appended), for an [`Append`] to add to the output in order.
pub trait Sink<R>: Sync {
    /// A chunk as the output holds it.
    type Encoded: Send;
    /// Encode a chunk's rows and results (the chunk is the encoding's: its cells may be moved into it).
    fn encode(&self, chunk: Evaluated<R>) -> Result<Self::Encoded, UserError>;
}

/// The output, which takes the encoded chunks in order.
pub trait Append<E> {
    /// Add a chunk after the ones before it.
    fn append(&mut self, encoded: E) -> Result<(), UserError>;
}

/// A CSV table read and every row turned into a model (or the reason it cannot be): the whole table at
/// once, through the same reader as `phugoid batch` (used by the fuzz target).
pub struct Table {
    /// The records as read (carried through to the output).
    pub records: Vec<csv::StringRecord>,
    /// The line of each record in the file (1-based; the header is line 1).
    pub lines: Vec<u64>,
    /// Each row's model, or a message naming the column, the value and what was expected.
    pub models: Vec<Result<Model, String>>,
}

/// Read a CSV table of cases from `bytes` (`file` names it in messages). A UTF-8 byte-order mark and CRLF
/// line ends are accepted. Errors for the whole table (empty, bad header, CSV syntax) are returned; a bad
/// row is a per-row message in [`Table::models`].
pub fn read_table(bytes: &[u8], file: &str) -> Result<Table, UserError> {
    if csv_io::is_blank(bytes)? {
        return Err(empty(file));
    }
    let mut source = CsvSource::new(bytes, file)?;
    let Some(rows) = source.next_chunk(usize::MAX)? else {
        return Err(no_rows(file));
    };
    let models = rows.models(source.header());
    Ok(Table {
        records: rows.records,
        lines: rows.lines,
        models,
    })
}

fn empty(file: &str) -> UserError {
    UserError(format!(
        "{file}: the file is empty: expected a CSV table with a header row"
    ))
}

fn no_rows(file: &str) -> UserError {
    UserError(format!(
        "{file}: no data rows after the header: expected at least one case"
    ))
}

/// Bad rows reported one by one with `--skip-bad`; the rest are counted.
const MAX_WARNINGS: usize = 20;

/// The bad rows met so far.
struct Tally<'a> {
    file: &'a str,
    /// What a row's number counts in messages: `line` (of a CSV file) or `row` (of a Parquet table).
    place: &'static str,
    skip_bad: bool,
    /// The first bad rows: the first one names the error (without `--skip-bad`), the first
    /// [`MAX_WARNINGS`] are the warnings (with it), told once the whole table is read.
    first: Vec<BadRow>,
    count: usize,
}

impl Tally<'_> {
    /// Count a chunk's bad rows (in line order), keeping the first ones.
    fn note(&mut self, bad: Vec<BadRow>) {
        self.count += bad.len();
        let keep = if self.skip_bad { MAX_WARNINGS } else { 1 };
        let room = keep.saturating_sub(self.first.len());
        self.first.extend(bad.into_iter().take(room));
    }

    /// Whether the run has failed (a bad row without `--skip-bad`): nothing more is written.
    fn failed(&self) -> bool {
        !self.skip_bad && self.count > 0
    }

    /// The error of a run with bad rows and no `--skip-bad` (the first one and how many others), or the
    /// warnings of the rows skipped.
    fn finish(self, progress: &Progress) -> Result<(), UserError> {
        if !self.skip_bad {
            let Some(first) = self.first.first() else {
                return Ok(());
            };
            let more = match self.count {
                1 => String::new(),
                k => format!(" ({} more bad rows; --skip-bad to skip them)", k - 1),
            };
            return Err(UserError(format!(
                "{}: {} {}: {}{more}",
                self.file, self.place, first.line, first.message
            )));
        }
        progress.suspend(|| {
            for b in &self.first {
                eprintln!(
                    "warning: {}: {} {}: {} (row skipped)",
                    self.file, self.place, b.line, b.message
                );
            }
            // A table of a million bad rows should not print a million lines.
            if self.count > MAX_WARNINGS {
                eprintln!(
                    "warning: {}: {} more bad rows skipped ({} in all)",
                    self.file,
                    self.count - MAX_WARNINGS,
                    self.count
                );
            }
        });
        Ok(())
    }
}

/// A progress line on a terminal for the runs that take a while: bytes read, rows done and their rate.
struct Progress {
    bar: Option<indicatif::ProgressBar>,
    start: Instant,
}

/// A run shows its progress line once it has taken this long.
const PROGRESS_AFTER: Duration = Duration::from_secs(2);

impl Progress {
    fn new(total_bytes: u64, quiet: bool) -> Self {
        let bar = (!quiet && std::io::stderr().is_terminal()).then(|| {
            let bar = indicatif::ProgressBar::with_draw_target(
                Some(total_bytes),
                indicatif::ProgressDrawTarget::hidden(),
            );
            if let Ok(style) = indicatif::ProgressStyle::with_template(
                "{msg}, {bytes}/{total_bytes} read {wide_bar} eta {eta}",
            ) {
                bar.set_style(style);
            }
            bar
        });
        Self {
            bar,
            start: Instant::now(),
        }
    }

    fn update(&self, rows: u64, bytes: u64) {
        let Some(bar) = &self.bar else { return };
        let elapsed = self.start.elapsed();
        if elapsed < PROGRESS_AFTER {
            return;
        }
        if bar.is_hidden() {
            bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
        }
        let rate = rows as f64 / elapsed.as_secs_f64();
        bar.set_message(format!(
            "{} rows ({} rows/s)",
            indicatif::HumanCount(rows),
            indicatif::HumanCount(rate as u64)
        ));
        bar.set_position(bytes);
    }

    /// Run `f` (printing a warning) with the line out of the way.
    fn suspend(&self, f: impl FnOnce()) {
        match &self.bar {
            Some(bar) => bar.suspend(f),
            None => f(),
        }
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

/// What a run does with its table.
struct Plan<'a> {
    header: &'a Header,
    methods: &'a [Method],
    chunk_rows: usize,
    skip_bad: bool,
    file: &'a str,
    /// `line` or `row`: see [`Tally`].
    place: &'static str,
}

/// Stream the rows of `source` through the evaluation and `sink`'s encoding into `out`, through the
/// stages of [`crate::pipeline`]: the source reads the next chunks in a thread of its own, each chunk is
/// encoded while the next one is evaluated (both in the thread pool), and the encoded chunks are
/// appended to the output in order. After a bad row (without `--skip-bad`) nothing more is encoded, but
/// the rest is read and evaluated to count the bad rows.
fn stream<S: Source, K: Sink<S::Rows>, A: Append<K::Encoded>>(
    mut source: S,
    sink: &K,
    out: &mut A,
    plan: &Plan,
    progress: &Progress,
) -> Result<(), UserError> {
    let mut tally = Tally {
        file: plan.file,
        place: plan.place,
        skip_bad: plan.skip_bad,
        first: Vec::new(),
        count: 0,
    };
    let mut rows = 0u64;
    let chunks = std::iter::from_fn(move || match source.next_chunk(plan.chunk_rows) {
        Ok(Some(r)) => Some(Ok((r, source.position()))),
        Ok(None) => None,
        Err(e) => Some(Err(e)),
    });
    crate::pipeline::run(
        chunks,
        Stages {
            evaluate: |(r, at)| evaluate::evaluate(r, plan.header, plan.methods).map(|c| (c, at)),
            inspect: |(chunk, at): &mut (Evaluated<S::Rows>, u64)| {
                rows += chunk.rows.len() as u64;
                tally.note(std::mem::take(&mut chunk.bad));
                progress.update(rows, *at);
                !tally.failed()
            },
            encode: |(chunk, _)| sink.encode(chunk),
            append: |encoded| out.append(encoded),
        },
    )?;
    if rows == 0 {
        return Err(no_rows(plan.file));
    }
    tally.finish(progress)
}

/// The rows per chunk: [`DEFAULT_CHUNK_ROWS`] or the test hook's value.
fn chunk_rows() -> Result<usize, UserError> {
    match std::env::var(CHUNK_ROWS_VARIABLE) {
        Err(_) => Ok(DEFAULT_CHUNK_ROWS),
        Ok(v) => v.trim().parse().ok().filter(|&n| n > 0).ok_or_else(|| {
            UserError(format!(
                "{CHUNK_ROWS_VARIABLE}={v:?}: expected a positive number of rows"
            ))
        }),
    }
}

/// Run `phugoid batch`.
pub fn run(args: Args) -> Result<(), UserError> {
    let file = args.table.display().to_string();
    let methods = crate::methods::with_exact(&args.methods)?;
    let format = crate::format::choose(
        args.format,
        args.output.as_deref(),
        &[TableFormat::Csv, TableFormat::Parquet],
    )?;
    let chunk_rows = chunk_rows()?;
    let plan = |header, place| Plan {
        header,
        methods: &methods,
        chunk_rows,
        skip_bad: args.skip_bad,
        file: &file,
        place,
    };
    if TableFormat::of_extension(&args.table) == Some(TableFormat::Parquet) {
        let source = ParquetSource::open(&args.table, &file)?;
        let header = run_header(source.header());
        let kinds = source.kinds();
        let size = std::fs::metadata(&args.table).map_or(0, |m| m.len());
        return run_with(source, &plan(&header, "row"), &args, format, &kinds, size);
    }
    let open = || {
        std::fs::File::open(&args.table).map_err(|e| UserError(format!("cannot read {file}: {e}")))
    };
    let input = open()?;
    let size = input.metadata().map_or(0, |m| m.len());
    if csv_io::is_blank(input).map_err(|e| UserError(format!("cannot read {file}: {e}")))? {
        return Err(empty(&file));
    }
    let source = CsvSource::new(open()?, &file)?;
    let header = run_header(source.header());
    // A CSV table's columns are text: carried through as read.
    let kinds = vec![Kind::Text; header.names.len()];
    run_with(source, &plan(&header, "line"), &args, format, &kinds, size)
}

/// Stream `source` into the output `format`: CSV (to a file or standard output, whole or not at all) or
/// a Parquet table (input columns stored as `kinds`).
fn run_with<S: Source>(
    source: S,
    plan: &Plan,
    args: &Args,
    format: TableFormat,
    kinds: &[Kind],
    size: u64,
) -> Result<(), UserError>
where
    CsvSink: Sink<S::Rows, Encoded = Vec<Vec<u8>>>,
    ParquetSink: Sink<S::Rows, Encoded = Option<EncodedGroup>>,
{
    let progress = Progress::new(size, args.quiet);
    let result = match (format, args.output.as_deref()) {
        (TableFormat::Parquet, Some(path)) => {
            ParquetSink::create(path, plan.header, kinds, plan.methods, plan.file).and_then(
                |(sink, mut writer)| {
                    stream(source, &sink, &mut writer, plan, &progress)?;
                    writer.finish()
                },
            )
        }
        _ => write_whole(args.output.as_deref(), |w| {
            let (sink, mut out) = CsvSink::new(w, plan.header, plan.methods)?;
            stream(source, &sink, &mut out, plan, &progress)
        }),
    };
    progress.finish();
    result
}
