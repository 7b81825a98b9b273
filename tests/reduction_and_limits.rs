//! Eq. (4) on the dimensional Results airplane, and the limits the paper states.

use ::approx::assert_abs_diff_eq;
use phugoid_core::*;

/// The Mechanics of Flight airplane reduces to the printed derivatives within their printed rounding
/// (half a unit of the last printed digit), with one exception: R_z.
///
/// Eq. (4) gives R_z = -(rho A_w cbar / 2m) C_L = -0.0055663 with C_L = 0.393 (and -0.0055670 = -2 R_g by
/// Eq. 8 with the trim C_L = 0.39304). Both round to -0.00557; the paper prints -0.00556, 0.63 units of the
/// last digit away: it is truncated, not rounded. The paper's own Eq. (8) identity R_z = -2 R_g holds for the
/// printed pair (-0.00556 = -2 x 0.00278), so the printed R_z is consistent with the printed R_g.
#[test]
fn mechanics_of_flight_airplane_reduces_to_the_printed_derivatives() {
    let case = Case::mechanics_of_flight();
    let d = case.derivatives().unwrap();
    let printed = Derivatives::PAPER;
    // Printed to 5 decimals: half a unit is 5e-6.
    let half_unit = 5e-6;
    for (name, (got, want)) in Derivatives::NAMES
        .iter()
        .zip(d.to_array().into_iter().zip(printed.to_array()))
    {
        if *name == "rz" {
            let off = (got - want) / 1e-5;
            assert!(
                (-0.70..-0.60).contains(&off),
                "rz = {got}: {off} units of the last digit"
            );
            assert_abs_diff_eq!((want / 1e-5).round(), (got / 1e-5).trunc());
        } else {
            assert!(
                (got - want).abs() <= half_unit,
                "{name} = {got}, printed {want}"
            );
        }
    }
    // The printed scales and coefficients.
    assert_abs_diff_eq!(case.condition.airspeed.value(), 54.864, epsilon = 5e-4);
    assert_abs_diff_eq!(case.airplane.chord.value(), 1.709, epsilon = 5e-4);
    let w = case.airplane.mass.value() * case.condition.gravity.value();
    let trim_cl = w / (case.condition.dynamic_pressure() * case.airplane.wing_area.value());
    assert_abs_diff_eq!(trim_cl, 0.393, epsilon = 5e-4);
}

/// Eq. (4) term by term from the SI values, written out independently of the core.
#[test]
fn eq4_with_thrust_term_by_term() {
    let mut case = Case::mechanics_of_flight();
    let thrust = Thrust {
        thrust: units::Newtons(1500.0),
        dthrust_dv: units::NewtonSecondsPerMeter(-12.0),
        angle: units::Radians(0.05),
        x_offset: units::Meters(0.3),
        z_offset: units::Meters(-0.4),
    };
    case.thrust = Some(thrust);
    let d = case.derivatives().unwrap();
    let (m, s, c, iyy): (f64, f64, f64, f64) = (
        1270.058636,
        17.1870624,
        17.1870624 / (33.0 * 0.3048),
        4067.453845,
    );
    let (rho, v, g) = (1.225055451, 54.864, 9.80665);
    let (cl, cd, cla, cda, cma, cmq) = (0.393, 0.050, 4.40, 0.35, -0.68, -9.95);
    let (t, tv, at, xt, zt) = (1500.0, -12.0, 0.05f64, 0.3, -0.4);
    let k = rho * s * c / (2.0 * m);
    let km = rho * s * c.powi(3) / (8.0 * iyy);
    let rel = |a: f64, b: f64| ((a - b) / b).abs();
    assert!(rel(d.rx, k * (-cd + at.cos() / (rho * s * v) * tv)) < 1e-8);
    assert!(rel(d.rz, k * (-cl - at.sin() / (rho * v * s) * tv)) < 1e-8);
    let rm = rho * s * c.powi(3) / (4.0 * iyy)
        * (-t / (0.5 * rho * v * v * s) + tv / (rho * v * s))
        * (zt * at.cos() + xt * at.sin())
        / c;
    assert!(rel(d.rm, rm) < 1e-8);
    assert!(rel(d.rg, g * c / (2.0 * v * v)) < 1e-8);
    assert!(rel(d.rx_alpha, k / 2.0 * (cl - cda)) < 1e-8);
    assert!(rel(d.rz_alpha, k / 2.0 * (-cla - cd)) < 1e-8);
    assert!(rel(d.rm_alpha, km * cma) < 1e-8);
    assert!(rel(d.rm_q, km * cmq) < 1e-8);
}

fn with_cm_alpha(cm_alpha: f64) -> Model {
    let mut case = Case::mechanics_of_flight();
    case.aero.cm_alpha = cm_alpha;
    case.model().unwrap()
}

/// As C_M,alpha -> -infinity: R_s -> 1, R_d -> 0, R_p -> 0 (Eqs. 35-37), and Eq. (38) -> Eq. (11).
#[test]
fn infinite_pitch_stability_limit() {
    let mut previous_gap = f64::INFINITY;
    for cm_alpha in [-0.68, -10.0, -1e3, -1e5, -1e7] {
        let model = with_cm_alpha(cm_alpha);
        let r = PhugoidRatios::new(&model.derivatives).unwrap();
        let eq38 = estimate(Method::PhillipsLevel, &model)
            .unwrap()
            .roots
            .dominant();
        let eq11 = estimate(Method::Classic, &model).unwrap().roots.dominant();
        let gap = (eq38 - eq11).norm() / eq11.norm();
        assert!(
            gap < previous_gap,
            "Eq. (38) does not approach Eq. (11) at Cm_alpha = {cm_alpha}"
        );
        previous_gap = gap;
        if cm_alpha <= -1e5 {
            // The departures are O(1/|C_M,alpha|).
            let scale = 100.0 / cm_alpha.abs();
            assert!((r.stability - 1.0).abs() < scale, "Rs = {}", r.stability);
            assert!(r.pitch_damping.abs() < scale, "Rd = {}", r.pitch_damping);
            assert!(
                r.phase_divergence.abs() < scale,
                "Rp = {}",
                r.phase_divergence
            );
        }
    }
    assert!(previous_gap < 1e-6);
}

/// As C_M,alpha -> 0 (neutral stability) R_s -> 0 and the frequency of Eq. (39) vanishes; on the way the
/// exact phugoid stops oscillating, which is a result, not an error.
#[test]
fn vanishing_pitch_stability() {
    let small = with_cm_alpha(-1e-6);
    let r = PhugoidRatios::new(&small.derivatives).unwrap();
    assert!(r.stability.abs() < 1e-4);
    let scales = small.scales.unwrap();
    let w = damping::natural_frequency_per_second(&small.derivatives, &scales).unwrap();
    assert!(w.value() < 1e-2 * std::f64::consts::SQRT_2 * 9.80665 / 54.864);
    let analysis = Analysis::new(&small).unwrap();
    assert!(!analysis.exact.phugoid.roots.is_oscillatory());
}

/// Eq. (39) against its dimensional form written out: sqrt(2) g/V0 sqrt(mu C_M,a / (mu C_M,a - C_z,a C_M,q)).
#[test]
fn eq39_natural_frequency() {
    let case = Case::mechanics_of_flight();
    let model = case.model().unwrap();
    let w =
        damping::natural_frequency_per_second(&model.derivatives, &model.scales.unwrap()).unwrap();
    let a = &case.airplane;
    let mu = 4.0 * a.mass.value()
        / (case.condition.density.value() * a.wing_area.value() * a.chord.value());
    let cz_alpha = -case.aero.cl_alpha - case.aero.cd;
    let g = case.condition.gravity.value();
    let v0 = case.condition.airspeed.value();
    let rs = mu * case.aero.cm_alpha / (mu * case.aero.cm_alpha - cz_alpha * case.aero.cm_q);
    let expected = std::f64::consts::SQRT_2 * g / v0 * rs.sqrt();
    assert!(((w.value() - expected) / expected).abs() < 1e-12);
}

/// The damping split of Eqs. (40), (42), (47) adds up to -Re of Eq. (38), in 1/s.
#[test]
fn damping_split_adds_up_to_eq38() {
    let model = Case::mechanics_of_flight().model().unwrap();
    let analysis = Analysis::new(&model).unwrap();
    let split = analysis.damping_per_second().unwrap();
    let eq38 = estimate(Method::PhillipsLevel, &model)
        .unwrap()
        .roots
        .dominant();
    let scales = model.scales.unwrap();
    let expected = -eq38.re * scales.rate_factor();
    assert!(((split.total().value() - expected) / expected).abs() < 1e-12);
    // Eq. (40): (g / V0) C_D/C_L.
    let g_over_v = 9.80665 / model.scales.unwrap().airspeed.value();
    assert!((split.drag.value() - g_over_v * 0.050 / 0.393).abs() < 1e-12);
    // Drag damping dominates and phase damping is negative for a stable airplane (Discussion).
    assert!(split.drag.value() > split.pitch.value().abs());
    assert!(split.phase.value() < 0.0);
}

/// Eqs. (41), (44)-(47) in their drag-polar forms equal the derivative-based split for a trimmed airplane.
#[test]
fn drag_polar_forms_equal_the_derivative_split() {
    let base = Case::mechanics_of_flight();
    let polar = DragPolar {
        cd0: 0.023,
        oswald: 0.8,
        aspect_ratio: 33.0 * 33.0 / 185.0,
    };
    for v in [35.0, 54.864, 90.0] {
        let spec = DimensionalSpec {
            airspeed: units::MetersPerSecond(v),
            lift_drag: LiftDrag::Polar { polar, cl: None },
            ..DimensionalSpec::from_case(&base)
        };
        let case = spec.case().unwrap();
        let model = case.model().unwrap();
        let r = PhugoidRatios::new(&model.derivatives).unwrap();
        let split = DampingSplit::level(&model.derivatives, &r, model.cd_over_cl.unwrap())
            .per_second(&model.scales.unwrap());
        let polar_split = damping::drag_polar_split(
            &case.airplane,
            &case.condition,
            &polar,
            case.aero.cl_alpha,
            case.aero.cm_alpha,
            case.aero.cm_q,
        );
        for (a, b) in [
            (split.drag, polar_split.drag),
            (split.pitch, polar_split.pitch),
            (split.phase, polar_split.phase),
        ] {
            assert!(
                ((a.value() - b.value()) / b.value()).abs() < 1e-10,
                "{a:?} vs {b:?} at {v} m/s"
            );
        }
    }
}

/// Eq. (43) reduces to C_L - C_D,alpha at zero angle, and with C_D,alpha of Eq. (44) to Eq. (45).
#[test]
fn eqs_43_to_45() {
    let polar = DragPolar {
        cd0: 0.02,
        oswald: 0.75,
        aspect_ratio: 7.5,
    };
    let (cl, cl_alpha) = (0.6, 5.1);
    let cd = polar.cd(cl);
    let cd_alpha = polar.cd_alpha(cl, cl_alpha);
    let pi = std::f64::consts::PI;
    assert!((cd_alpha - 2.0 * cl_alpha * cl / (pi * 0.75 * 7.5)).abs() < 1e-15);
    let at_zero = damping::cx_alpha(cl, cd, cl_alpha, cd_alpha, 0.0);
    assert!((at_zero - (cl - cd_alpha)).abs() < 1e-15);
    assert!((damping::cx_alpha_polar(cl, cl_alpha, &polar) - at_zero).abs() < 1e-14);
    // At 5 degrees the neglected terms are C_L,alpha sin(alpha) ~ 0.44: Eq. (43) is small-angle only.
    let alpha = 5f64.to_radians();
    let expected =
        cl * alpha.cos() + cl_alpha * alpha.sin() + cd * alpha.sin() - cd_alpha * alpha.cos();
    assert!((damping::cx_alpha(cl, cd, cl_alpha, cd_alpha, alpha) - expected).abs() < 1e-15);
}
