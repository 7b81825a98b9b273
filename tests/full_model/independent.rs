//! The full model against the dimensional equations built here: eigenvalues by nalgebra and faer, and the
//! quartic as the block's characteristic polynomial.

use super::*;

#[test]
fn full_model_agrees_with_the_dimensional_equations_by_nalgebra_and_faer() {
    let airplanes = full_airplanes(13, 600);
    assert!(airplanes.len() > 400);
    let (mut worst, mut climbs, mut descents) = (0.0f64, 0, 0);
    for a in &airplanes {
        let d = phugoid_core::longitudinal::reduce::from_case(&a.case, &a.extra).unwrap();
        assert_eq!(d.kind(), ModelKind::Full);
        if d.climb_angle > 10f64.to_radians() {
            climbs += 1;
        } else if d.climb_angle < -10f64.to_radians() {
            descents += 1;
        }
        let sol = full_exact::solve(&d).unwrap();
        let dm = dimensional_matrix(a);
        let by_nalgebra: Vec<Complex64> = dm.complex_eigenvalues().iter().copied().collect();
        let fm = faer::Mat::<f64>::from_fn(4, 4, |i, j| dm[(i, j)]);
        let by_faer: Vec<Complex64> = fm
            .eigenvalues()
            .unwrap()
            .iter()
            .map(|z| Complex64::new(z.re, z.im))
            .collect();
        for z in dynamic_roots_per_second(&sol, &a.case) {
            // The dimensional matrix's entries span V0 (hundreds of m/s) down to the phugoid's 1e-2 1/s:
            // its solvers' backward error eps |A| is the floor, above it 1e-9 relative.
            let floor = 100.0 * f64::EPSILON * dm.norm();
            for (name, values) in [("nalgebra", &by_nalgebra), ("faer", &by_faer)] {
                let e = nearest(z, values);
                worst = worst.max(e / z.norm());
                assert!(
                    e < 1e-9 * z.norm() + floor,
                    "{d:?}: full model {z} vs {name} {values:?}"
                );
            }
        }
        // Each eigenvector satisfies the full model's matrix.
        let m6 = system::system_matrix(&d);
        for mode in [sol.phugoid, sol.short_period] {
            let v = mode.eigenvector.unwrap();
            let r = phugoid_core::system::relative_residual(&m6, mode.roots.dominant(), &v);
            assert!(r < 1e-12, "{d:?}: residual {r:e}");
        }
    }
    assert!(
        climbs > 20 && descents > 20,
        "{climbs} climbs, {descents} descents"
    );
    eprintln!("worst relative eigenvalue difference, full model vs dimensional matrix: {worst:e}");
}

#[test]
fn quartic_is_the_characteristic_polynomial_of_the_block() {
    let mut worst = 0.0f64;
    for a in full_airplanes(29, 400) {
        let d = phugoid_core::longitudinal::reduce::from_case(&a.case, &a.extra).unwrap();
        // The block built independently: E^-1 A with E and A as the dimensionless equations read.
        let e = d.effective();
        let (sn, cs) = d.climb_angle.sin_cos();
        let big_a = nalgebra::Matrix4::new(
            e.rx,
            e.rx_alpha,
            d.rx_q,
            -e.rg * cs,
            e.rz,
            e.rz_alpha,
            1.0 + d.rz_q,
            -e.rg * sn,
            e.rm,
            e.rm_alpha,
            e.rm_q,
            0.0,
            0.0,
            0.0,
            1.0,
            0.0,
        );
        let mut big_e = nalgebra::Matrix4::<f64>::identity();
        big_e[(1, 1)] = 1.0 - d.rz_alpha_dot;
        big_e[(2, 1)] = -d.rm_alpha_dot;
        let mut b = big_e.try_inverse().unwrap() * big_a;
        exact::generic::balance(&mut b);
        let l: Vec<Complex64> = b.complex_eigenvalues().iter().copied().collect();
        // Vieta: the coefficients of (x - l0)(x - l1)(x - l2)(x - l3).
        let e1 = l[0] + l[1] + l[2] + l[3];
        let e2 = l[0] * l[1] + l[0] * l[2] + l[0] * l[3] + l[1] * l[2] + l[1] * l[3] + l[2] * l[3];
        let e3 = l[0] * l[1] * l[2] + l[0] * l[1] * l[3] + l[0] * l[2] * l[3] + l[1] * l[2] * l[3];
        let e4 = l[0] * l[1] * l[2] * l[3];
        let numeric = [-e1.re, e2.re, -e3.re, e4.re];
        let closed = quartic::quartic(&d);
        for k in 0..4 {
            // Balanced eigenvalues are good to about 1e-12 relative; their products keep that.
            let rel = (closed[k] - numeric[k]).abs() / numeric[k].abs();
            worst = worst.max(rel);
            assert!(
                rel < 1e-9,
                "{d:?}: c{} {} vs {}",
                3 - k,
                closed[k],
                numeric[k]
            );
        }
        // And it is the block's.
        let blk = system::block(&d);
        assert!((blk - big_e.try_inverse().unwrap() * big_a).norm() < 1e-15 * blk.norm());
    }
    eprintln!("worst relative difference of the closed-form quartic: {worst:e}");
}

#[test]
fn climb_term_through_m_wdot_is_kept_and_the_check_sees_it() {
    // In a climb the w-dot of the pitching moment brings gravity into the q row: M_wdot (-m g sin gamma0)
    // theta / (m - Z_wdot), the only entry of the dimensional matrix's (q, theta) place. The full model
    // keeps it (it matches the matrix with it), and the comparison above would see it dropped (the
    // phugoid moves far beyond that comparison's tolerance).
    let (mut checked, mut moved) = (0, Vec::new());
    for a in full_airplanes(31, 600) {
        if a.extra.climb_angle.0.abs() < 5f64.to_radians() {
            continue;
        }
        let d = phugoid_core::longitudinal::reduce::from_case(&a.case, &a.extra).unwrap();
        let Ok(sol) = full_exact::solve(&d) else {
            continue;
        };
        let dm = dimensional_matrix(&a);
        assert!(dm[(2, 3)] != 0.0);
        let mut dropped = dm;
        dropped[(2, 3)] = 0.0;
        let with: Vec<Complex64> = dm.complex_eigenvalues().iter().copied().collect();
        let without: Vec<Complex64> = dropped.complex_eigenvalues().iter().copied().collect();
        let z = dynamic_roots_per_second(&sol, &a.case)[0];
        let floor = 100.0 * f64::EPSILON * dm.norm();
        assert!(nearest(z, &with) < 1e-9 * z.norm() + floor, "{d:?}");
        moved.push(nearest(z, &without) / z.norm());
        checked += 1;
    }
    assert!(checked > 100, "{checked}");
    moved.sort_by(f64::total_cmp);
    let median = moved[moved.len() / 2];
    eprintln!(
        "phugoid moved by dropping M_wdot g sin(gamma0) theta, |gamma0| >= 5 deg: median {median:e}, least {:e}",
        moved[0]
    );
    assert!(median > 1e-6, "{median:e}");
}
