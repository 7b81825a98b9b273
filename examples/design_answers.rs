//! The two design questions for the Mechanics of Flight airplane: is its phugoid (and short period)
//! acceptable (MIL-F-8785C levels, Category B, Class I), and which inputs move its phugoid damping most
//! (exact sensitivities, beside what Phillips' Eq. (34) predicts)? Then the same airplane in the full
//! model (alpha-dot, pitch-rate lift, a 5 deg climb), and `d lambda / d R` over a column of airplanes.
//!
//! `cargo run --release --example design_answers`

use phugoid_core::batch::{self, BatchOptions, DerivativeColumns, ModeOutput, SensitivityOutput};
use phugoid_core::handling::{self, Category, Class, Criteria, ModeMeasures};
use phugoid_core::sensitivity::{gradient_names, sensitivities, Sensitivity, GRADIENT_LEN};
use phugoid_core::units::Radians;
use phugoid_core::{Analysis, Case, CaseSpec, Complex64, DimensionalSpec, Method};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let case = Case::mechanics_of_flight();
    let analysis = Analysis::new(&case.model()?)?;
    let measures = |m| analysis.characteristics(m).map(|c| ModeMeasures::from(&c));
    let (Some(ph), Some(sp)) = (
        measures(&analysis.exact.phugoid),
        measures(&analysis.exact.short_period),
    ) else {
        return Err("no reference scales".into());
    };
    let criteria = Criteria {
        category: Some(Category::B),
        class: Some(Class::I),
    };
    let hq = handling::evaluate(&ph, &sp, Some(handling::n_alpha(&case)), criteria)?;
    println!("phugoid: {} ({})", hq.phugoid.level, hq.phugoid.reason);
    if let Some(b) = &hq.short_period.b {
        println!("short period, category B: {}", b.level);
        println!("  damping: {}", b.damping.reason);
        if let Some(cap) = &b.cap {
            println!("  CAP: {}", cap.reason);
        }
    }

    let s = sensitivities(&CaseSpec::Dimensional(DimensionalSpec::from_case(&case)))?;
    println!("what moves the phugoid damping ratio most (+10% of the input, to first order):");
    let phillips = s.approximation(Method::Phillips);
    for (key, elasticity) in s.phugoid.ranked_by_damping(5) {
        let predicted = phillips.and_then(|p| p.damping_ratio_elasticity(key));
        println!(
            "  +10% {key}: zeta {:+.2}% (Eq. 34 predicts {:+.2}%)",
            10.0 * elasticity,
            10.0 * predicted.unwrap_or(f64::NAN)
        );
    }
    if let Some(Sensitivity::Bounded(d)) = s.phugoid.get("cm_q") {
        println!(
            "d lambda/d cm_q = {:.3e} {:+.3e}i 1/s, d period/d cm_q = {:.3} s",
            d.eigenvalue_per_s.map_or(f64::NAN, |z| z.re),
            d.eigenvalue_per_s.map_or(f64::NAN, |z| z.im),
            d.period_s.unwrap_or(f64::NAN)
        );
    }

    // The full model: the same airplane with alpha-dot and pitch-rate terms, climbing at 5 deg.
    let mut full = DimensionalSpec::from_case(&case);
    full.extra.cl_q = 3.9;
    full.extra.cm_alpha_dot = -4.4;
    full.extra.cl_alpha_dot = 1.7;
    full.extra.climb_angle = Radians(5f64.to_radians());
    let s = sensitivities(&CaseSpec::Dimensional(full))?;
    println!("full model, 5 deg climb (beside it what phillips_full, Eq. 34 for the full model, predicts):");
    let full_form = s.approximation(Method::PhillipsFull);
    for (key, elasticity) in s.phugoid.ranked_by_damping(3) {
        let predicted = full_form.and_then(|p| p.damping_ratio_elasticity(key));
        println!(
            "  +10% {key}: zeta {:+.2}% (phillips_full {:+.2}%)",
            10.0 * elasticity,
            10.0 * predicted.unwrap_or(f64::NAN)
        );
    }
    for key in ["cm_alpha_dot", "climb_angle"] {
        if let Some(Sensitivity::Bounded(d)) = s.phugoid.get(key) {
            println!(
                "  d zeta/d {key} = {:+.4}",
                d.damping_ratio.unwrap_or(f64::NAN)
            );
        }
    }

    // d lambda / d R over columns (here three airplanes: rm_q scaled), the batch Python's
    // phugoid.sensitivities calls.
    let d = analysis.model.derivatives.to_array();
    let columns: Vec<Vec<f64>> = (0..8)
        .map(|j| {
            [1.0, 1.5, 2.0]
                .iter()
                .map(|f| if j == 7 { d[j] * f } else { d[j] })
                .collect()
        })
        .collect();
    let cols = DerivativeColumns::new(std::array::from_fn(|j| columns[j].as_slice()))?;
    let n = cols.len();
    let (mut re, mut im, mut st) = (vec![0.0; n], vec![0.0; n], vec![0u8; n]);
    let mut grad = vec![Complex64::new(0.0, 0.0); GRADIENT_LEN * n];
    batch::exact_sensitivities(
        &cols,
        SensitivityOutput {
            mode: ModeOutput {
                re: &mut re,
                im: &mut im,
                status: &mut st,
                vector: None,
            },
            gradient: Some(&mut grad),
        },
        None,
        &BatchOptions::default(),
    )?;
    let k = gradient_names()
        .iter()
        .position(|n| *n == "rm_q")
        .unwrap_or(7);
    for i in 0..n {
        let g = grad[GRADIENT_LEN * i + k];
        println!(
            "rm_q = {:.5}: phugoid d lambda/d rm_q = {:.4e} {:+.4e}i per unit tau",
            columns[7][i], g.re, g.im
        );
    }
    Ok(())
}
