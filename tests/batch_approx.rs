//! `batch::approx_phugoid` against the per-point `estimate`: the same roots and statuses with or without the
//! eigenvector output, and the same eigenvectors when they are asked for.

use phugoid_core::batch::{self, BatchOptions, ModeOutput};
use phugoid_core::Status;
use phugoid_core::{estimate, Complex64, Method, Model, Roots};
use phugoid_suite::Columns;

#[test]
fn batch_approximations_equal_the_per_point_estimates() {
    let generated = phugoid_suite::generate(77, 3000);
    let derivatives: Vec<_> = generated.iter().map(|g| g.derivatives).collect();
    let cd_over_cl: Vec<f64> = generated
        .iter()
        .map(|g| g.cd_over_cl.unwrap_or(0.1))
        .collect();
    let columns = Columns::new(&derivatives);
    let n = derivatives.len();
    for method in Method::APPROXIMATIONS {
        let (mut re, mut im, mut st) = (vec![0.0; n], vec![0.0; n], vec![0u8; n]);
        let (mut re_v, mut im_v, mut st_v) = (vec![0.0; n], vec![0.0; n], vec![0u8; n]);
        let mut vectors = vec![Complex64::new(0.0, 0.0); 6 * n];
        let options = BatchOptions::single_thread();
        let roots_only = ModeOutput {
            re: &mut re,
            im: &mut im,
            status: &mut st,
            vector: None,
        };
        batch::approx_phugoid(
            method,
            &columns.view(),
            Some(&cd_over_cl),
            roots_only,
            &options,
        )
        .unwrap();
        let with_vectors = ModeOutput {
            re: &mut re_v,
            im: &mut im_v,
            status: &mut st_v,
            vector: Some(&mut vectors),
        };
        batch::approx_phugoid(
            method,
            &columns.view(),
            Some(&cd_over_cl),
            with_vectors,
            &options,
        )
        .unwrap();
        for i in 0..n {
            let model = Model {
                derivatives: derivatives[i],
                extras: [0.0; 8],
                cd_over_cl: Some(cd_over_cl[i]),
                scales: None,
            };
            let expected = estimate(method, &model);
            assert_eq!(
                (re[i].to_bits(), im[i].to_bits(), st[i]),
                (re_v[i].to_bits(), im_v[i].to_bits(), st_v[i]),
                "{method} at {i}"
            );
            match expected {
                Ok(sol) => {
                    let z = sol.roots.dominant();
                    assert_eq!((re[i], im[i]), (z.re, z.im), "{method} at {i}");
                    let code = if matches!(sol.roots, Roots::Oscillatory(_)) {
                        Status::Oscillatory.code()
                    } else {
                        Status::Real.code()
                    };
                    assert_eq!(st[i], code, "{method} at {i}");
                    if let Some(v) = sol.eigenvector {
                        for k in 0..6 {
                            assert_eq!(vectors[6 * i + k], v[k], "{method} at {i}");
                        }
                    }
                }
                Err(_) => {
                    assert_eq!(st[i], Status::NotApplicable.code(), "{method} at {i}");
                    assert!(re[i].is_nan() && im[i].is_nan());
                }
            }
        }
    }
}

/// The roots-only batch (lane groups) against `estimate_roots` point by point, bit for bit with the
/// status, over generated airplanes as Eq. (1)'s columns and with the full model's terms, C_D/C_L given
/// (some NaN: invalid) and not (Eqs. 11 and 38 not applicable).
#[test]
fn roots_only_batch_is_estimate_roots_bit_for_bit() {
    use phugoid_core::longitudinal::reduce::from_case;
    let generated = phugoid_suite::generate(2027, 2500);
    let paper: Vec<_> = generated.iter().map(|g| g.derivatives).collect();
    let full: Vec<_> = phugoid_suite::generate_full(2027, 2500)
        .iter()
        .map(|a| {
            let mut cd_over_cl = a.case.aero.cd / a.case.aero.cl;
            if a.case.aero.cl == 0.0 {
                cd_over_cl = f64::NAN;
            }
            (from_case(&a.case, &a.extra).unwrap(), cd_over_cl)
        })
        .collect();
    let sets: [(
        &str,
        Vec<phugoid_core::longitudinal::FullDerivatives>,
        Vec<f64>,
    ); 2] = [
        (
            "Eq. (1)",
            paper
                .iter()
                .map(|&d| phugoid_core::longitudinal::FullDerivatives::paper(d))
                .collect(),
            generated
                .iter()
                .enumerate()
                .map(|(i, g)| {
                    if i % 97 == 5 {
                        f64::NAN
                    } else {
                        g.cd_over_cl.unwrap_or(0.08)
                    }
                })
                .collect(),
        ),
        (
            "full model",
            full.iter().map(|f| f.0).collect(),
            full.iter().map(|f| f.1).collect(),
        ),
    ];
    for (what, points, ratio) in &sets {
        let n = points.len();
        let base: Vec<_> = points.iter().map(|p| p.base).collect();
        let columns = Columns::new(&base);
        let extras: Vec<Vec<f64>> = (0..8)
            .map(|j| points.iter().map(|p| p.extras()[j]).collect())
            .collect();
        let view = if *what == "full model" {
            columns
                .view()
                .with_extras(std::array::from_fn(|j| Some(&extras[j][..])))
                .unwrap()
        } else {
            columns.view()
        };
        for cd in [Some(&ratio[..]), None] {
            for method in Method::APPROXIMATIONS {
                let (mut re, mut im, mut st) = (vec![0.0; n], vec![0.0; n], vec![0u8; n]);
                let out = ModeOutput {
                    re: &mut re,
                    im: &mut im,
                    status: &mut st,
                    vector: None,
                };
                batch::approx_phugoid(method, &view, cd, out, &BatchOptions::default()).unwrap();
                for i in 0..n {
                    let model = Model {
                        derivatives: points[i].base,
                        extras: points[i].extras(),
                        cd_over_cl: cd.map(|r| r[i]),
                        scales: None,
                    };
                    let nan = f64::NAN.to_bits();
                    let expected = if model.validate().is_err() {
                        (nan, nan, Status::InvalidInput.code())
                    } else {
                        match phugoid_core::estimate_roots(method, &model) {
                            Ok(r) => {
                                let z = r.dominant();
                                (z.re.to_bits(), z.im.to_bits(), Status::of_roots(&r).code())
                            }
                            Err(_) => (nan, nan, Status::NotApplicable.code()),
                        }
                    };
                    assert_eq!(
                        (re[i].to_bits(), im[i].to_bits(), st[i]),
                        expected,
                        "{what}, {method}, C_D/C_L {}, point {i}",
                        cd.is_some()
                    );
                }
            }
        }
    }
}
