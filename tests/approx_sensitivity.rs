//! The sensitivities Phillips' closed forms predict (`phillips`, Eq. 34; `phillips_level`, Eq. 38;
//! `phillips_full`, Eq. 34 with Eqs. 35'-37'): against complex-step differentiation of the closed forms
//! written out here (exact to rounding, no step
//! error), on the paper's and generated derivative sets; through a dimensional case's chain rule against
//! central differences of the approximation evaluated on the perturbed case; in the JSON layout beside the
//! exact ones.

use phugoid_core::approx::{estimate_roots, Method};
use phugoid_core::sensitivity::{sensitivities, Sensitivity};
use phugoid_core::units::Radians;
use phugoid_core::{Case, CaseSpec, Complex64, Derivatives, DimensionalSpec, Model, Roots};

/// Eq. (34) of the paper, upper root, as its real and imaginary parts (each a real-analytic function of
/// the derivatives, evaluated on complex numbers for the complex step): with `R_s, R_d, R_p` of Eqs.
/// (35)-(37), `lambda = (R_z/2) {[(R_x/R_z) + R_d - R_p] ± i sqrt(-(4 R_g/R_z) R_s - [(R_x/R_z) + R_d]^2)}`.
fn eq34(r: [Complex64; 8], _cd_over_cl: Complex64) -> (Complex64, Complex64) {
    let [rx, rz, _rm, rg, rx_a, rz_a, rm_a, rm_q] = r;
    let den = rm_a - rz_a * rm_q;
    let rs = rm_a / den;
    let rd = rx_a * rm_q / den;
    let rp = rg * rs * (rz_a + rm_q) / den;
    let re = rz / 2.0 * (rx / rz + rd - rp);
    let inner = -(rg * 4.0 / rz) * rs - (rx / rz + rd) * (rx / rz + rd);
    // The upper root: |R_z| / 2 times the square root (R_z < 0 for every airplane here).
    assert!(rz.re < 0.0);
    (re, -rz / 2.0 * inner.sqrt())
}

/// Eq. (38): `lambda = R_g {[-(C_D/C_L) - R_d + R_p] ± i sqrt(2 R_s - [(C_D/C_L) + R_d]^2)}`, upper root.
fn eq38(r: [Complex64; 8], cd_over_cl: Complex64) -> (Complex64, Complex64) {
    let [_rx, _rz, _rm, rg, rx_a, rz_a, rm_a, rm_q] = r;
    let den = rm_a - rz_a * rm_q;
    let rs = rm_a / den;
    let rd = rx_a * rm_q / den;
    let rp = rg * rs * (rz_a + rm_q) / den;
    let x = cd_over_cl + rd;
    (rg * (-x + rp), rg * (rs * 2.0 - x * x).sqrt())
}

type ClosedForm = fn([Complex64; 8], Complex64) -> (Complex64, Complex64);

/// `d lambda / d x_k` by the complex step `Im f(x + i h e_k) / h`, `k = 8` for C_D/C_L.
fn complex_step(f: ClosedForm, r: [f64; 8], cd_over_cl: f64, k: usize) -> Complex64 {
    let h = 1e-30;
    let mut z = r.map(|x| Complex64::new(x, 0.0));
    let mut c = Complex64::new(cd_over_cl, 0.0);
    if k < 8 {
        z[k].im = h;
    } else {
        c.im = h;
    }
    let (re, im) = f(z, c);
    Complex64::new(re.im / h, im.im / h)
}

/// `phillips_full` (`docs/phillips-full.md`): Eq. (34) with the full model's ratios, upper root, from
/// the sixteen derivatives as a case gives them (R_x, R_z, R_M without their speed parts, which are added
/// here; the climb angle in radians). With `m = 1 - R_z,alphadot`, `z = 1 + R_z,q`, `(S, C)` the climb's
/// sine and cosine, `D_f = z R_M,alpha - R_z,alpha R_M,q`, `s_f = R_z,alpha + m R_M,q + z R_M,alphadot`,
/// `k = C - (R_x/R_z) S`:
/// `R_s = [k R_M,alpha - R_M,u (C R_z,alpha - S R_x,alpha)/R_z] / D_f`,
/// `R_d = [R_x,alpha R_M,q + R_M,alpha (R_g S/R_z - R_x,q) + R_M,u (R_x,q R_z,alpha - z R_x,alpha)/R_z] / D_f`,
/// `R_p = R_g [R_s s_f - k R_M,alphadot - m C R_M,u/R_z] / D_f`.
fn phillips_full(r: [Complex64; 16]) -> (Complex64, Complex64) {
    let [rx0, rz0, _rm0, rg, rx_a, rz_a, rm_a, rm_q, rx_u, rz_u, rm_u, rx_q, rz_q, rz_ad, rm_ad, gamma] =
        r;
    let (rx, rz) = (rx0 + rx_u, rz0 + rz_u);
    let (s, c) = (gamma.sin(), gamma.cos());
    let m = 1.0 - rz_ad;
    let z = 1.0 + rz_q;
    let den = z * rm_a - rz_a * rm_q;
    let sf = rz_a + m * rm_q + z * rm_ad;
    let k = c - rx / rz * s;
    let rs = (k * rm_a - rm_u * (c * rz_a - s * rx_a) / rz) / den;
    let rd =
        (rx_a * rm_q + rm_a * (rg * s / rz - rx_q) + rm_u * (rx_q * rz_a - z * rx_a) / rz) / den;
    let rp = rg * (rs * sf - k * rm_ad - m * c * rm_u / rz) / den;
    let re = rz / 2.0 * (rx / rz + rd - rp);
    let inner = -(rg * 4.0 / rz) * rs - (rx / rz + rd) * (rx / rz + rd);
    assert!(rz.re < 0.0);
    (re, -rz / 2.0 * inner.sqrt())
}

struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn closed_form_sensitivities_match_the_complex_step() {
    let mut rng = Lcg(5);
    let mut checked = 0;
    for i in 0..8 {
        let mut m = Model::paper();
        let mut a = m.derivatives.to_array();
        if i > 0 {
            for x in &mut a {
                *x *= 1.0 + 0.6 * (rng.next() - 0.5);
            }
            a[2] = 2e-5 * (rng.next() - 0.5);
        }
        m.derivatives = Derivatives::from_array(a);
        let r = m.cd_over_cl.unwrap() * (1.0 + 0.4 * (rng.next() - 0.5));
        m.cd_over_cl = Some(r);
        let s = sensitivities(&CaseSpec::Derivatives(m)).unwrap();
        for (method, f) in [
            (Method::Phillips, eq34 as ClosedForm),
            (Method::PhillipsLevel, eq38 as ClosedForm),
        ] {
            let predicted = s.approximation(method).expect("applies");
            let keys = Derivatives::NAMES.iter().copied().chain(["cd_over_cl"]);
            for (k, key) in keys.enumerate() {
                let Some(Sensitivity::Bounded(d)) = predicted.get(key) else {
                    panic!("{method:?} {key}: no bounded sensitivity")
                };
                let want = complex_step(f, a, r, k);
                // Both are exact to rounding: agreement to rounding of the formula's terms.
                assert!(
                    (d.eigenvalue - want).norm() <= 1e-11 * want.norm() + 1e-15,
                    "{method:?} set {i} {key}: dual {} complex step {want}",
                    d.eigenvalue
                );
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 8 * 2 * 9);
}

/// `phillips` on a dimensional full-model case, along every input, against central differences of the
/// approximation evaluated on the perturbed case (Richardson-extrapolated), and its roots are those of
/// `approx::estimate_roots` there.
#[test]
fn the_chain_rule_matches_central_differences_of_the_approximation() {
    let mut spec = DimensionalSpec::from_case(&Case::mechanics_of_flight());
    spec.extra.cl_u = 0.05;
    spec.extra.cd_u = 0.01;
    spec.extra.cm_u = -0.01;
    spec.extra.climb_angle = Radians(0.1);
    let s = sensitivities(&CaseSpec::Dimensional(spec)).unwrap();
    let root = |spec: &DimensionalSpec, method: Method| -> Complex64 {
        match estimate_roots(method, &spec.model().unwrap()).unwrap() {
            Roots::Oscillatory(l) => l.0,
            Roots::Real(_) => panic!("oscillatory here"),
        }
    };
    let set = |spec: &mut DimensionalSpec, key: &str, v: f64| match key {
        "mass" => spec.airplane.mass.0 = v,
        "iyy" => spec.airplane.iyy.0 = v,
        "airspeed" => spec.airspeed.0 = v,
        "cm_alpha" => spec.cm_alpha = v,
        "cm_q" => spec.cm_q = v,
        "cl_alpha" => spec.cl_alpha = v,
        "cl_u" => spec.extra.cl_u = v,
        "cd_u" => spec.extra.cd_u = v,
        "cm_alpha_dot" => spec.extra.cm_alpha_dot = v,
        _ => match &mut spec.lift_drag {
            phugoid_core::LiftDrag::Given { cl, cd, .. } => match key {
                "cl" => *cl = v,
                "cd" => *cd = v,
                _ => unreachable!("{key}"),
            },
            _ => unreachable!(),
        },
    };
    for method in [Method::Phillips, Method::PhillipsLevel] {
        let predicted = s.approximation(method).unwrap();
        for key in [
            "mass",
            "iyy",
            "airspeed",
            "cm_alpha",
            "cm_q",
            "cl_alpha",
            "cl",
            "cd",
            "cl_u",
            "cd_u",
            "cm_alpha_dot",
        ] {
            let Some(Sensitivity::Bounded(d)) = predicted.get(key) else {
                panic!("{key}")
            };
            let p = d.value;
            let central = |h: f64| {
                let (mut up, mut down) = (spec, spec);
                set(&mut up, key, p + h);
                set(&mut down, key, p - h);
                (root(&up, method) - root(&down, method)) / (2.0 * h)
            };
            let h = if p == 0.0 { 1e-6 } else { 1e-5 * p.abs() };
            let fd = (central(0.5 * h) * 4.0 - central(h)) / 3.0;
            let lam = root(&spec, method).norm();
            assert!(
                (d.eigenvalue - fd).norm() <= 1e-6 * d.eigenvalue.norm() + 1e-12 * lam / h,
                "{method:?} {key}: dual {} fd {fd}",
                d.eigenvalue
            );
        }
        // alpha-dot does not enter the paper's closed forms: its predicted sensitivity is zero.
        let Some(Sensitivity::Bounded(d)) = predicted.get("cm_alpha_dot") else {
            unreachable!()
        };
        assert_eq!(d.eigenvalue, Complex64::new(0.0, 0.0));
    }
}

/// `phillips_full` on generated full-model airplanes (climbs and descents, every new term non-zero, and
/// one set with the new terms zero where the derivative along each must still be the full form's) along
/// each of the sixteen derivatives, against the complex step of the closed form above.
#[test]
fn phillips_full_sensitivities_match_the_complex_step() {
    use phugoid_core::sensitivity::gradient_names;
    let mut rng = Lcg(11);
    let mut checked = 0;
    for i in 0..8 {
        let mut m = Model::paper();
        let mut a = m.derivatives.to_array();
        for x in &mut a {
            *x *= 1.0 + 0.6 * (rng.next() - 0.5);
        }
        a[2] = 2e-5 * (rng.next() - 0.5);
        m.derivatives = Derivatives::from_array(a);
        if i > 0 {
            m.extras = [
                -2e-4 * (0.5 + rng.next()),
                -3e-4 * (0.5 + rng.next()),
                1e-5 * (rng.next() - 0.5),
                -1e-4 * (0.5 + rng.next()),
                -4e-3 * (0.5 + rng.next()),
                -2e-3 * (0.5 + rng.next()),
                -3e-3 * (0.5 + rng.next()),
                (30.0 * rng.next() - 15.0_f64).to_radians(),
            ];
        }
        let mut x = [0.0; 16];
        x[..8].copy_from_slice(&a);
        x[8..].copy_from_slice(&m.extras);
        let s = sensitivities(&CaseSpec::Derivatives(m)).unwrap();
        let predicted = s.approximation(Method::PhillipsFull).expect("applies");
        for (k, key) in gradient_names().into_iter().enumerate() {
            let Some(Sensitivity::Bounded(d)) = predicted.get(key) else {
                panic!("set {i} {key}: no bounded sensitivity")
            };
            let h = 1e-30;
            let mut z = x.map(|v| Complex64::new(v, 0.0));
            z[k].im = h;
            let (re, im) = phillips_full(z);
            let want = Complex64::new(re.im / h, im.im / h);
            assert!(
                (d.eigenvalue - want).norm() <= 1e-11 * want.norm() + 1e-15,
                "set {i} {key}: dual {} complex step {want}",
                d.eigenvalue
            );
            checked += 1;
        }
        // The roots are the method's own.
        let (re, im) = phillips_full(x.map(|v| Complex64::new(v, 0.0)));
        let Roots::Oscillatory(l) = estimate_roots(Method::PhillipsFull, &m).unwrap() else {
            panic!("oscillatory")
        };
        assert!((l.0 - Complex64::new(re.re, im.re)).norm() <= 1e-13 * l.0.norm());
    }
    assert_eq!(checked, 8 * 16);
}

/// The closed forms' sensitivities over columns (`batch::approx_sensitivities`) are, point by point, the
/// scalar ones along each of the sixteen derivatives and the method's own root, on Eq. (1) and full-model
/// columns; a point where Eq. (38) has no C_D/C_L is not applicable; an invalid point is marked so.
#[test]
fn the_batch_is_the_scalar_closed_form_sensitivities() {
    use phugoid_core::batch::{
        self, BatchOptions, DerivativeColumns, ModeOutput, SensitivityOutput,
    };
    use phugoid_core::sensitivity::{approx::METHODS, gradient_names, GRADIENT_LEN};
    use phugoid_core::Status;
    let mut rng = Lcg(23);
    let n = 37;
    let points: Vec<([f64; 16], f64)> = (0..n)
        .map(|i| {
            let mut a = [0.0; 16];
            for (x, p) in a.iter_mut().zip(Model::paper().derivatives.to_array()) {
                *x = p * (1.0 + 0.5 * (rng.next() - 0.5));
            }
            a[2] = 2e-5 * (rng.next() - 0.5);
            if i == 5 {
                a[3] = -1.0;
            }
            if i % 2 == 0 {
                a[8..].copy_from_slice(&[
                    -2e-4 * (0.5 + rng.next()),
                    -3e-4 * (0.5 + rng.next()),
                    1e-5 * (rng.next() - 0.5),
                    -1e-4 * (0.5 + rng.next()),
                    -4e-3 * (0.5 + rng.next()),
                    -2e-3 * (0.5 + rng.next()),
                    -3e-3 * (0.5 + rng.next()),
                    (30.0 * rng.next() - 15.0_f64).to_radians(),
                ]);
            }
            (a, 0.127 * (1.0 + 0.4 * (rng.next() - 0.5)))
        })
        .collect();
    let columns: Vec<Vec<f64>> = (0..16)
        .map(|j| points.iter().map(|p| p.0[j]).collect())
        .collect();
    let ratio: Vec<f64> = points.iter().map(|p| p.1).collect();
    let cols = DerivativeColumns::new(std::array::from_fn(|j| columns[j].as_slice()))
        .unwrap()
        .with_extras(std::array::from_fn(|j| Some(columns[8 + j].as_slice())))
        .unwrap();
    let mut checked = 0;
    for method in METHODS {
        for with_ratio in [true, false] {
            let (mut re, mut im, mut st) = (vec![0.0; n], vec![0.0; n], vec![0u8; n]);
            let mut g = vec![Complex64::new(0.0, 0.0); GRADIENT_LEN * n];
            batch::approx_sensitivities(
                method,
                &cols,
                with_ratio.then_some(ratio.as_slice()),
                SensitivityOutput {
                    mode: ModeOutput {
                        re: &mut re,
                        im: &mut im,
                        status: &mut st,
                        vector: None,
                    },
                    gradient: Some(&mut g),
                },
                &BatchOptions {
                    chunk_size: 8,
                    ..BatchOptions::default()
                },
            )
            .unwrap();
            for (i, (p, r)) in points.iter().enumerate() {
                let gi = &g[GRADIENT_LEN * i..GRADIENT_LEN * (i + 1)];
                if i == 5 {
                    assert_eq!(st[i], Status::InvalidInput.code());
                    assert!(gi.iter().all(|z| z.re.is_nan()));
                    continue;
                }
                let mut m = Model::paper();
                m.scales = None;
                m.derivatives = Derivatives::from_array(p[..8].try_into().unwrap());
                m.extras = p[8..].try_into().unwrap();
                m.cd_over_cl = with_ratio.then_some(*r);
                let s = sensitivities(&CaseSpec::Derivatives(m)).unwrap();
                let Some(scalar) = s.approximation(method) else {
                    assert_eq!(st[i], Status::NotApplicable.code(), "{method:?} {i}");
                    assert!(re[i].is_nan() && gi.iter().all(|z| z.re.is_nan()));
                    continue;
                };
                let Roots::Oscillatory(l) = estimate_roots(method, &m).unwrap() else {
                    panic!("oscillatory")
                };
                assert_eq!(st[i], Status::Oscillatory.code());
                assert_eq!(Complex64::new(re[i], im[i]), l.0, "{method:?} {i}");
                for (k, key) in gradient_names().into_iter().enumerate() {
                    let Some(Sensitivity::Bounded(d)) = scalar.get(key) else {
                        panic!("{key}")
                    };
                    assert_eq!(gi[k], d.eigenvalue, "{method:?} {i} {key}");
                    checked += 1;
                }
            }
        }
    }
    // phillips and phillips_full at every valid point with and without C_D/C_L, phillips_level with it.
    assert_eq!(checked, 5 * (n - 1) * 16);
}
