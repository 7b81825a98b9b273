//! The structured solver and the generic one against eigenvalues computed independently to 60 digits
//! (mpmath's `eig` of the 6x6 matrix of Eq. 1, not the quartic): `tests/data/structured_reference.csv`,
//! made by `tests/data/structured_reference.py` from the inputs that `dump_reference_inputs` writes
//! (`cargo test --release --test structured_reference -- --ignored dump_reference_inputs`, then
//! `python3 tests/data/structured_reference.py`). The inputs are the first 400 airplanes of seed 7 and the
//! 40 cases of the next 20 000 where structured and generic differ most.

use phugoid_core::exact::{self, structured};
use phugoid_core::{Complex64, Derivatives};

const DATA: &str = include_str!("data/structured_reference.csv");

/// Each row: the eight derivatives, then the four dynamic eigenvalues as `re im` pairs.
fn rows() -> Vec<(Derivatives, [Complex64; 4])> {
    DATA.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("rx"))
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.trim().parse().unwrap()).collect();
            assert_eq!(v.len(), 16, "row {l}");
            let d = Derivatives::from_array([v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]]);
            let ev = [0, 1, 2, 3].map(|k| Complex64::new(v[8 + 2 * k], v[9 + 2 * k]));
            (d, ev)
        })
        .collect()
}

/// Relative distance from `z` to the nearest reference eigenvalue.
fn nearest(z: Complex64, reference: &[Complex64; 4]) -> f64 {
    reference
        .iter()
        .map(|r| (z - r).norm() / r.norm())
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn structured_roots_match_60_digit_eigenvalues() {
    let rows = rows();
    assert!(rows.len() >= 400);
    let (mut solved, mut worst) = (0, 0.0f64);
    for (d, reference) in &rows {
        let Ok(s) = structured::solve(d) else {
            continue;
        };
        solved += 1;
        for z in s
            .phugoid
            .roots
            .both()
            .into_iter()
            .chain(s.short_period.roots.both())
        {
            let e = nearest(z, reference);
            worst = worst.max(e);
            assert!(
                e < 1e-13,
                "{d:?}: {z} is {e:e} from the reference {reference:?}"
            );
        }
    }
    eprintln!(
        "structured: {solved} of {} solved, worst relative error {worst:e}",
        rows.len()
    );
    assert!(solved >= rows.len() / 2);
}

#[test]
fn generic_roots_match_60_digit_eigenvalues() {
    let mut worst = 0.0f64;
    for (d, reference) in rows() {
        let g = exact::solve_generic(&d).unwrap();
        for z in g
            .phugoid
            .roots
            .both()
            .into_iter()
            .chain(g.short_period.roots.both())
        {
            let e = nearest(z, &reference);
            worst = worst.max(e);
            // The generic path is accurate to its backward error, not to rounding in the small roots.
            assert!(
                e < 1e-9,
                "{d:?}: {z} is {e:e} from the reference {reference:?}"
            );
        }
    }
    eprintln!("generic: worst relative error {worst:e}");
}

#[test]
#[ignore = "writes tests/data/structured_reference_inputs.csv (then run tests/data/structured_reference.py)"]
fn dump_reference_inputs() {
    let mut picked: Vec<Derivatives> = phugoid_suite::derivatives(7, 400);
    let mut scored: Vec<(f64, Derivatives)> = phugoid_suite::derivatives(7, 20_400)[400..]
        .iter()
        .filter_map(|d| {
            let s = structured::solve(d).ok()?;
            let g = exact::solve_generic(d).ok()?;
            let (a, b) = (s.phugoid.roots.dominant(), g.phugoid.roots.dominant());
            Some(((a - b).norm() / b.norm(), *d))
        })
        .collect();
    scored.sort_by(|a, b| b.0.total_cmp(&a.0));
    picked.extend(scored.iter().take(40).map(|(_, d)| *d));
    let mut out = String::from("rx,rz,rm,rg,rx_alpha,rz_alpha,rm_alpha,rm_q\n");
    for d in picked {
        let a = d.to_array().map(|x| format!("{x:?}"));
        out.push_str(&a.join(","));
        out.push('\n');
    }
    std::fs::write(
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/data/structured_reference_inputs.csv"
        ),
        out,
    )
    .unwrap();
}
