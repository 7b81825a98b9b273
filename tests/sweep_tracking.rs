//! Mode tracking: the phugoid branch followed by continuity where the modes come close, and the
//! transitions of the phugoid pair between oscillatory and real.

use nalgebra::Matrix6;
use num_complex::Complex64;
use phugoid_core::exact::identify_modes;
use phugoid_core::sweep::track::follow;
use phugoid_core::sweep::{Axis, Parameter, SweepSpec};
use phugoid_core::{CaseSpec, Model, Roots};

fn c(re: f64, im: f64) -> Complex64 {
    Complex64::new(re, im)
}

/// Six eigenvalues: rigid pair, a phugoid pair `p`, another pair `s` (in a scrambled order).
fn six(p: Complex64, s: Complex64) -> [Complex64; 6] {
    [s.conj(), c(0.0, 0.0), p, s, c(0.0, 0.0), p.conj()]
}

#[test]
fn follows_the_branch_through_a_crossing_of_natural_frequencies() {
    // The "phugoid" frequency rises from 0.002 to 0.006 through a fixed, more damped pair of natural
    // frequency 0.0042: ordering by frequency swaps the two after t = 0.55; continuity does not.
    let other = c(-0.003, 0.003);
    let mut history: Vec<Roots> = Vec::new();
    let mut swapped_by_frequency = 0;
    for k in 0..=100 {
        let t = k as f64 / 100.0;
        let p = c(-0.001, 0.002 + 0.004 * t);
        let ev = six(p, other);
        let (ph, sp) = follow(&history, &ev);
        assert_eq!(ph, Roots::from_pair(p, p.conj()), "t = {t}");
        assert_eq!(sp, Roots::from_pair(other, other.conj()), "t = {t}");
        if identify_modes(&ev).0 != ph {
            swapped_by_frequency += 1;
        }
        history.push(ph);
    }
    assert!(swapped_by_frequency > 30, "{swapped_by_frequency}");
}

#[test]
fn follows_a_pair_that_turns_real() {
    // A pair whose discriminant changes sign, next to a distant pair: the two real roots it splits into
    // are taken, not the other pair.
    let other = c(-0.03, 0.05);
    let mut history: Vec<Roots> = Vec::new();
    for k in 0..=40 {
        let d = 1e-6 * (20.0 - k as f64); // discriminant, positive = complex
        let (re, split) = (-0.0004, d.abs().sqrt());
        let ev = if d > 0.0 {
            six(c(re, split), other)
        } else {
            [
                c(re - split, 0.0),
                c(0.0, 0.0),
                c(re + split, 0.0),
                other,
                c(0.0, 0.0),
                other.conj(),
            ]
        };
        let (ph, _) = follow(&history, &ev);
        if d > 0.0 {
            assert!(ph.is_oscillatory());
        } else {
            assert_eq!(ph, Roots::Real([re - split, re + split]), "k = {k}");
        }
        history.push(ph);
    }
}

/// The eigenvalues of Eq. (1) from nalgebra, for an independent check of the tracked roots.
fn eigenvalues(m: &Model) -> Vec<Complex64> {
    let d = m.derivatives;
    #[rustfmt::skip]
    let a = Matrix6::new(
        d.rx, d.rx_alpha, 0.0, 0.0, 0.0, -d.rg,
        d.rz, d.rz_alpha, 1.0, 0.0, 0.0, 0.0,
        d.rm, d.rm_alpha, d.rm_q, 0.0, 0.0, 0.0,
        1.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 1.0, 0.0, 0.0, 0.0, -1.0,
        0.0, 0.0, 1.0, 0.0, 0.0, 0.0,
    );
    a.complex_eigenvalues().iter().copied().collect()
}

#[test]
fn sweep_where_the_modes_come_close_stays_on_the_phugoid() {
    // A very weak short period (R_z,alpha = R_M,q = -1e-4) and R_M,alpha towards zero: the short-period
    // natural frequency falls from about eight times the phugoid's to below it, so ordering the pairs by
    // frequency (identify_modes) would switch branches part way.
    let mut model = Model::paper();
    model.derivatives.rz_alpha = -1e-4;
    model.derivatives.rm_q = -1e-4;
    let axis = Axis::log(Parameter::RmAlpha, -1e-3, -1e-7, 241).unwrap();
    let sweep = SweepSpec::new(CaseSpec::Derivatives(model), vec![axis])
        .build()
        .unwrap();
    let track = sweep.track().unwrap();
    let table = sweep.evaluate().unwrap();
    let mut closest_ratio = f64::INFINITY;
    for i in 0..track.values.len() {
        let ph = track.phugoid[i].unwrap();
        let sp = track.short_period[i].unwrap();
        let lp = ph.dominant();
        // The tracked roots are eigenvalues of Eq. (1).
        let ev = eigenvalues(&sweep.model_at(i).unwrap());
        for root in ph.both().into_iter().chain(sp.both()) {
            let nearest = ev
                .iter()
                .map(|z| (z - root).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(
                nearest < 1e-9 * root.norm(),
                "point {i}: {root} not an eigenvalue"
            );
        }
        // The table's exact columns are the tracked branch.
        assert_eq!(table.values("exact_re").unwrap()[i], lp.re);
        assert_eq!(table.values("exact_im").unwrap()[i], lp.im);
        // Continuity: each step moves the phugoid much less than the distance to the other mode.
        if i > 0 {
            let prev = track.phugoid[i - 1].unwrap().dominant();
            let gap = sp
                .both()
                .iter()
                .map(|z| (z - lp).norm())
                .fold(f64::INFINITY, f64::min);
            assert!((lp - prev).norm() < 0.25 * gap, "jump at point {i}");
        }
        closest_ratio = closest_ratio.min(sp.undamped_frequency() / ph.undamped_frequency());
    }
    assert!(
        closest_ratio < 1.5,
        "modes never came close: {closest_ratio}"
    );
}

#[test]
fn phugoid_turns_real_as_pitch_stability_vanishes() {
    // The paper's derivatives with R_M,alpha from -0.0022 towards zero: R_s -> 0 and the pair splits.
    let axis = Axis::log(Parameter::RmAlpha, -0.0022, -1e-6, 200).unwrap();
    let sweep = SweepSpec::new(CaseSpec::Derivatives(Model::paper()), vec![axis])
        .build()
        .unwrap();
    let track = sweep.track().unwrap();
    assert_eq!(track.transitions.len(), 1, "{:?}", track.transitions);
    let t = track.transitions[0];
    assert!(!t.becomes_oscillatory);
    assert!(track.phugoid[t.index - 1].unwrap().is_oscillatory());
    assert!(!track.phugoid[t.index].unwrap().is_oscillatory());
    // Independently: just before the refined value, the smallest dynamic pair of Eq. (1) is complex;
    // just after it, real.
    let smallest_dynamic = |x: f64| {
        let mut ev = eigenvalues(&sweep.model_with(&[x]).unwrap());
        ev.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
        ev[2]
    };
    assert!(smallest_dynamic(t.value * (1.0 + 1e-6)).im.abs() > 0.0);
    assert_eq!(smallest_dynamic(t.value * (1.0 - 1e-6)).im, 0.0);
    // The table marks the same points.
    let table = sweep.evaluate().unwrap();
    let osc = table.values("exact_oscillatory").unwrap();
    assert_eq!(osc[t.index - 1], 1.0);
    assert_eq!(osc[t.index], 0.0);
    assert!(table.values("exact_im").unwrap()[t.index].is_nan());
    assert!(!table.values("exact_real_root_1").unwrap()[t.index].is_nan());
}

#[test]
fn tracking_and_crossings_need_one_axis() {
    let a = Axis::linear(Parameter::RmAlpha, -0.003, -0.001, 3).unwrap();
    let b = Axis::linear(Parameter::RmQ, -0.04, -0.02, 3).unwrap();
    let sweep = SweepSpec::new(CaseSpec::Derivatives(Model::paper()), vec![a, b])
        .build()
        .unwrap();
    assert!(sweep.track().is_err());
    assert!(sweep
        .crossings(phugoid_core::sweep::Event::Divergence)
        .is_err());
}
