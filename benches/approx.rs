//! One of each approximation, per airplane, beside a baseline in the same run: nalgebra's
//! `complex_eigenvalues` on the same airplanes' matrices (the generic eigen-solve an approximation replaces)
//! and the exact solver (`exact::solve`). For every method, `estimate` (roots + eigenvector, what `analyze`
//! shows) and `estimate_roots` (roots only, what a sweep or a vectorized call needs).
//!
//! Then every approximation over the same airplanes as columns, single-threaded, roots only
//! (`batch::approx_phugoid` without an eigenvector output: what `phugoid batch`, a sweep or
//! `phugoid.eigenvalues` run).
//!
//! `cargo bench --bench approx`; benches/README.md holds the figures. For instruction counts,
//! `APPROX_ONCE=<method>` runs one batch of `APPROX_POINTS` (default 65 536) points by that method once
//! (`APPROX_ONCE=none`: the setup alone, to subtract), e.g. under `valgrind --tool=callgrind`.

use criterion::{criterion_group, BenchmarkId, Criterion, Throughput};
use phugoid_core::batch::{self, BatchOptions};
use phugoid_core::system::system_matrix;
use phugoid_core::{estimate, estimate_roots, exact, Method, Model};
use phugoid_suite::{Columns, Outputs};
use std::hint::black_box;

const SEED: u64 = 2026;
const N: usize = 10_000;

/// Generated dimensional airplanes of every family but the raw-derivative one (C_D/C_L known, so every
/// method has its inputs).
fn models() -> Vec<Model> {
    models_of(N)
}

/// `n` of the airplanes [`models`] takes.
fn models_of(n: usize) -> Vec<Model> {
    phugoid_suite::generate(SEED, 2 * n)
        .into_iter()
        .filter_map(|g| {
            g.case.map(|case| Model {
                derivatives: g.derivatives,
                extras: [0.0; 8],
                cd_over_cl: g.cd_over_cl,
                scales: Some(case.scales()),
            })
        })
        .take(n)
        .collect()
}

/// The columns of `models` and their C_D/C_L.
fn columns(models: &[Model]) -> (Columns, Vec<f64>) {
    let d: Vec<_> = models.iter().map(|m| m.derivatives).collect();
    let r = models
        .iter()
        .map(|m| m.cd_over_cl.unwrap_or(f64::NAN))
        .collect();
    (Columns::new(&d), r)
}

fn approximations(c: &mut Criterion) {
    let models = models();
    let mut group = c.benchmark_group("approx");
    group.throughput(Throughput::Elements(models.len() as u64));
    group.bench_function("baseline/nalgebra_complex_eigenvalues", |b| {
        b.iter(|| {
            for m in &models {
                black_box(system_matrix(&m.derivatives).complex_eigenvalues());
            }
        })
    });
    group.bench_function("baseline/exact_solve", |b| {
        b.iter(|| {
            for m in &models {
                let _ = black_box(exact::solve(&m.derivatives));
            }
        })
    });
    for method in Method::APPROXIMATIONS {
        group.bench_with_input(
            BenchmarkId::new("estimate", method.name()),
            &method,
            |b, &method| {
                b.iter(|| {
                    for m in &models {
                        let _ = black_box(estimate(method, m));
                    }
                })
            },
        );
        group.bench_with_input(
            BenchmarkId::new("estimate_roots", method.name()),
            &method,
            |b, &method| {
                b.iter(|| {
                    for m in &models {
                        let _ = black_box(estimate_roots(method, m));
                    }
                })
            },
        );
    }
    group.finish();
    let (cols, ratio) = columns(&models);
    let mut out = Outputs::new(models.len());
    let options = BatchOptions::single_thread();
    let mut group = c.benchmark_group("approx_batch");
    group.throughput(Throughput::Elements(models.len() as u64));
    for method in Method::APPROXIMATIONS {
        group.bench_with_input(
            BenchmarkId::new("roots", method.name()),
            &method,
            |b, &method| {
                b.iter(|| {
                    batch::approx_phugoid(
                        method,
                        &cols.view(),
                        Some(&ratio),
                        out.output(false),
                        &options,
                    )
                    .unwrap()
                })
            },
        );
    }
    group.finish();
}

/// One batch by the method named `which` (`none`: the setup alone), single-threaded, roots only.
fn once(which: &str) {
    let n = std::env::var("APPROX_POINTS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1 << 16);
    let (cols, ratio) = columns(&models_of(n));
    let mut out = Outputs::new(cols.len());
    let Ok(method) = which.parse::<Method>() else {
        return;
    };
    let options = BatchOptions::single_thread();
    let stats = batch::approx_phugoid(
        method,
        &cols.view(),
        Some(&ratio),
        out.output(false),
        &options,
    )
    .unwrap();
    black_box(&out.re);
    // A digest of every bit written, to compare builds (FNV-1a over re, im, status).
    let digest = out
        .re
        .iter()
        .chain(&out.im)
        .map(|x| x.to_bits())
        .chain(out.status.iter().map(|&s| u64::from(s)))
        .fold(0xcbf2_9ce4_8422_2325u64, |h, w| {
            (h ^ w).wrapping_mul(0x0000_0100_0000_01b3)
        });
    eprintln!("{which}: {stats:?}, digest {digest:016x}");
}

criterion_group!(benches, approximations);

fn main() {
    if let Ok(which) = std::env::var("APPROX_ONCE") {
        once(&which);
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
