//! Every number printed in the paper's Results section, recomputed.
//!
//! "To the printed digits" means the computed value rounds to the printed one: `|computed - printed| <= 5e-7`
//! for the six-decimal eigenvalues and eigenvector components. Eigenvectors are normalized as the paper prints
//! them (unit 2-norm, Δζ real and positive) and are those of the upper-half-plane eigenvalue (the upper signs).

use ::approx::assert_abs_diff_eq;
use phugoid_core::approx::{bloy, phillips};
use phugoid_core::*;

/// Half a unit in the sixth decimal: the rounding interval of every printed eigen-quantity.
const PRINTED: f64 = 5e-7;

type Printed = [(f64, f64); 6];

/// The exact solution as printed: `0.002081 ± 0.000370i`, `-0.000115 ∓ 0.000025i`, ...
const EXACT_VECTOR: Printed = [
    (0.002081, 0.000370),
    (-0.000115, -0.000025),
    (0.000008, 0.000001),
    (0.062661, -0.646781),
    (0.760090, 0.0),
    (0.000081, -0.002489),
];
const EXACT_EIGENVALUE: (f64, f64) = (-0.000258, 0.003242);

/// The approximate solution of Eqs. (20) and (38) as printed.
const PHILLIPS_VECTOR: Printed = [
    (0.002077, 0.000370),
    (-0.000115, -0.000025),
    (0.000008, 0.000001),
    (0.062894, -0.647399),
    (0.759545, 0.0),
    (0.000081, -0.002481),
];
const PHILLIPS_EIGENVALUE: (f64, f64) = (-0.000257, 0.003233);

/// The solution printed as "obtained from Eqs. (6) and (7)".
const THIRD_VECTOR: Printed = [
    (0.002233, 0.000407),
    (0.0, 0.0),
    (0.000012, 0.000002),
    (0.051940, -0.575005),
    (0.816490, 0.0),
    (0.000289, -0.003197),
];
const THIRD_EIGENVALUE: (f64, f64) = (-0.000354, 0.003916);

fn paper() -> Model {
    Model::paper()
}

fn assert_eigenvalue(lambda: Complex64, printed: (f64, f64)) {
    assert_abs_diff_eq!(lambda.re, printed.0, epsilon = PRINTED);
    assert_abs_diff_eq!(lambda.im, printed.1, epsilon = PRINTED);
}

/// Components that do not round to the printed value, as `(index, re-or-im, computed - printed)`.
fn mismatches(v: &Eigenvector, printed: &Printed) -> Vec<(usize, &'static str, f64)> {
    let mut out = Vec::new();
    for (i, (re, im)) in printed.iter().enumerate() {
        let d_re = v[i].re - re;
        let d_im = v[i].im - im;
        if d_re.abs() > PRINTED {
            out.push((i, "re", d_re));
        }
        if d_im.abs() > PRINTED {
            out.push((i, "im", d_im));
        }
    }
    out
}

fn assert_vector(v: &Eigenvector, printed: &Printed) {
    let bad = mismatches(v, printed);
    assert!(
        bad.is_empty(),
        "components off the printed digits: {bad:?}\nvector: {v:?}"
    );
}

#[test]
fn exact_eigenvalue_to_every_printed_digit() {
    let exact = exact::solve(&paper().derivatives).unwrap();
    assert_eigenvalue(exact.phugoid.roots.dominant(), EXACT_EIGENVALUE);
    // The short period is the other pair; the paper does not print it, but it must be well separated.
    assert!(
        exact.short_period.roots.undamped_frequency()
            > 10.0 * exact.phugoid.roots.undamped_frequency()
    );
}

/// From the rounded derivatives the exact eigenvector reproduces every printed digit but two: Re(Δξ) comes out
/// 0.062695 against the printed 0.062661 (34 units of the last digit) and Δζ 0.760087 against 0.760090
/// (3 units). Δξ = Δv/λ and Δζ are the components most sensitive to the inputs: they carry the division by the
/// small phugoid eigenvalue. The paper computed from unrounded derivatives; the next test shows inputs inside
/// the printed rounding that give back every digit.
#[test]
fn exact_eigenvector_from_rounded_inputs_misses_two_digits_by_the_input_rounding() {
    let exact = exact::solve(&paper().derivatives).unwrap();
    let v = exact.phugoid.eigenvector.unwrap();
    let bad = mismatches(&v, &EXACT_VECTOR);
    let indices: Vec<(usize, &str)> = bad.iter().map(|(i, part, _)| (*i, *part)).collect();
    assert_eq!(indices, vec![(3, "re"), (4, "re")], "{bad:?}");
    assert!(
        (3.3e-5..3.5e-5).contains(&bad[0].2),
        "Re(xi) - printed = {}",
        bad[0].2
    );
    assert!(
        (-3.5e-6..-2.5e-6).contains(&bad[1].2),
        "zeta - printed = {}",
        bad[1].2
    );
}

/// Derivatives inside the printed rounding (every one within half a unit of its last printed digit) for which
/// the exact solution reproduces every printed digit of the eigenvalue and of the eigenvector. Found by a random
/// search over the rounding box with `numpy.linalg.eig`; every component here is at least 0.19 units of the
/// sixth decimal from a rounding boundary, so the check does not depend on solver rounding.
#[test]
fn exact_solution_from_inputs_within_the_printed_rounding_reproduces_every_digit() {
    let within = Derivatives {
        rx: -0.000709611,
        rz: -0.005560479,
        rm: 0.0,
        rg: 0.002780216,
        rx_alpha: 0.000301997,
        rz_alpha: -0.031508692,
        rm_alpha: -0.002199699,
        rm_q: -0.032115843,
    };
    for (x, printed) in within.to_array().iter().zip(Derivatives::PAPER.to_array()) {
        assert!(
            (x - printed).abs() <= 5e-6,
            "{x} is not within the rounding of {printed}"
        );
    }
    let exact = exact::solve(&within).unwrap();
    assert_eigenvalue(exact.phugoid.roots.dominant(), EXACT_EIGENVALUE);
    assert_vector(&exact.phugoid.eigenvector.unwrap(), &EXACT_VECTOR);
}

/// Eq. (38) with C_D/C_L = 0.050/0.393 and the eigenvector of Eq. (20): every printed digit. The printed vector
/// uses the first-order coefficients of Eqs. (23)-(24) (with Eqs. 25-28) at the natural frequency of Eq. (33),
/// not the exact-in-w_n coefficients of Eqs. (16)-(17): see the next test.
#[test]
fn phillips_level_eq38_with_eq20_to_every_printed_digit() {
    let solution = estimate(Method::PhillipsLevel, &paper()).unwrap();
    let lambda = solution.roots.oscillatory().unwrap().value();
    assert_eigenvalue(lambda, PHILLIPS_EIGENVALUE);
    assert_vector(&solution.eigenvector.unwrap(), &PHILLIPS_VECTOR);
}

/// With the coefficients of Eqs. (16)-(17) instead, Eq. (20) at the same eigenvalue gives Re(Δv) = 0.002078
/// (printed 0.002077), Im(Δξ) off by 3.4e-4 and Δζ by 2.9e-4: the paper's printed vector is not that form.
#[test]
fn printed_phillips_vector_is_not_the_eq16_17_form() {
    let d = Derivatives::PAPER;
    let lambda = estimate(Method::PhillipsLevel, &paper())
        .unwrap()
        .roots
        .dominant();
    let wn = phillips::natural_frequency(&d).unwrap();
    let exact_coefficients = phillips::ComplexCoefficients::exact(&d, wn);
    let v = phillips::eigenvector(lambda, &exact_coefficients).unwrap();
    let bad = mismatches(&v, &PHILLIPS_VECTOR);
    let off = |index: usize, part: &str| {
        bad.iter()
            .find(|(i, p, _)| *i == index && *p == part)
            .map_or(0.0, |(_, _, diff)| *diff)
    };
    assert!((1.0e-6..1.5e-6).contains(&off(0, "re")), "{bad:?}");
    assert!((-3.5e-4..-3.3e-4).contains(&off(3, "im")), "{bad:?}");
    assert!((-2.95e-4..-2.8e-4).contains(&off(4, "re")), "{bad:?}");
    let linear = phillips::ComplexCoefficients::linearized(&d, wn).unwrap();
    assert_vector(
        &phillips::eigenvector(lambda, &linear).unwrap(),
        &PHILLIPS_VECTOR,
    );
}

/// Eq. (34) from the printed derivatives needs no C_D/C_L: it uses R_x/R_z = 0.1277 where Eq. (38) uses
/// C_D/C_L = 0.1272 (R_x = -0.00071 is rounded; -2 R_g C_D/C_L = -0.000707). The real part moves by 1.3e-6,
/// so Eq. (34) prints -0.000258 where the paper's Eq. (38) prints -0.000257; the imaginary parts agree.
#[test]
fn phillips_eq34_differs_from_eq38_only_through_rx_over_rz() {
    let eq34 = estimate(Method::Phillips, &paper())
        .unwrap()
        .roots
        .dominant();
    let eq38 = estimate(Method::PhillipsLevel, &paper())
        .unwrap()
        .roots
        .dominant();
    assert_abs_diff_eq!(eq34.im, PHILLIPS_EIGENVALUE.1, epsilon = PRINTED);
    let d = Derivatives::PAPER;
    // Independent: the difference of the two real parts is R_g (Rx/Rz - CD/CL), from Eqs. (34) and (38) with
    // R_z = -2 R_g (true of the printed derivatives to the last digit).
    assert_abs_diff_eq!(d.rz, -2.0 * d.rg, epsilon = 1e-12);
    let expected = -d.rg * (d.rx / d.rz - 0.050 / 0.393);
    assert_abs_diff_eq!(eq34.re - eq38.re, expected, epsilon = 1e-15);
    assert_abs_diff_eq!(eq34.re, -0.000258, epsilon = PRINTED);
}

/// The third printed solution is labelled Eqs. (6)-(7). Evaluated as Eqs. (6)-(7) from the printed derivatives
/// it gives -0.000355 ± 0.003915i: R_x/2 = -0.000355 exactly, with R_x = -0.00071 rounded. The printed
/// -0.000354 ± 0.003916i and every digit of the printed vector come from the same equations after
/// Eqs. (8)-(10), i.e. Eqs. (11)-(12) with C_D/C_L = 0.050/0.393 and R_g = 0.00278: that is the evaluation
/// the paper printed.
#[test]
fn third_solution_is_eqs_11_12_with_printed_cd_over_cl() {
    let model = paper();
    let classic = estimate(Method::Classic, &model).unwrap();
    assert_eigenvalue(classic.roots.dominant(), THIRD_EIGENVALUE);
    assert_vector(&classic.eigenvector.unwrap(), &THIRD_VECTOR);

    let bloy = estimate(Method::Bloy, &model).unwrap();
    let b = bloy.roots.dominant();
    assert_abs_diff_eq!(b.re, -0.000355, epsilon = PRINTED);
    assert_abs_diff_eq!(b.im, 0.003915, epsilon = PRINTED);
    // Bloy's vector differs from the printed one beyond rounding: Eq. (7) carries R_z and R_x, not 2 R_g C_D/C_L.
    assert!(!mismatches(&bloy.eigenvector.unwrap(), &THIRD_VECTOR).is_empty());

    // Eqs. (6)-(7) with Eqs. (8)-(10) substituted (R_z = -2 R_g, R_x = -2 R_g C_D/C_L, R_M = 0) give Eq. (11).
    let d = Derivatives::PAPER;
    let substituted = Derivatives {
        rx: -2.0 * d.rg * 0.050 / 0.393,
        rz: -2.0 * d.rg,
        rm: 0.0,
        ..d
    };
    let reduced = bloy::bloy(&substituted).unwrap();
    assert_abs_diff_eq!(
        reduced.roots.dominant().re,
        classic.roots.dominant().re,
        epsilon = 1e-15
    );
    assert_abs_diff_eq!(
        reduced.roots.dominant().im,
        classic.roots.dominant().im,
        epsilon = 1e-15
    );
    let (v1, v2) = (reduced.eigenvector.unwrap(), classic.eigenvector.unwrap());
    assert!((v1 - v2).norm() < 1e-12);
}

/// The printed Results use the printed scales; the dimensional eigenvalue follows from Eq. (3).
#[test]
fn dimensional_forms_follow_eq3() {
    let model = paper();
    let analysis = Analysis::new(&model).unwrap();
    let c = analysis.characteristics(&analysis.exact.phugoid).unwrap();
    let lambda = analysis.exact.phugoid.roots.dominant();
    let factor = 2.0 * 54.864 / 1.709;
    assert_abs_diff_eq!(c.eigenvalue.value().re, lambda.re * factor, epsilon = 1e-15);
    assert_abs_diff_eq!(
        c.period.unwrap().value(),
        2.0 * std::f64::consts::PI / (lambda.im * factor),
        epsilon = 1e-9
    );
    let ratio = -lambda.re / lambda.norm();
    assert_abs_diff_eq!(c.damping_ratio.unwrap(), ratio, epsilon = 1e-12);
    match c.amplitude_time.unwrap() {
        AmplitudeTime::Half(t) => assert_abs_diff_eq!(
            t.value(),
            std::f64::consts::LN_2 / (-lambda.re * factor),
            epsilon = 1e-9
        ),
        AmplitudeTime::Double(_) => panic!("the paper's phugoid is convergent"),
    }
    assert!(c.oscillatory && !c.divergent);
    // Period of about 30 s, as for any light airplane at 180 ft/s.
    assert!((29.0..31.0).contains(&c.period.unwrap().value()));
}
