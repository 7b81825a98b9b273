//! The exact batch on the full model beside the paper's: the same generated airplanes
//! (`phugoid_suite::generate`, seed 2026) as Eq. (1) and with every new term of the full model non-zero
//! (pitch-rate and alpha-dot terms, speed derivatives, climbs within +-15 deg), single-threaded, phugoid
//! roots alone (the kernel pass) and with the eigenvector.
//!
//! `cargo bench --bench full_model`. The cost per point of the full model over the paper's is the ratio
//! of the two groups' times.

use criterion::{criterion_group, BenchmarkId, Criterion, Throughput};
use phugoid_core::batch::{self, BatchOptions, DerivativeColumns};
use phugoid_core::longitudinal::FullDerivatives;
use phugoid_suite::{Columns, Outputs};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;

const SEED: u64 = 2026;
/// Airplanes per batch (`FULL_MODEL_POINTS` to change: small enough, every column stays in cache).
fn points() -> usize {
    std::env::var("FULL_MODEL_POINTS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1 << 16)
}

/// Each generated airplane with full-model terms of the sizes published data give, relative to its own
/// derivatives (C_L,q and C_L,alphadot a fraction of C_L,alpha, C_m,alphadot of C_m,q, ...).
fn full_model(d: &phugoid_core::Derivatives, rng: &mut ChaCha8Rng) -> FullDerivatives {
    let mut f = |lo: f64, hi: f64| lo + (hi - lo) * rng.random::<f64>();
    FullDerivatives::from_parts(
        *d,
        [
            f(-0.2, 0.2) * d.rx,
            f(-0.1, 0.1) * d.rz,
            f(-0.2, 0.2) * d.rm,
            f(-0.02, 0.02) * d.rx_alpha,
            f(0.05, 0.4) * d.rz_alpha,
            f(-0.1, 0.3) * d.rz_alpha,
            f(0.1, 0.5) * d.rm_q,
            f(-15.0, 15.0).to_radians(),
        ],
    )
}

/// The paper-model and full-model columns of the same airplanes (the full model's extra columns).
fn inputs() -> (Columns, Vec<Vec<f64>>) {
    let paper: Vec<_> = phugoid_suite::generate(SEED, points())
        .into_iter()
        .map(|g| g.derivatives)
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(SEED);
    let full: Vec<FullDerivatives> = paper.iter().map(|d| full_model(d, &mut rng)).collect();
    let cols = Columns::new(&paper);
    let extra: Vec<Vec<f64>> = (0..8)
        .map(|j| full.iter().map(|d| d.extras()[j]).collect())
        .collect();
    (cols, extra)
}

/// The full-model view: the paper's columns with the eight extra columns beside them.
fn full_view<'a>(cols: &'a Columns, extra: &'a [Vec<f64>]) -> DerivativeColumns<'a> {
    cols.view()
        .with_extras(std::array::from_fn(|j| Some(&extra[j][..])))
        .expect("every extra column has the paper columns' length")
}

fn bench(c: &mut Criterion) {
    let (cols, extra) = inputs();
    let options = BatchOptions::single_thread();
    let mut out = Outputs::new(points());
    let mut group = c.benchmark_group("full_model");
    group.throughput(Throughput::Elements(points() as u64));
    group.sample_size(20);
    for vectors in [false, true] {
        let what = if vectors { "phugoid+vector" } else { "phugoid" };
        group.bench_function(BenchmarkId::new("paper", what), |b| {
            b.iter(|| {
                batch::exact_phugoid(&cols.view(), out.output(vectors), &options).unwrap();
                black_box(&out.re);
            })
        });
        let view = full_view(&cols, &extra);
        group.bench_function(BenchmarkId::new("full", what), |b| {
            b.iter(|| {
                batch::exact_phugoid(&view, out.output(vectors), &options).unwrap();
                black_box(&out.re);
            })
        });
    }
    group.finish();
}

/// One run of one batch, for `valgrind --tool=callgrind` (instruction counts): `FULL_MODEL_ONCE=paper`,
/// `full`, or `none` (the setup alone, to subtract); `FULL_MODEL_VECTORS=1` with the eigenvector.
fn once(which: &str) {
    let (cols, extra) = inputs();
    let vectors = std::env::var("FULL_MODEL_VECTORS").is_ok_and(|v| v == "1");
    let mut out = Outputs::new(points());
    let options = BatchOptions::single_thread();
    let view = match which {
        "paper" => cols.view(),
        "full" => full_view(&cols, &extra),
        _ => return,
    };
    let stats = batch::exact_phugoid(&view, out.output(vectors), &options).unwrap();
    black_box(&out.re);
    eprintln!("{which}: {stats:?}");
    // `FULL_MODEL_REPEAT=N`: N more batches timed by the thread's time on a processor (the scheduler's
    // account, /proc/thread-self/schedstat), which a machine shared with other work does not inflate as
    // it does wall time.
    let repeat: usize = std::env::var("FULL_MODEL_REPEAT")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0);
    if repeat > 0 {
        let start = on_cpu_ns();
        for _ in 0..repeat {
            batch::exact_phugoid(&view, out.output(vectors), &options).unwrap();
            black_box(&out.re);
        }
        let ns = (on_cpu_ns() - start) as f64 / (repeat * points()) as f64;
        println!("{which}: {ns:.2} ns/point on a processor ({repeat} batches)");
    }
}

/// This thread's time on a processor so far, in ns (the first field of its schedstat).
fn on_cpu_ns() -> u64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse().ok())
        .expect("/proc/thread-self/schedstat (Linux) gives the time on a processor")
}

criterion_group!(benches, bench);

fn main() {
    if let Ok(which) = std::env::var("FULL_MODEL_ONCE") {
        once(&which);
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
