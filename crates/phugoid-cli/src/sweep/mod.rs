//! `phugoid sweep`: any input of a case over a grid, every point by the exact solution and every
//! approximation, written as CSV or JSON lines, optionally plotted. The numerics (grid, evaluation, mode
//! tracking, crossings) are the core's [`phugoid_core::sweep`]; this module reads the arguments, writes the
//! table and prints a summary.
//!
//! [`args`] reads the command line, [`help`] writes the long help, [`table`] the rows, [`summary`] the
//! closing lines; this file runs the sweep chunk by chunk and draws the plot.

mod args;
mod help;
mod summary;
mod table;

pub use args::Args;
pub use help::long_help;

use crate::format::TableFormat;
use crate::pipeline::Stages;
use crate::plot;
use crate::UserError;
use args::{base_case, build_axis, group_axes, methods};
use clap::ArgMatches;
use phugoid_core::sweep::{self, Sweep, SweepTable};
use phugoid_core::{CaseSpec, DimensionalSpec, LiftDrag};
use std::io::IsTerminal;
use std::path::PathBuf;
use summary::summary;
use table::{parquet_cells, parquet_sink, write_header, write_rows};

/// Points per evaluated chunk when streaming a sweep to its output.
const CHUNK: usize = 65_536;

/// Sweeps at least this long show a progress bar (when stderr is a terminal).
const PROGRESS_MIN_POINTS: usize = 200_000;

/// What a one-parameter sweep keeps for its plot and summary.
struct Curves {
    x: Vec<f64>,
    re: Vec<Vec<f64>>,
    im: Vec<Vec<f64>>,
    /// For a trimmed case (the paper's Discussion): the damping split and the exact damping, per tau.
    damping: Option<[Vec<f64>; 5]>,
}

/// Columns of the damping panel: the split of Eqs. (40), (42), (47), its total, and the exact phugoid's
/// dominant real part (plotted with its sign flipped, as a damping).
const DAMPING_COLUMNS: [&str; 5] = [
    "damping_drag",
    "damping_pitch",
    "damping_phase",
    "damping_total",
    "exact_dominant_re",
];

/// Evaluate the sweep chunk by chunk through the stages of [`crate::pipeline`], keeping the curves of a
/// one-parameter sweep and the failures: the core evaluates the chunks (in parallel on rayon's pool) in
/// the source's thread, each chunk is `encode`d (a Parquet row group, in parallel) while the next one is
/// evaluated, and `append` writes the encoded chunks in order.
fn stream<E: Send>(
    sweep: &Sweep,
    progress: Option<&indicatif::ProgressBar>,
    kept: &mut Kept,
    encode: impl Fn(SweepTable) -> Result<E, UserError> + Sync,
    append: impl FnMut(E) -> Result<(), UserError>,
) -> Result<(), UserError> {
    let name = sweep
        .grid()
        .axes()
        .first()
        .map_or("", |a| a.parameter.name());
    crate::pipeline::run(
        sweep.chunks(CHUNK).map(Ok),
        Stages {
            evaluate: Ok,
            inspect: |table: &mut SweepTable| {
                kept.note(sweep, name, table);
                if let Some(p) = progress {
                    p.inc(table.rows as u64);
                }
                true
            },
            encode,
            append,
        },
    )
}

/// What a run keeps of its chunks for the plot and the summary.
struct Kept {
    curves: Option<Curves>,
    /// The first failures' messages, and how many points failed.
    failures: Vec<String>,
    failure_count: usize,
}

impl Kept {
    /// Keep what `table` (a chunk of `sweep`, whose first axis is `name`) adds to the curves and failures.
    fn note(&mut self, sweep: &Sweep, name: &str, table: &SweepTable) {
        if let Some(c) = self.curves.as_mut() {
            if let Some(x) = table.values(name) {
                c.x.extend_from_slice(x);
            }
            for (k, m) in sweep.methods().iter().enumerate() {
                let re = table.values(&format!("{}_re", m.name())).unwrap_or(&[]);
                let im = table.values(&format!("{}_im", m.name())).unwrap_or(&[]);
                c.re[k].extend_from_slice(re);
                c.im[k].extend_from_slice(im);
            }
            if let Some(d) = c.damping.as_mut() {
                for (k, name) in DAMPING_COLUMNS.iter().enumerate() {
                    let v = table.values(name).unwrap_or(&[]);
                    if k == 4 {
                        d[k].extend(v.iter().map(|x| -x));
                    } else {
                        d[k].extend_from_slice(v);
                    }
                }
            }
        }
        self.failure_count += table.failures.len();
        for f in table
            .failures
            .iter()
            .take(3usize.saturating_sub(self.failures.len()))
        {
            self.failures.push(f.message.clone());
        }
    }
}

/// Run `phugoid sweep`.
pub fn run(args: Args, matches: &ArgMatches) -> Result<(), UserError> {
    let bare = args.param.is_empty()
        && args.figure.is_none()
        && args.output.is_none()
        && args.plot.is_none()
        && !args.has_base_case()
        && args.methods.is_empty()
        && args.handling.category.is_none()
        && args.handling.class.is_none();
    let (spec, case_name, criteria) = base_case(&args)?;
    let mut spec = if let Some(n) = args.figure {
        let mut s = sweep::figure(n)?;
        if args.has_base_case() {
            s.case = spec;
            s.title = format!("{} on {case_name}", s.title);
        }
        s
    } else if args.param.is_empty() {
        if !(args.from.is_empty()
            && args.to.is_empty()
            && args.steps.is_empty()
            && args.log.is_empty())
        {
            return Err(UserError(
                "--from/--to/--steps/--log without --param: expected --param NAME --from A --to B --steps N [--log]".into(),
            ));
        }
        let mut s = sweep::default_sweep();
        if args.has_base_case() {
            s.case = spec;
            s.title = format!("{} on {case_name}", s.title);
        }
        s
    } else {
        let axes = group_axes(&args, matches)?
            .iter()
            .map(build_axis)
            .collect::<Result<Vec<_>, _>>()?;
        let mut s = phugoid_core::SweepSpec::new(spec, axes);
        s.title = format!("{} ({case_name})", s.title);
        s
    };
    if let Some(m) = methods(&args)? {
        spec = spec.with_methods(&m);
    }
    spec = spec.with_handling(criteria);
    let sweep = spec.build()?;

    let (output, plot_path) = if bare {
        (
            Some(PathBuf::from("sweep.csv")),
            Some(PathBuf::from("sweep.svg")),
        )
    } else {
        (args.output.clone(), args.plot.clone())
    };
    let one_axis = sweep.grid().axes().len() == 1;
    if let Some(p) = &plot_path {
        if !one_axis {
            return Err(UserError(format!(
                "--plot {}: plotting needs a one-parameter sweep; this one has {} axes",
                p.display(),
                sweep.grid().axes().len()
            )));
        }
        let ext = p
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        if !matches!(ext.as_deref(), Some("svg") | Some("png")) {
            return Err(UserError(format!(
                "--plot {}: unknown image type: expected a file name ending in .svg or .png",
                p.display()
            )));
        }
    }

    let progress =
        (!args.quiet && std::io::stderr().is_terminal() && sweep.len() >= PROGRESS_MIN_POINTS)
            .then(|| {
                let bar = indicatif::ProgressBar::new(sweep.len() as u64);
                if let Ok(style) = indicatif::ProgressStyle::with_template(
                    "{bar:40} {pos}/{len} points, {per_sec}, eta {eta}",
                ) {
                    bar.set_style(style);
                }
                bar
            });
    let k = sweep.methods().len();
    // The Discussion's view: a trimmed case (drag polar, no fixed C_L) also plots the damping split.
    let trimmed = matches!(
        sweep.spec().case,
        CaseSpec::Dimensional(DimensionalSpec {
            lift_drag: LiftDrag::Polar { cl: None, .. },
            ..
        })
    );
    let mut kept = Kept {
        curves: one_axis.then(|| Curves {
            x: Vec::new(),
            re: vec![Vec::new(); k],
            im: vec![Vec::new(); k],
            damping: trimmed.then(Default::default),
        }),
        failures: Vec::new(),
        failure_count: 0,
    };
    let format = crate::format::choose(
        args.format,
        output.as_deref(),
        &[TableFormat::Csv, TableFormat::Jsonl, TableFormat::Parquet],
    )?;
    match (format, output.as_deref()) {
        (TableFormat::Parquet, Some(path)) => {
            let mut writer = parquet_sink(&sweep, path)?;
            let encoder = writer.encoder();
            stream(
                &sweep,
                progress.as_ref(),
                &mut kept,
                |table| encoder.encode(&parquet_cells(&table)),
                |group| group.map_or(Ok(()), |g| writer.append(g)),
            )?;
            writer.finish()?;
        }
        // The text writers format a chunk in parallel windows as they write it: the chunk itself is
        // what they are given.
        _ => crate::output::write_to(output.as_deref(), |w| {
            write_header(w, &sweep, format)?;
            stream(&sweep, progress.as_ref(), &mut kept, Ok, |table| {
                write_rows(w, &table, format)
            })
        })?,
    }
    if let Some(p) = &progress {
        p.finish_and_clear();
    }

    let Kept {
        curves,
        failures,
        failure_count,
    } = kept;
    if let (Some(path), Some(c)) = (&plot_path, &curves) {
        let axis = sweep.grid().axes()[0];
        let series = sweep
            .methods()
            .iter()
            .enumerate()
            .map(|(i, m)| plot::Series {
                label: format!("{} {}", m.name(), m.equations()),
                re: c.re[i].clone(),
                im: c.im[i].clone(),
            })
            .collect();
        plot::write(
            path,
            &plot::Figure {
                title: &sweep.spec().title,
                x_name: axis.parameter.name(),
                x_unit: axis.parameter.unit(),
                x_log: axis.log,
                x: &c.x,
                series,
                damping: c.damping.as_ref().map(|d| {
                    [
                        "drag (Eq. 40)",
                        "pitch (Eq. 42)",
                        "phase (Eq. 47)",
                        "total",
                        "exact -Re(lambda)",
                    ]
                    .iter()
                    .zip(d)
                    .map(|(label, values)| plot::Line {
                        label: (*label).to_string(),
                        values: values.clone(),
                    })
                    .collect()
                }),
            },
        )?;
    }

    if !args.quiet {
        let summary = summary(
            &sweep,
            output.as_deref(),
            plot_path.as_deref(),
            &failures,
            failure_count,
        );
        // The summary goes where it does not mix with a table on standard output.
        if output.is_some() {
            crate::output::print_stdout(&summary)?;
        } else {
            eprint!("{summary}");
        }
    }
    Ok(())
}
