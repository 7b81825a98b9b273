//! Exact eigenvalue sensitivities against central finite differences of the exact solve, on generated
//! airplanes (every input of dimensional cases with given drag, with a polar and trim, at an altitude, with
//! thrust; derivative cases), on generated full-model airplanes (every full-model term nonzero, climbs and
//! descents to 15 deg), on the `[dimensional_derivatives]` airplanes of `aircraft/`, and the double-root
//! report where the phugoid turns real.

use phugoid_core::case::Thrust;
use phugoid_core::longitudinal::{DimensionalDerivatives, ExtraCoefficients, FullDerivatives};
use phugoid_core::sensitivity::{sensitivities, Sensitivity, DOUBLE_ROOT_TOLERANCE};
use phugoid_core::units::{Meters, NewtonSecondsPerMeter, Newtons, Radians};
use phugoid_core::{
    exact, longitudinal, Air, Case, CaseSpec, Complex64, DimensionalSpec, DragPolar, LiftDrag,
    Model, Roots,
};

/// A small deterministic generator (no dependency): uniform in [0, 1).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn around(&mut self, x: f64, spread: f64) -> f64 {
        x * (1.0 + spread * (2.0 * self.next() - 1.0))
    }
}

fn set(spec: &mut CaseSpec, key: &str, v: f64) {
    match spec {
        CaseSpec::Derivatives(m) => {
            let mut a = m.derivatives.to_array();
            let extra = FullDerivatives::EXTRA_NAMES.iter().position(|n| *n == key);
            match phugoid_core::Derivatives::NAMES
                .iter()
                .position(|n| *n == key)
            {
                Some(i) => a[i] = v,
                None if extra.is_some() => m.extras[extra.unwrap()] = v,
                None if key == "cd_over_cl" => m.cd_over_cl = Some(v),
                None => {
                    let s = m.scales.as_mut().unwrap();
                    match key {
                        "airspeed" => s.airspeed.0 = v,
                        "chord" => s.chord.0 = v,
                        _ => panic!("{key}"),
                    }
                }
            }
            m.derivatives = phugoid_core::Derivatives::from_array(a);
        }
        CaseSpec::DimensionalDerivatives(t) => {
            let field = match key {
                "x_u" => &mut t.x_u,
                "x_w" => &mut t.x_w,
                "x_q" => &mut t.x_q,
                "z_u" => &mut t.z_u,
                "z_w" => &mut t.z_w,
                "z_wdot" => &mut t.z_wdot,
                "z_q" => &mut t.z_q,
                "m_u" => &mut t.m_u,
                "m_w" => &mut t.m_w,
                "m_wdot" => &mut t.m_wdot,
                "m_q" => &mut t.m_q,
                "airspeed" => &mut t.airspeed.0,
                "chord" => &mut t.chord.0,
                "gravity" => &mut t.gravity.0,
                "climb_angle" => &mut t.climb_angle.0,
                _ => panic!("{key}"),
            };
            *field = v;
        }
        CaseSpec::Dimensional(d) => {
            let t = d.thrust.as_mut();
            match key {
                "mass" => d.airplane.mass.0 = v,
                "wing_area" => d.airplane.wing_area.0 = v,
                "chord" => d.airplane.chord.0 = v,
                "iyy" => d.airplane.iyy.0 = v,
                "airspeed" => d.airspeed.0 = v,
                "density" => d.air = Air::Density(phugoid_core::units::KilogramsPerCubicMeter(v)),
                "altitude" => d.air = Air::Altitude(Meters(v)),
                "gravity" => d.gravity.0 = v,
                "cl_alpha" => d.cl_alpha = v,
                "cm_alpha" => d.cm_alpha = v,
                "cm_q" => d.cm_q = v,
                "thrust" => t.unwrap().thrust.0 = v,
                "dthrust_dv" => t.unwrap().dthrust_dv.0 = v,
                "angle" => t.unwrap().angle.0 = v,
                "x_offset" => t.unwrap().x_offset.0 = v,
                "z_offset" => t.unwrap().z_offset.0 = v,
                "cl_q" => d.extra.cl_q = v,
                "cd_q" => d.extra.cd_q = v,
                "cl_alpha_dot" => d.extra.cl_alpha_dot = v,
                "cm_alpha_dot" => d.extra.cm_alpha_dot = v,
                "cl_u" => d.extra.cl_u = v,
                "cd_u" => d.extra.cd_u = v,
                "cm_u" => d.extra.cm_u = v,
                "climb_angle" => d.extra.climb_angle.0 = v,
                _ => match &mut d.lift_drag {
                    LiftDrag::Given { cl, cd, cd_alpha } => match key {
                        "cl" => *cl = v,
                        "cd" => *cd = v,
                        "cd_alpha" => *cd_alpha = v,
                        _ => panic!("{key}"),
                    },
                    LiftDrag::Polar { polar, cl } => match key {
                        "cl" => *cl = Some(v),
                        "cd0" => polar.cd0 = v,
                        "oswald" => polar.oswald = v,
                        "aspect_ratio" => polar.aspect_ratio = v,
                        _ => panic!("{key}"),
                    },
                },
            }
        }
    }
}

/// The governing roots of both modes (upper half-plane), per unit tau and in 1/s, and the damping ratios.
fn solve(spec: &CaseSpec) -> [(Complex64, Complex64, f64); 2] {
    let model = spec.model().unwrap();
    let s = longitudinal::exact::roots(&model.full()).unwrap();
    let f = model.scales.map_or(1.0, |s| s.rate_factor());
    [s.phugoid, s.short_period].map(|r| {
        let Roots::Oscillatory(l) = r else {
            panic!("the generated airplanes are oscillatory")
        };
        let l = Complex64::new(l.0.re, l.0.im.abs());
        (l, l * f, -l.re / l.norm())
    })
}

fn check(spec: &CaseSpec, what: &str) -> usize {
    let s = sensitivities(spec).unwrap();
    let base = solve(spec);
    let mut checked = 0;
    for (k, mode) in [&s.phugoid, &s.short_period].into_iter().enumerate() {
        assert!(mode.double_root_distance > 1e-2, "{what}");
        for (key, sens) in &mode.inputs {
            let Sensitivity::Bounded(d) = sens else {
                panic!("{what} {key}: unbounded")
            };
            let p = d.value;
            let h = if p == 0.0 { 1e-6 } else { 1e-5 * p.abs() };
            // Central differences at h and h/2, Richardson-extrapolated (error O(h^4)).
            let central = |h: f64| {
                let (mut up, mut down) = (*spec, *spec);
                set(&mut up, key, p + h);
                set(&mut down, key, p - h);
                let (a, b) = (solve(&up)[k], solve(&down)[k]);
                (
                    (a.0 - b.0) / (2.0 * h),
                    (a.1 - b.1) / (2.0 * h),
                    (a.2 - b.2) / (2.0 * h),
                )
            };
            let (c1, c2) = (central(h), central(0.5 * h));
            let fd_tau = (c2.0 * 4.0 - c1.0) / 3.0;
            let fd_s = (c2.1 * 4.0 - c1.1) / 3.0;
            let fd_zeta = (4.0 * c2.2 - c1.2) / 3.0;
            // Relative 1e-6, plus what rounding in the solve allows for a derivative that is itself tiny
            // (eigenvalue accurate to about 1e-13 |lambda|, divided by 2h).
            let lam = base[k].0.norm();
            let tol = |exact: f64, scale: f64| 1e-6 * exact.abs() + 1e-12 * scale / h;
            let e = d.eigenvalue;
            assert!(
                (e - fd_tau).norm() <= tol(e.norm(), lam),
                "{what} mode {k} {key}: exact {e} fd {fd_tau}"
            );
            let es = d.eigenvalue_per_s.unwrap();
            assert!(
                (es - fd_s).norm() <= tol(es.norm(), base[k].1.norm()),
                "{what} mode {k} {key} per s: exact {es} fd {fd_s}"
            );
            let dz = d.damping_ratio.unwrap();
            assert!(
                (dz - fd_zeta).abs() <= tol(dz, base[k].2.abs().max(1e-3)),
                "{what} mode {k} {key} zeta: exact {dz} fd {fd_zeta}"
            );
            checked += 1;
        }
    }
    checked
}

#[test]
fn dimensional_sensitivities_match_central_differences() {
    let mut rng = Lcg(7);
    let mut total = 0;
    for i in 0..6 {
        let mut c = Case::mechanics_of_flight();
        c.airplane.mass.0 = rng.around(c.airplane.mass.0, 0.3);
        c.airplane.iyy.0 = rng.around(c.airplane.iyy.0, 0.3);
        c.condition.airspeed.0 = rng.around(c.condition.airspeed.0, 0.3);
        c.aero.cm_alpha = rng.around(c.aero.cm_alpha, 0.5);
        c.aero.cm_q = rng.around(c.aero.cm_q, 0.5);
        c.aero.cd = rng.around(c.aero.cd, 0.3);
        c.aero.cl_alpha = rng.around(c.aero.cl_alpha, 0.2);
        if i % 2 == 1 {
            c.thrust = Some(Thrust {
                thrust: Newtons(rng.around(1500.0, 0.3)),
                dthrust_dv: NewtonSecondsPerMeter(-rng.around(25.0, 0.5)),
                angle: Radians(rng.around(0.05, 0.5)),
                x_offset: Meters(rng.around(1.0, 0.5)),
                z_offset: Meters(rng.around(0.3, 0.5)),
            });
        }
        let mut spec = DimensionalSpec::from_case(&c);
        if i >= 2 {
            // Trimmed on a drag polar at a standard-atmosphere altitude (both sides of the tropopause).
            spec.lift_drag = LiftDrag::Polar {
                polar: DragPolar {
                    cd0: rng.around(0.03, 0.3),
                    oswald: rng.around(0.8, 0.1),
                    aspect_ratio: rng.around(6.0, 0.3),
                },
                cl: None,
            };
            spec.air = Air::Altitude(Meters(if i == 5 {
                12_000.0
            } else {
                rng.around(2000.0, 0.5)
            }));
            if i == 5 {
                spec.airspeed.0 *= 2.0;
            }
        }
        total += check(&CaseSpec::Dimensional(spec), &format!("airplane {i}"));
    }
    assert!(total > 6 * 2 * 13, "{total}");
}

#[test]
fn derivative_sensitivities_match_central_differences() {
    let mut rng = Lcg(11);
    for i in 0..5 {
        let mut m = Model::paper();
        let mut a = m.derivatives.to_array();
        for x in &mut a {
            *x = rng.around(*x, 0.3);
        }
        a[2] = if i % 2 == 0 {
            0.0
        } else {
            2e-5 * (rng.next() - 0.5)
        };
        m.derivatives = phugoid_core::Derivatives::from_array(a);
        assert_eq!(check(&CaseSpec::Derivatives(m), "derivatives"), 2 * 19);
    }
}

/// Generated full-model airplanes: every full-model coefficient nonzero, climbs and descents up to 15 deg,
/// given lift and drag or trimmed on a polar, with and without thrust.
#[test]
fn full_model_dimensional_sensitivities_match_central_differences() {
    let mut rng = Lcg(23);
    let mut total = 0;
    for i in 0..8 {
        let mut c = Case::mechanics_of_flight();
        c.airplane.mass.0 = rng.around(c.airplane.mass.0, 0.3);
        c.airplane.iyy.0 = rng.around(c.airplane.iyy.0, 0.3);
        c.condition.airspeed.0 = rng.around(c.condition.airspeed.0, 0.3);
        c.aero.cm_alpha = rng.around(c.aero.cm_alpha, 0.5);
        c.aero.cm_q = rng.around(c.aero.cm_q, 0.5);
        if i % 2 == 0 {
            c.thrust = Some(Thrust {
                thrust: Newtons(rng.around(1500.0, 0.3)),
                dthrust_dv: NewtonSecondsPerMeter(-rng.around(25.0, 0.5)),
                angle: Radians(rng.around(0.05, 0.5)),
                x_offset: Meters(rng.around(1.0, 0.5)),
                z_offset: Meters(rng.around(0.3, 0.5)),
            });
        }
        let mut spec = DimensionalSpec::from_case(&c);
        let climb_deg = -15.0 + 30.0 * i as f64 / 7.0;
        spec.extra = ExtraCoefficients {
            cl_q: rng.around(3.8, 0.3),
            cd_q: rng.around(0.05, 0.5),
            cl_alpha_dot: rng.around(1.7, 0.3),
            cm_alpha_dot: -rng.around(4.4, 0.3),
            cl_u: rng.around(0.05, 0.5),
            cd_u: rng.around(0.01, 0.5),
            cm_u: -rng.around(0.01, 0.5),
            climb_angle: Radians(climb_deg.to_radians()),
        };
        if i % 4 >= 2 {
            spec.lift_drag = LiftDrag::Polar {
                polar: DragPolar {
                    cd0: rng.around(0.03, 0.3),
                    oswald: rng.around(0.8, 0.1),
                    aspect_ratio: rng.around(6.0, 0.3),
                },
                cl: None,
            };
            spec.air = Air::Altitude(Meters(rng.around(2000.0, 0.5)));
        }
        let spec = CaseSpec::Dimensional(spec);
        assert_eq!(spec.model().unwrap().kind().name(), "full");
        total += check(
            &spec,
            &format!("full-model airplane {i} ({climb_deg:.1} deg)"),
        );
    }
    assert!(total > 8 * 2 * 20, "{total}");
}

/// Generated full-model derivative cases: every one of the sixteen derivatives nonzero.
#[test]
fn full_model_derivative_sensitivities_match_central_differences() {
    let mut rng = Lcg(31);
    for i in 0..6 {
        let mut m = Model::paper();
        let mut a = m.derivatives.to_array();
        for x in &mut a {
            *x = rng.around(*x, 0.3);
        }
        a[2] = 2e-5 * (rng.next() - 0.5);
        m.derivatives = phugoid_core::Derivatives::from_array(a);
        let climb = (-15.0 + 30.0 * i as f64 / 5.0_f64).to_radians();
        m.extras = [
            -rng.around(2e-4, 0.5),
            -rng.around(3e-4, 0.5),
            1e-5 * (rng.next() - 0.5),
            -rng.around(1e-4, 0.5),
            -rng.around(4e-3, 0.5),
            -rng.around(2e-3, 0.5),
            -rng.around(3e-3, 0.5),
            climb,
        ];
        assert_eq!(
            check(&CaseSpec::Derivatives(m), "full-model derivatives"),
            2 * 19
        );
    }
}

/// The airplanes of `aircraft/` (the 747 approach's dimensional case, the `[dimensional_derivatives]` tables
/// from NASA CR-2144 of the others): every key of their cases.
#[test]
fn dimensional_derivative_sensitivities_match_central_differences() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("aircraft");
    let mut checked = 0;
    for name in phugoid_core::aircraft::names() {
        let spec = phugoid_core::case_file::read(&dir.join(format!("{name}.toml"))).unwrap();
        let n = check(&spec, name);
        if let CaseSpec::DimensionalDerivatives(_) = spec {
            assert_eq!(n, 2 * DimensionalDerivatives::NAMES.len(), "{name}");
            checked += 1;
        }
    }
    assert_eq!(checked, phugoid_core::aircraft::LIBRARY.len() - 1);
}

/// The phugoid of the paper's derivatives with `rz_alpha` moved to where its pair turns real, by bisection
/// on whether the pair is oscillatory, to the last double.
#[test]
fn a_double_root_is_reported_unbounded_with_its_distance() {
    let paper = Model::paper();
    let with = |x: f64| {
        let mut m = paper;
        m.derivatives.rm_q = x;
        m
    };
    let oscillatory = |x: f64| {
        exact::solve(&with(x).derivatives)
            .unwrap()
            .phugoid
            .roots
            .is_oscillatory()
    };
    // rm_q from the paper's value (oscillatory) to strong pitch damping, where the phugoid is real.
    let (mut lo, mut hi) = (paper.derivatives.rm_q, paper.derivatives.rm_q);
    while oscillatory(hi) {
        hi *= 2.0;
        assert!(hi.abs() < 1e3, "no real phugoid found");
    }
    while hi.to_bits().abs_diff(lo.to_bits()) > 1 {
        let mid = 0.5 * (lo + hi);
        if oscillatory(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let s = sensitivities(&CaseSpec::Derivatives(with(lo))).unwrap();
    assert!(
        s.phugoid.double_root_distance < DOUBLE_ROOT_TOLERANCE,
        "{}",
        s.phugoid.double_root_distance
    );
    for (key, sens) in &s.phugoid.inputs {
        match sens {
            Sensitivity::Unbounded {
                double_root_distance,
            } => {
                assert_eq!(
                    *double_root_distance, s.phugoid.double_root_distance,
                    "{key}"
                )
            }
            Sensitivity::Bounded(d) => panic!("{key}: bounded {d:?} at a double root"),
        }
    }
    // The short period there is an ordinary simple pair.
    assert!(s
        .short_period
        .inputs
        .iter()
        .all(|(_, x)| matches!(x, Sensitivity::Bounded(_))));
    // Away from the double root the phugoid is bounded again.
    let far = sensitivities(&CaseSpec::Derivatives(with(0.5 * lo))).unwrap();
    assert!(far.phugoid.double_root_distance > 1e-2);
    assert!(far
        .phugoid
        .inputs
        .iter()
        .all(|(_, x)| matches!(x, Sensitivity::Bounded(_))));
}

/// The batch over columns gives, point by point, the scalar sensitivities to each of the sixteen
/// derivatives (paper-model and full-model columns), NaN and "not applicable" at a double root, and the
/// exact batch's statuses elsewhere.
#[test]
fn the_batch_is_the_scalar_sensitivities_point_by_point() {
    use phugoid_core::batch::{
        self, BatchOptions, DerivativeColumns, ModeOutput, SensitivityOutput,
    };
    use phugoid_core::sensitivity::{gradient_names, GRADIENT_LEN};
    use phugoid_core::Status;
    let mut rng = Lcg(41);
    let n = 203;
    let mut points: Vec<[f64; 16]> = (0..n)
        .map(|i| {
            let mut a = [0.0; 16];
            for (x, p) in a.iter_mut().zip(Model::paper().derivatives.to_array()) {
                *x = rng.around(p, 0.3);
            }
            a[2] = 2e-5 * (rng.next() - 0.5);
            if i % 3 != 0 {
                a[8..].copy_from_slice(&[
                    -rng.around(2e-4, 0.5),
                    -rng.around(3e-4, 0.5),
                    1e-5 * (rng.next() - 0.5),
                    -rng.around(1e-4, 0.5),
                    -rng.around(4e-3, 0.5),
                    -rng.around(2e-3, 0.5),
                    -rng.around(3e-3, 0.5),
                    (30.0 * rng.next() - 15.0_f64).to_radians(),
                ]);
            }
            a
        })
        .collect();
    // A point whose phugoid is at its double root (found as in the test above), one with invalid input.
    let mut lo = Model::paper().derivatives.rm_q;
    let mut hi = lo;
    let osc = |x: f64| {
        let mut d = Model::paper().derivatives;
        d.rm_q = x;
        exact::solve(&d).unwrap().phugoid.roots.is_oscillatory()
    };
    while osc(hi) {
        hi *= 2.0;
    }
    while hi.to_bits().abs_diff(lo.to_bits()) > 1 {
        let mid = 0.5 * (lo + hi);
        if osc(mid) {
            lo = mid
        } else {
            hi = mid
        }
    }
    points[7][..8].copy_from_slice(&Model::paper().derivatives.to_array());
    points[7][7] = lo;
    points[7][8..].fill(0.0);
    points[11][3] = -1.0;
    let columns: Vec<Vec<f64>> = (0..16)
        .map(|j| points.iter().map(|p| p[j]).collect())
        .collect();
    let base: [&[f64]; 8] = std::array::from_fn(|j| columns[j].as_slice());
    let extras: [Option<&[f64]>; 8] = std::array::from_fn(|j| Some(columns[8 + j].as_slice()));
    let cols = DerivativeColumns::new(base)
        .unwrap()
        .with_extras(extras)
        .unwrap();
    /// One mode's outputs: re, im, status, gradient.
    type Buffers = (Vec<f64>, Vec<f64>, Vec<u8>, Vec<Complex64>);
    let mut bufs: Vec<Buffers> = (0..2)
        .map(|_| {
            (
                vec![0.0; n],
                vec![0.0; n],
                vec![0u8; n],
                vec![Complex64::new(0.0, 0.0); GRADIENT_LEN * n],
            )
        })
        .collect();
    let [a, b] = &mut bufs[..] else {
        unreachable!()
    };
    let stats = batch::exact_sensitivities(
        &cols,
        SensitivityOutput {
            mode: ModeOutput {
                re: &mut a.0,
                im: &mut a.1,
                status: &mut a.2,
                vector: None,
            },
            gradient: Some(&mut a.3),
        },
        Some(SensitivityOutput {
            mode: ModeOutput {
                re: &mut b.0,
                im: &mut b.1,
                status: &mut b.2,
                vector: None,
            },
            gradient: Some(&mut b.3),
        }),
        &BatchOptions {
            chunk_size: 16,
            ..BatchOptions::default()
        },
    )
    .unwrap();
    assert_eq!(stats.points, n);
    let names = gradient_names();
    for (i, p) in points.iter().enumerate() {
        let mut m = Model::paper();
        m.scales = None;
        m.derivatives = phugoid_core::Derivatives::from_array(p[..8].try_into().unwrap());
        m.extras = p[8..].try_into().unwrap();
        let scalar = sensitivities(&CaseSpec::Derivatives(m));
        for (k, buf) in [&*a, &*b].into_iter().enumerate() {
            let g = &buf.3[GRADIENT_LEN * i..GRADIENT_LEN * (i + 1)];
            let Ok(s) = &scalar else {
                assert_eq!(buf.2[i], Status::InvalidInput.code(), "point {i}");
                assert!(g.iter().all(|z| z.re.is_nan() && z.im.is_nan()));
                continue;
            };
            let mode = if k == 0 { &s.phugoid } else { &s.short_period };
            for (j, name) in names.iter().enumerate() {
                match mode.get(name).unwrap() {
                    Sensitivity::Bounded(d) => {
                        assert!(buf.2[i] <= Status::Real.code(), "point {i} {name}");
                        assert!(
                            (g[j] - d.eigenvalue).norm() <= 1e-12 * d.eigenvalue.norm(),
                            "point {i} mode {k} {name}: batch {} scalar {}",
                            g[j],
                            d.eigenvalue
                        );
                    }
                    Sensitivity::Unbounded { .. } => {
                        assert_eq!(buf.2[i], Status::NotApplicable.code(), "point {i}");
                        assert!(g[j].re.is_nan() && g[j].im.is_nan());
                    }
                }
            }
        }
    }
    assert_eq!(a.2[7], Status::NotApplicable.code());
    assert_eq!(a.2[11], Status::InvalidInput.code());
}
