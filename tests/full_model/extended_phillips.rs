//! phillips_full beside Eq. (34), against the full model's exact phugoid, and the damping split of a
//! full-model case.

use super::*;

fn relative_error(approx: Complex64, exact: Complex64) -> f64 {
    (approx - exact).norm() / exact.norm()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Errors of `phillips_full` and of Eq. (34) (on the effective derivatives, as every interface evaluates
/// it) against the exact phugoid of the full model, with the modes' separation (smallest short-period root
/// over the phugoid root), over the airplanes whose exact phugoid is oscillatory and both methods answer.
/// A method's error is that of the nearer of its roots, so a method predicting no oscillation is counted.
fn error_table(ds: &[FullDerivatives]) -> Vec<(f64, f64, f64)> {
    let mut rows = Vec::new();
    for d in ds {
        let Ok(e) = full_exact::solve(d) else {
            continue;
        };
        let Some(exact) = e.phugoid.roots.oscillatory() else {
            continue;
        };
        let err = |r: phugoid_core::Roots| {
            r.both()
                .iter()
                .map(|z| relative_error(*z, exact.0))
                .fold(f64::INFINITY, f64::min)
        };
        let separation = e
            .short_period
            .roots
            .both()
            .iter()
            .map(|z| z.norm())
            .fold(f64::INFINITY, f64::min)
            / exact.0.norm();
        if let (Ok(a), Ok(b)) = (
            phillips::phillips(&d.effective()),
            phillips_full::phillips_full(d),
        ) {
            rows.push((err(b.roots), err(a.roots), separation));
        }
    }
    rows
}

#[test]
fn phillips_full_is_closer_than_eq_34_on_the_full_model() {
    let all: Vec<FullDerivatives> = full_derivatives(41, 3000);
    let rows = error_table(&all);
    assert!(rows.len() > 2000);
    // The whole set, and the airplanes whose short period is at least 3 times the phugoid (the premise of
    // any second-order phugoid approximation; below it statically unstable airplanes have a real
    // "short-period" root as slow as the phugoid).
    for (name, min_separation) in [("all", 0.0), ("separated", 3.0)] {
        let set: Vec<_> = rows.iter().filter(|r| r.2 >= min_separation).collect();
        let full: Vec<f64> = set.iter().map(|r| r.0).collect();
        let paper: Vec<f64> = set.iter().map(|r| r.1).collect();
        let closer = set.iter().filter(|r| r.0 < r.1).count() as f64 / set.len() as f64;
        let worst = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
        eprintln!(
            "{name}: {} airplanes; phillips_full median {:.3e} worst {:.3e}; Eq. (34) median {:.3e} \
             worst {:.3e}; phillips_full closer on {:.1} %",
            set.len(),
            median(full.clone()),
            worst(&full),
            median(paper.clone()),
            worst(&paper),
            100.0 * closer
        );
        // Keeping R_M,u (C_m,u) in the alpha-q balance is worth an order of magnitude in the median.
        assert!(median(full.clone()) * 10.0 < median(paper), "{name}");
        assert!(closer > 0.9, "{name}: closer on {closer}");
    }
    // The published airplanes with full-model data: phillips_full within 3 % of the exact phugoid, closer
    // than Eq. (34) (whose speed stability misses C_m,u's share of the phugoid frequency).
    let approach = b747_approach();
    let approach =
        phugoid_core::longitudinal::reduce::from_case(&approach.case, &approach.extra).unwrap();
    for (name, d) in [
        ("747 cruise", b747().reduce().unwrap()),
        ("747 approach", approach),
    ] {
        let r = error_table(&[d]);
        eprintln!(
            "{name}: phillips_full {:.3e}, Eq. (34) {:.3e}",
            r[0].0, r[0].1
        );
        assert!(r[0].0 < r[0].1 && r[0].0 < 0.03, "{name}");
    }
}

#[test]
fn damping_split_of_the_full_model_is_phillips_full_s() {
    let mut checked = 0;
    for d in full_derivatives(17, 300) {
        let model = phugoid_core::Model::from_full(&d);
        let Some(l) = phillips_full::roots(&d).ok().and_then(|r| r.oscillatory()) else {
            continue;
        };
        let (r, split) = phugoid_core::analysis::damping_split(&model).unwrap();
        assert_eq!(r, phillips_full::ratios(&d).unwrap());
        // The three parts are minus the real part of phillips_full's root.
        assert!(
            (split.total() + l.0.re).abs() <= 1e-12 * l.0.norm(),
            "{d:?}: {} vs {}",
            split.total(),
            l.0.re
        );
        checked += 1;
    }
    assert!(checked > 150, "{checked}");
    // The paper's model keeps Eq. (38)'s split where C_D/C_L is known.
    let paper = phugoid_core::Model::paper();
    let (r, split) = phugoid_core::analysis::damping_split(&paper).unwrap();
    let d = &paper.derivatives;
    assert_eq!(r, PhugoidRatios::new(d).unwrap());
    assert_eq!(
        split,
        phugoid_core::damping::DampingSplit::level(d, &r, paper.cd_over_cl.unwrap())
    );
}

#[test]
fn natural_frequency_of_a_full_model_case_is_phillips_full_s() {
    // The undamped natural frequency an analysis reports is that of the approximation its ratios belong to:
    // phillips_full's Eq. (33') for the full model, nearer the exact phugoid's sqrt(l1 l2) than Eq. (33)
    // on the effective derivatives (the paper's approximation, which drops the new terms).
    let (mut full_errors, mut paper_errors) = (Vec::new(), Vec::new());
    for d in full_derivatives(23, 300) {
        let model = phugoid_core::Model::from_full(&d);
        let w = phugoid_core::analysis::natural_frequency(&model);
        assert_eq!(w.per_tau, phillips_full::natural_frequency(&d).ok());
        let labels = phugoid_core::analysis::equations(&model);
        assert_eq!(labels.ratios, phugoid_core::analysis::FULL_RATIOS);
        assert_eq!(labels.damping_form, "Eq. (34)");
        assert!(labels.natural_frequency.contains("phillips_full"));
        let (Some(w), Ok(e), Ok(w33)) = (
            w.per_tau,
            full_exact::solve(&d),
            phillips::natural_frequency(&d.effective()),
        ) else {
            continue;
        };
        let exact = e.phugoid.roots.undamped_frequency();
        full_errors.push((w - exact).abs() / exact);
        paper_errors.push((w33 - exact).abs() / exact);
    }
    assert!(full_errors.len() > 150, "{}", full_errors.len());
    let (full, paper) = (median(full_errors), median(paper_errors));
    eprintln!("natural frequency against the exact phugoid's, median: Eq. (33') {full:e}, Eq. (33) {paper:e}");
    assert!(full < 0.5 * paper, "Eq. (33') {full:e}, Eq. (33) {paper:e}");
    // The paper's model keeps Eqs. (33) and (39).
    let paper = phugoid_core::Model::paper();
    let w = phugoid_core::analysis::natural_frequency(&paper);
    assert_eq!(
        w.per_tau,
        phillips::natural_frequency(&paper.derivatives).ok()
    );
    assert_eq!(
        w.per_second,
        phugoid_core::damping::natural_frequency_per_second(
            &paper.derivatives,
            &paper.scales.unwrap()
        )
        .ok()
        .map(|w| w.0)
    );
    let labels = phugoid_core::analysis::equations(&paper);
    assert_eq!(labels.ratios, phugoid_core::analysis::PAPER_RATIOS);
    assert_eq!(labels.natural_frequency, "Eqs. (33), (39)");
}
