//! The evaluation against its definition: the same table for any thread count, and the exact columns as
//! the per-point functions give them (here because rayon is a dependency of this crate).

use super::{figures, Axis, Parameter, SweepSpec};
use crate::case::DragPolar;
use crate::spec::{Air, CaseSpec, DimensionalSpec, LiftDrag};
use crate::units::Meters;
use crate::Case;

fn pool(threads: usize) -> rayon::ThreadPool {
    match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
        Ok(pool) => pool,
        Err(e) => panic!("thread pool: {e}"),
    }
}

/// The Mechanics of Flight airplane on a drag polar, C_L from the trim (C_D/C_L from the polar).
fn trimmed() -> DimensionalSpec {
    let mut spec = DimensionalSpec::from_case(&Case::mechanics_of_flight());
    spec.lift_drag = LiftDrag::Polar {
        polar: DragPolar {
            cd0: 0.02,
            oswald: 0.85,
            aspect_ratio: 6.0,
        },
        cl: None,
    };
    spec
}

#[test]
fn bit_identical_for_one_and_two_threads() {
    let mut spec = trimmed();
    spec.air = Air::Altitude(Meters(1000.0));
    let a = Axis::linear(Parameter::Airspeed, 30.0, 90.0, 40).unwrap();
    let b = Axis::log(Parameter::Iyy, 1000.0, 100_000.0, 50).unwrap();
    let sweep = SweepSpec::new(CaseSpec::Dimensional(spec), vec![a, b])
        .build()
        .unwrap();
    let one = pool(1).install(|| sweep.evaluate().unwrap());
    let two = pool(2).install(|| sweep.evaluate().unwrap());
    // More threads than blocks and an odd count, too.
    let three = pool(3).install(|| sweep.evaluate().unwrap());
    assert_eq!(one.len(), 2000);
    for other in [&two, &three] {
        for (x, y) in one.columns.iter().zip(&other.columns) {
            assert_eq!(x.name, y.name);
            assert!(
                x.values
                    .iter()
                    .zip(&y.values)
                    .all(|(p, q)| p.to_bits() == q.to_bits()),
                "column {} differs",
                x.name
            );
        }
        assert_eq!(one.statuses, other.statuses);
        assert_eq!(one.failures, other.failures);
    }
    // The crossings (parallel evaluation of each method, then bisection) too.
    let line = SweepSpec::new(
        CaseSpec::Dimensional(spec),
        vec![Axis::linear(Parameter::Airspeed, 25.0, 120.0, 96).unwrap()],
    )
    .build()
    .unwrap();
    let c1 = pool(1).install(|| line.crossings(super::Event::Divergence).unwrap());
    let c2 = pool(2).install(|| line.crossings(super::Event::Divergence).unwrap());
    assert_eq!(c1, c2);
}

#[test]
fn six_eigenvalues_keep_both_roots_of_a_real_phugoid() {
    // The paper's airplane with 17 times its speed damping: the phugoid is two distinct real roots, which
    // the structured kernel answers; both must be among the six (not one root twice).
    let mut d = crate::Derivatives::PAPER;
    d.rx = -0.0125;
    let ev = super::track::six_eigenvalues(&d).unwrap();
    let reference = crate::exact::eigenvalues(&d).unwrap();
    for r in reference {
        let nearest = ev
            .iter()
            .map(|z| (z - r).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            nearest <= 1e-12 * r.norm().max(1e-3),
            "{r} missing from {ev:?}"
        );
    }
    let (ph, _) = crate::exact::identify_modes(&ev);
    assert!(!ph.is_oscillatory(), "{ph:?}");
}

/// A paper's figure about another airplane keeps the figure's axis, methods and title, and the case.
#[test]
fn a_figure_of_another_case_is_the_figure_on_that_case() {
    let case = CaseSpec::Dimensional(crate::DimensionalSpec::from_case(&crate::Case {
        aero: crate::AeroCoefficients {
            cm_q: -15.0,
            ..crate::Case::mechanics_of_flight().aero
        },
        ..crate::Case::mechanics_of_flight()
    }));
    for n in 1..=3 {
        let paper = figures::figure(n).unwrap();
        let other = figures::figure_of(n, case).unwrap();
        assert_eq!(other.case, case);
        assert_eq!(
            (&other.axes, &other.methods, &other.title),
            (&paper.axes, &paper.methods, &paper.title)
        );
    }
    assert!(figures::figure_of(4, case).is_err());
}

/// The exact method's columns of a table (the parallel pass over lines) against the per-point functions:
/// each point's model and kernel eigenvalues on their own, followed along each line of the last axis from
/// the range's first point ([`super::track::follow`]), the cells and the phugoid level from those roots.
#[test]
fn exact_columns_are_the_per_point_functions_followed_along_each_line() {
    use super::kernel::{grouped_eigenvalues, ExactInput};
    use crate::handling::{criteria, ModeMeasures};
    use crate::mode::Roots;
    use crate::Status;
    use num_complex::Complex64;

    // A weak short period and R_M,alpha away from zero: the short period's natural frequency rises from
    // below the phugoid's along each line (tests/sweep_tracking.rs runs the other way), so continuity and
    // identify_modes part, and each line's first point (identify_modes) shows where the history restarts;
    // with the Results airplane's scales for the periods and levels.
    let mut model = crate::Model::paper();
    model.derivatives.rz_alpha = -1e-4;
    model.scales = Some(Case::mechanics_of_flight().scales());
    let rm_q = Axis::linear(Parameter::RmQ, -3e-4, -1e-4, 3).unwrap();
    let rm_alpha = Axis::log(Parameter::RmAlpha, -1e-7, -1e-3, 61).unwrap();
    let sweep = SweepSpec::new(CaseSpec::Derivatives(model), vec![rm_q, rm_alpha])
        .build()
        .unwrap();
    let n = sweep.len();
    let line = 61;
    let mut reassigned = 0;
    for range in [0..n, 5..n - 4, 40..45, 100..101, 70..183] {
        let table = sweep.evaluate_range(range.clone()).unwrap();
        let col = |name: &str| &table.column(name).unwrap().values;
        let status = &table.status(crate::Method::Exact).unwrap().values;
        let mut history: Vec<Roots> = Vec::new();
        for (row, i) in range.clone().enumerate() {
            if i % line == 0 {
                history.clear();
            }
            let model = sweep.model_at(i).unwrap();
            let mut ev = [None];
            grouped_eigenvalues(&[(0, ExactInput::of(&model))], &mut ev);
            let ev = ev[0].take().unwrap().unwrap();
            let (ph, _) = super::track::follow(&history, &ev);
            if ph != crate::exact::identify_modes(&ev).0 {
                reassigned += 1;
            }
            history.push(ph);
            let s = model.scales.unwrap();
            let rate = |x: f64| s.rate_per_second(x).0;
            let (re, im, period, reals, per_second) = match ph {
                Roots::Oscillatory(l) => {
                    let (re, im) = (l.0.re, l.0.im);
                    let z = Complex64::new(rate(re), rate(im));
                    let period = 2.0 * std::f64::consts::PI / rate(im);
                    (re, im, period, [f64::NAN; 2], Roots::from_pair(z, z.conj()))
                }
                Roots::Real([a, b]) => {
                    let nan = f64::NAN;
                    (nan, nan, nan, [a, b], Roots::Real([rate(b), rate(b)]))
                }
            };
            let flag = |b: bool| if b { 1.0 } else { 0.0 };
            let level = criteria::phugoid_level(&ModeMeasures::from_roots_per_second(&per_second));
            let want = [
                ("exact_re", re),
                ("exact_im", im),
                ("exact_dominant_re", ph.dominant().re),
                ("exact_oscillatory", flag(ph.is_oscillatory())),
                ("exact_divergent", flag(ph.is_divergent())),
                (
                    "exact_damping_ratio",
                    ph.damping_ratio().unwrap_or(f64::NAN),
                ),
                ("exact_period_s", period),
                ("exact_real_root_1", reals[0]),
                ("exact_real_root_2", reals[1]),
                ("exact_phugoid_level", f64::from(level.0.number())),
            ];
            for (name, value) in want {
                assert_eq!(
                    col(name)[row].to_bits(),
                    value.to_bits(),
                    "{name} at point {i} of range {range:?}: {} != {value}",
                    col(name)[row]
                );
            }
            assert_eq!(status[row], Status::of_roots(&ph), "status at point {i}");
        }
    }
    // The grid crosses the modes' frequencies: continuity re-pairs some points.
    assert!(reassigned > 0);
}

/// The approximations' cells and statuses (the batch's lane path over each block, the scalar rule where
/// the lanes reject a point) against each point's model through the scalar `estimate_roots` and
/// `fill_mode`, bit for bit: a trimmed dimensional sweep with a polar (C_D/C_L given), the full model's
/// terms swept (climb, alpha-dot), and derivative sweeps with and without C_D/C_L whose R_M,alpha crosses
/// zero (real pairs, divergence, methods that do not apply); ranges that leave partial lane groups.
#[test]
fn approximation_columns_are_the_scalar_estimates_bit_for_bit() {
    use super::eval::fill_mode;
    use crate::approx::estimate_roots;
    use crate::{Method, Model, Status};

    let polar = trimmed();
    let plain = DimensionalSpec::from_case(&Case::mechanics_of_flight());
    let mut no_ratio = Model::paper();
    no_ratio.cd_over_cl = None;
    let sweeps = [
        (
            CaseSpec::Dimensional(polar),
            vec![
                Axis::linear(Parameter::Airspeed, 20.0, 150.0, 37).unwrap(),
                Axis::log(Parameter::Iyy, 500.0, 50_000.0, 11).unwrap(),
            ],
        ),
        (
            CaseSpec::Dimensional(plain),
            vec![
                Axis::linear(Parameter::ClimbAngle, -0.2, 0.2, 13).unwrap(),
                Axis::linear(Parameter::CmAlphaDot, -8.0, 0.0, 29).unwrap(),
            ],
        ),
        (
            // L/D below 1/sqrt(2): Eq. (11)'s pair real, both roots negative.
            CaseSpec::Dimensional(plain),
            vec![Axis::log(Parameter::LiftToDrag, 0.2, 30.0, 41).unwrap()],
        ),
        (
            CaseSpec::Derivatives(Model::paper()),
            vec![Axis::linear(Parameter::RmAlpha, -0.5, 0.05, 523).unwrap()],
        ),
        (
            CaseSpec::Derivatives(no_ratio),
            vec![Axis::linear(Parameter::RmAlpha, -0.5, 0.05, 261).unwrap()],
        ),
    ];
    let mut seen = [0usize; 5];
    let mut overdamped = 0;
    for (case, axes) in sweeps {
        let sweep = SweepSpec::new(case, axes).build().unwrap();
        let n = sweep.len();
        for range in [0..n, 3..n - 2] {
            let table = sweep.evaluate_range(range.clone()).unwrap();
            for &method in &sweep.methods()[1..] {
                let name = method.name();
                let status = &table.status(method).unwrap().values;
                let mut names = vec![
                    format!("{name}_re"),
                    format!("{name}_im"),
                    format!("{name}_dominant_re"),
                    format!("{name}_oscillatory"),
                    format!("{name}_divergent"),
                    format!("{name}_damping_ratio"),
                ];
                if sweep.has_scales() {
                    names.push(format!("{name}_period_s"));
                }
                let cols: Vec<&Vec<f64>> = names
                    .iter()
                    .map(|c| &table.column(c).unwrap().values)
                    .collect();
                for (row, i) in range.clone().enumerate() {
                    if table.status(Method::Exact).unwrap().values[row] == Status::InvalidInput {
                        continue;
                    }
                    let model = sweep.model_at(i).unwrap();
                    let mut want = vec![f64::NAN; names.len()];
                    let want_status = match estimate_roots(method, &model) {
                        Ok(r) => fill_mode(&mut want, &r, model.scales.as_ref()),
                        Err(_) => Status::NotApplicable,
                    };
                    assert_eq!(status[row], want_status, "{name} status at point {i}");
                    seen[want_status as usize] += 1;
                    overdamped += usize::from(want[5] >= 1.0);
                    for (c, w) in cols.iter().zip(&want) {
                        assert_eq!(c[row].to_bits(), w.to_bits(), "{name} at point {i}");
                    }
                }
            }
        }
    }
    // Oscillatory and real pairs, and methods that do not apply, all arise; real pairs of one sign (whose
    // damping ratio reads the smaller root) too.
    assert!(seen[..3].iter().all(|&k| k > 0), "{seen:?}");
    assert!(overdamped > 0);
}
