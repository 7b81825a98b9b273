//! Sweep throughput: 10^3- and 10^6-point sweeps of the Results airplane with every method, against two
//! baselines measured in the same run:
//! - `baseline/nalgebra_eigenvalues`: nalgebra's `complex_eigenvalues` of the 6x6 matrix of Eq. (1) for each
//!   of the same 10^3 points, one thread (what a naive sweep would spend on the exact solution alone);
//! - `baseline/copy_table`: copying a buffer the size of the 10^6-point table (the memory traffic floor).
//!
//! Run: `cargo bench --bench sweep -- --quick` (figures and the command in benches/README.md).

use criterion::{criterion_group, criterion_main, BatchSize, Criterion, Throughput};
use phugoid_core::sweep::{Axis, Parameter, Sweep, SweepSpec};
use phugoid_core::system::system_matrix;
use phugoid_core::{Case, CaseSpec, DimensionalSpec};
use std::hint::black_box;

fn base() -> CaseSpec {
    CaseSpec::Dimensional(DimensionalSpec::from_case(&Case::mechanics_of_flight()))
}

/// A 1-D sweep of C_M,alpha with `n` points.
fn sweep_1d(n: usize) -> Sweep {
    let axis = Axis::log(Parameter::CmAlpha, -0.01, -10.0, n).unwrap();
    SweepSpec::new(base(), vec![axis]).build().unwrap()
}

/// A 2-D sweep airspeed x C_M,alpha with `n` x `n` points.
fn sweep_2d(n: usize) -> Sweep {
    let v = Axis::linear(Parameter::Airspeed, 30.0, 90.0, n).unwrap();
    let cm = Axis::log(Parameter::CmAlpha, -0.01, -10.0, n).unwrap();
    SweepSpec::new(base(), vec![v, cm]).build().unwrap()
}

fn benches(c: &mut Criterion) {
    let small = sweep_1d(1000);
    let mut g = c.benchmark_group("sweep");
    g.throughput(Throughput::Elements(1000));
    g.bench_function("1e3_points_all_methods", |b| {
        b.iter(|| black_box(small.evaluate().unwrap()))
    });
    let one_thread = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    g.bench_function("1e3_points_all_methods_1_thread", |b| {
        b.iter(|| one_thread.install(|| black_box(small.evaluate().unwrap())))
    });
    g.bench_function("1e3_points_track", |b| {
        b.iter(|| {
            black_box(small.track().unwrap());
        })
    });
    let matrices: Vec<_> = (0..small.len())
        .map(|i| system_matrix(&small.model_at(i).unwrap().derivatives))
        .collect();
    g.bench_function("baseline/nalgebra_eigenvalues_1e3", |b| {
        b.iter(|| {
            for m in &matrices {
                black_box(m.complex_eigenvalues());
            }
        })
    });
    g.finish();

    let large = sweep_2d(1000);
    let mut g = c.benchmark_group("sweep_1e6");
    g.sample_size(10);
    g.throughput(Throughput::Elements(large.len() as u64));
    g.bench_function("1e6_points_all_methods_chunked", |b| {
        b.iter(|| {
            let mut rows = 0;
            for chunk in large.chunks(100_000) {
                rows += black_box(chunk).len();
            }
            assert_eq!(rows, 1_000_000);
        })
    });
    let width = large.column_info().len();
    let table = vec![1.0f64; large.len() * width];
    g.bench_function("baseline/copy_table", |b| {
        b.iter_batched_ref(
            || vec![0.0f64; table.len()],
            |out| out.copy_from_slice(&table),
            BatchSize::LargeInput,
        )
    });
    g.finish();
}

criterion_group!(sweep_benches, benches);
criterion_main!(sweep_benches);
