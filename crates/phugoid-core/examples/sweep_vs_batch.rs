//! A sweep point against a batch point on the same airplanes: the core's sweep evaluation
//! (`Sweep::evaluate_range` in chunks, as `phugoid sweep` calls it: every method, tracking, ratios, damping
//! split, periods and handling levels) against the batch functions (`batch::approx_phugoid` for every
//! method, as `phugoid batch` calls them) on the models of the same grid points, laid out as columns.
//!
//! ```text
//! cargo run --release -p phugoid-core --example sweep_vs_batch -- [--steps 1000x300] [--repeat 3] [--threads 2]
//! ```
//!
//! The grid is airspeed (30-90 m/s) x C_M,alpha (-0.01 to -10, log) of the Results airplane, the grid of
//! `benches/sweep_vs_pyarrow.py`. Prints the best wall time of each per point and, where the system
//! reports it (Linux), the process CPU seconds of every thread over that best run.
use phugoid_core::batch::{self, BatchOptions, DerivativeColumns, ModeOutput};
use phugoid_core::sweep::{Axis, Parameter, Sweep, SweepSpec};
use phugoid_core::{Case, CaseSpec, DimensionalSpec, Model};
use std::time::Instant;

/// Points per call of the sweep, as the CLI's chunks.
const CHUNK: usize = 100_000;

fn sweep(airspeeds: usize, cm_alphas: usize) -> Result<Sweep, String> {
    let case = CaseSpec::Dimensional(DimensionalSpec::from_case(&Case::mechanics_of_flight()));
    let v = Axis::linear(Parameter::Airspeed, 30.0, 90.0, airspeeds).map_err(|e| e.to_string())?;
    let cm = Axis::log(Parameter::CmAlpha, -0.01, -10.0, cm_alphas).map_err(|e| e.to_string())?;
    SweepSpec::new(case, vec![v, cm])
        .build()
        .map_err(|e| e.to_string())
}

/// The process' CPU seconds (user + system, every thread), from /proc/self/stat; `None` elsewhere.
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the command name (which is in parentheses): utime and stime are the 12th and 13th.
    let rest = &stat[stat.rfind(')')? + 2..];
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = fields.get(11)?.parse::<f64>().ok()? + fields.get(12)?.parse::<f64>().ok()?;
    // The kernel's USER_HZ is 100 on every Linux architecture this runs on.
    Some(ticks / 100.0)
}

/// The best of `repeat` runs of `f`: (wall seconds, CPU seconds of that run).
fn best(repeat: usize, mut f: impl FnMut()) -> (f64, Option<f64>) {
    let mut out = (f64::INFINITY, None);
    for _ in 0..repeat {
        let c0 = cpu_seconds();
        let t0 = Instant::now();
        f();
        let wall = t0.elapsed().as_secs_f64();
        let cpu = c0.zip(cpu_seconds()).map(|(a, b)| b - a);
        if wall < out.0 {
            out = (wall, cpu);
        }
    }
    out
}

/// The sweep's models as the batch takes them: the derivative columns, the full model's terms, C_D/C_L.
struct Columns {
    base: [Vec<f64>; 8],
    extras: [Vec<f64>; 8],
    full: bool,
    cd_over_cl: Vec<f64>,
}

impl Columns {
    fn of(models: &[Model]) -> Self {
        let mut c = Columns {
            base: Default::default(),
            extras: Default::default(),
            full: models.iter().any(|m| m.extras.iter().any(|&x| x != 0.0)),
            cd_over_cl: Vec::with_capacity(models.len()),
        };
        for m in models {
            for (col, v) in c.base.iter_mut().zip(m.derivatives.to_array()) {
                col.push(v);
            }
            for (col, v) in c.extras.iter_mut().zip(m.extras) {
                col.push(v);
            }
            c.cd_over_cl.push(m.cd_over_cl.unwrap_or(f64::NAN));
        }
        c
    }

    fn view(&self) -> Result<DerivativeColumns<'_>, String> {
        let cols = DerivativeColumns::new(std::array::from_fn(|k| self.base[k].as_slice()))
            .map_err(|e| e.to_string())?;
        if self.full {
            cols.with_extras(std::array::from_fn(|k| Some(self.extras[k].as_slice())))
                .map_err(|e| e.to_string())
        } else {
            Ok(cols)
        }
    }
}

fn run() -> Result<(), String> {
    let mut steps = (1000, 300);
    let mut repeat = 3;
    let mut threads = None;
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let value = it.next().ok_or(format!("{a}: a value expected"))?;
        match a.as_str() {
            "--steps" => {
                let (x, y) = value
                    .split_once('x')
                    .ok_or(format!("--steps {value}: expected AxB"))?;
                steps = (
                    x.parse().map_err(|_| format!("--steps {value}"))?,
                    y.parse().map_err(|_| format!("--steps {value}"))?,
                );
            }
            "--repeat" => repeat = value.parse().map_err(|_| format!("--repeat {value}"))?,
            "--threads" => threads = Some(value.parse().map_err(|_| format!("--threads {value}"))?),
            _ => return Err(format!("unknown option {a}")),
        }
    }
    if let Some(t) = threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build_global()
            .map_err(|e| e.to_string())?;
    }
    let sweep = sweep(steps.0, steps.1)?;
    let n = sweep.len();
    let models = (0..n)
        .map(|i| sweep.model_at(i).map_err(|e| e.to_string()))
        .collect::<Result<Vec<Model>, String>>()?;
    let columns = Columns::of(&models);
    let cols = columns.view()?;
    let options = BatchOptions {
        threads,
        ..BatchOptions::default()
    };

    let (sweep_wall, sweep_cpu) = best(repeat, || {
        let mut start = 0;
        while start < n {
            let end = (start + CHUNK).min(n);
            if let Ok(table) = sweep.evaluate_range(start..end) {
                std::hint::black_box(&table);
            }
            start = end;
        }
    });
    let (mut re, mut im, mut status) = (vec![0.0; n], vec![0.0; n], vec![0u8; n]);
    let (batch_wall, batch_cpu) = best(repeat, || {
        for &method in sweep.methods() {
            let out = ModeOutput {
                re: &mut re,
                im: &mut im,
                status: &mut status,
                vector: None,
            };
            let ratio = method
                .needs_drag_to_lift()
                .then_some(columns.cd_over_cl.as_slice());
            let stats = batch::approx_phugoid(method, &cols, ratio, out, &options);
            std::hint::black_box(&stats);
        }
    });
    let per_point = |s: f64| s / n as f64 * 1e9;
    let cpu = |c: Option<f64>| c.map_or("-".to_string(), |c| format!("{c:.2} CPU-s"));
    println!(
        "{n} points ({}x{}), {} methods, best of {repeat}, threads {}",
        steps.0,
        steps.1,
        sweep.methods().len(),
        threads.map_or("all".to_string(), |t| t.to_string())
    );
    println!(
        "sweep  (evaluate_range, chunks of {CHUNK}): {sweep_wall:.3} s, {:.0} ns/point, {}",
        per_point(sweep_wall),
        cpu(sweep_cpu)
    );
    println!(
        "batch  (approx_phugoid, every method):     {batch_wall:.3} s, {:.0} ns/point, {}",
        per_point(batch_wall),
        cpu(batch_cpu)
    );
    println!(
        "sweep point / batch point: {:.2} (wall){}",
        sweep_wall / batch_wall,
        sweep_cpu
            .zip(batch_cpu)
            .map_or(String::new(), |(s, b)| format!(", {:.2} (CPU)", s / b))
    );
    Ok(())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}
