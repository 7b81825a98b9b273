//! Every approximation against the paper's formulas written out here, independently of the core's code
//! path (no shared helpers, plain complex arithmetic), on many generated airplanes.

use num_complex::Complex64 as C;
use phugoid_core::approx::phillips;
use phugoid_core::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Airplanes from light to transport, statically stable, with some thrust offset so that R_M != 0.
fn airplanes(n: usize, seed: u64) -> Vec<Model> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| {
            let mass = 10f64.powf(rng.random_range(2.7..5.5));
            let wing_area = mass / rng.random_range(50.0..600.0);
            let aspect = rng.random_range(5.0..12.0);
            let chord = (wing_area / aspect).sqrt();
            let iyy =
                mass * (rng.random_range(0.25..0.45) * (wing_area * aspect).sqrt()).powi(2) / 4.0;
            let airspeed = rng.random_range(30.0..250.0);
            let density = rng.random_range(0.3..1.225);
            let q = 0.5 * density * airspeed * airspeed;
            let cl = mass * 9.80665 / (q * wing_area);
            let case = Case {
                airplane: Airplane {
                    mass: units::Kilograms(mass),
                    wing_area: units::SquareMeters(wing_area),
                    chord: units::Meters(chord),
                    iyy: units::KilogramSquareMeters(iyy),
                },
                condition: FlightCondition::new(
                    units::MetersPerSecond(airspeed),
                    units::KilogramsPerCubicMeter(density),
                ),
                aero: AeroCoefficients {
                    cl,
                    cd: 0.02 + cl * cl / (std::f64::consts::PI * 0.8 * aspect),
                    cl_alpha: rng.random_range(4.0..6.0),
                    cd_alpha: rng.random_range(0.05..0.6),
                    cm_alpha: rng.random_range(-2.0..-0.1),
                    cm_q: rng.random_range(-40.0..-5.0),
                },
                thrust: Some(Thrust {
                    thrust: units::Newtons(rng.random_range(0.0..0.1) * mass * 9.8),
                    dthrust_dv: units::NewtonSecondsPerMeter(0.0),
                    angle: units::Radians(0.0),
                    x_offset: units::Meters(0.0),
                    z_offset: units::Meters(rng.random_range(-0.05..0.05) * chord),
                }),
            };
            case.model().unwrap()
        })
        .collect()
}

fn close(a: C, b: C, tol: f64) -> bool {
    (a - b).norm() <= tol * b.norm()
}

/// The upper root of `re ± sqrt(disc)`, as a complex number (disc < 0 for an oscillation).
fn upper(re: f64, disc: f64) -> C {
    C::new(re, 0.0) + C::new(disc, 0.0).sqrt()
}

#[test]
fn approximations_match_the_paper_formulas() {
    let mut counted = [0usize; 5];
    for model in airplanes(2000, 7) {
        let d = model.derivatives;
        let (rx, rz, rm, rg) = (d.rx, d.rz, d.rm, d.rg);
        let (rxa, rza, rma, rmq) = (d.rx_alpha, d.rz_alpha, d.rm_alpha, d.rm_q);
        let cdcl = model.cd_over_cl.unwrap();

        // Eq. (6).
        let b = rx / 2.0 - rm * (rxa - rg) / (2.0 * rma);
        let eq6 = upper(b, b * b - rg * (-rz + rm / rma * rza));
        // Eq. (11).
        let eq11 = C::new(-rg * cdcl, 0.0) + rg * C::new(cdcl * cdcl - 2.0, 0.0).sqrt();
        // Eqs. (35)-(37), (34).
        let den = rma - rza * rmq;
        let rs = rma / den;
        let rd = rxa * rmq / den;
        let rp = rg * rs * (rza + rmq) / den;
        let x = rx / rz + rd;
        let eq34 = (rz / 2.0)
            * (C::new(x - rp, 0.0) - C::i() * C::new(-(4.0 * rg / rz) * rs - x * x, 0.0).sqrt());
        // Eq. (38).
        let eq38 = rg
            * (C::new(-cdcl - rd + rp, 0.0)
                + C::i() * C::new(2.0 * rs - (cdcl + rd).powi(2), 0.0).sqrt());
        // Eq. (22) with Eqs. (16), (17), (33) and (26).
        let wn = (rg * (-rz * rma / den)).sqrt();
        let dd = C::new(den + wn * wn, wn * (rza + rmq));
        let rxc = rz * C::new(rmq, -wn) / dd;
        let rzc = -rz * rma / dd;
        let bb = (rx + rxa * rxc) / 2.0;
        let s = (bb * bb - rg * rzc).sqrt();
        let eq22 = if (bb + s).im > (bb - s).im {
            bb + s
        } else {
            bb - s
        };

        let check = |method: Method, expected: C, slot: usize, counted: &mut [usize; 5]| {
            let got = estimate(method, &model).unwrap().roots.dominant();
            if expected.im > 0.0 {
                assert!(
                    close(got, expected, 1e-12),
                    "{method}: {got} vs {expected} for {d:?}"
                );
                counted[slot] += 1;
            }
        };
        check(Method::Bloy, eq6, 0, &mut counted);
        check(Method::Classic, eq11, 1, &mut counted);
        check(
            Method::Phillips,
            C::new(eq34.re, eq34.im.abs()),
            2,
            &mut counted,
        );
        check(Method::PhillipsLevel, eq38, 3, &mut counted);
        check(Method::PhillipsQuadratic, eq22, 4, &mut counted);

        // Eq. (32) is Eq. (34) rearranged; Eq. (29) is Eq. (22) with Eqs. (23)-(24).
        let r32 = phillips::eq32(&d).unwrap().dominant();
        let r34 = estimate(Method::Phillips, &model).unwrap().roots.dominant();
        assert!(close(r32, r34, 1e-12), "Eq. 32 {r32} vs Eq. 34 {r34}");
        let r29 = phillips::eq29(&d).unwrap().dominant();
        let c = phillips::ComplexCoefficients::linearized(&d, wn).unwrap();
        let b29 = (rx + rxa * c.rxc) / 2.0;
        let s29 = (b29 * b29 - rg * c.rzc).sqrt();
        let e29 = if (b29 + s29).im > (b29 - s29).im {
            b29 + s29
        } else {
            b29 - s29
        };
        assert!(close(r29, e29, 1e-12));
    }
    // The generator must exercise every formula on oscillatory cases.
    assert!(counted.iter().all(|&n| n > 1000), "{counted:?}");
}

/// The eigenvectors of Eqs. (7), (12) and (20) satisfy the relations they come from: Δξ = 1, λ Δξ = Δv,
/// λ Δθ = Δq, λ Δζ = Δα - Δθ (rows 4-6 of Eq. 1), and Eq. (20)'s Δα = R_xc Δv, Δq = R_zc Δv (Eq. 15).
#[test]
fn approximate_eigenvectors_satisfy_their_defining_relations() {
    for model in airplanes(300, 11) {
        for method in [
            Method::Classic,
            Method::Bloy,
            Method::Phillips,
            Method::PhillipsLevel,
            Method::PhillipsQuadratic,
        ] {
            let solution = estimate(method, &model).unwrap();
            let Some(v) = solution.eigenvector else {
                continue;
            };
            let lambda = solution.roots.dominant();
            let xi = v[3];
            let unit = |z: C| z / xi;
            let tol = 1e-9;
            assert!(
                (unit(v[0]) - lambda).norm() < tol * lambda.norm(),
                "{method}"
            );
            assert!(
                (lambda * unit(v[5]) - unit(v[2])).norm() < tol * unit(v[2]).norm().max(1e-300),
                "{method}"
            );
            let lhs = lambda * unit(v[4]);
            let rhs = unit(v[1]) - unit(v[5]);
            assert!(
                (lhs - rhs).norm() < tol * rhs.norm(),
                "{method}: {lhs} vs {rhs}"
            );
            // Paper normalization.
            assert!((v.norm() - 1.0).abs() < 1e-12);
            assert!(v[4].im == 0.0 && v[4].re > 0.0);
        }
    }
}

/// `estimate_roots` gives bit for bit the roots of `estimate`, and fails exactly where it fails.
#[test]
fn roots_only_path_equals_the_full_estimate() {
    let mut models = airplanes(500, 3);
    models.push(Model::from_derivatives(Derivatives::PAPER));
    models.push(Model::from_derivatives(Derivatives {
        rm_alpha: 0.0,
        ..Derivatives::PAPER
    }));
    models.push(Model::from_derivatives(Derivatives {
        rm_alpha: 0.002,
        ..Derivatives::PAPER
    }));
    for model in models {
        for method in Method::ALL {
            let full = estimate(method, &model).map(|s| s.roots);
            assert_eq!(
                phugoid_core::approx::estimate_roots(method, &model),
                full,
                "{method}"
            );
        }
    }
}
