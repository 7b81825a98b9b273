//! An independent check of the generic path (the reference of the structured solver) against faer's
//! dense eigen-decomposition (`Mat::eigen`, eigenvalues and eigenvectors) on generated airplanes:
//! eigenvalues within 1e-10 relative of faer's (plus `10 eps |A|` for roots near zero), eigenvector residuals of both below 1e-12 |A|.
//!
//! faer is given the balanced matrix (`exact::generic::balance`: a diagonal similarity by powers of two,
//! exact in floating point, so the same eigenvalues). On the raw matrix faer's phugoid roots are off by up
//! to a few 1e-10 relative (e.g. 1.5e-10 on a transport of seed 21, where the generic path and 50-digit
//! mpmath agree to 1e-14), the same effect that made the generic path balance first; that figure is
//! printed, not asserted.

use phugoid_core::exact;
use phugoid_core::system::{relative_residual, system_matrix, Eigenvector};
use phugoid_core::Complex64;

#[test]
fn generic_path_agrees_with_faer() {
    let (mut worst, mut worst_raw) = (0.0f64, 0.0f64);
    for d in phugoid_suite::derivatives(21, 1500) {
        let g = exact::solve_generic(&d).unwrap();
        let a = system_matrix(&d);
        let mut ab = a;
        exact::generic::balance(&mut ab);
        let m = faer::Mat::<f64>::from_fn(6, 6, |i, j| ab[(i, j)]);
        let raw = faer::Mat::<f64>::from_fn(6, 6, |i, j| a[(i, j)]).eigenvalues();
        let eig = m.eigen().unwrap();
        let (s, u) = (eig.S(), eig.U());
        let values: Vec<Complex64> = (0..6).map(|k| Complex64::new(s[k].re, s[k].im)).collect();
        for mode in [g.phugoid, g.short_period] {
            for z in mode.roots.both() {
                let (k, e) = values
                    .iter()
                    .enumerate()
                    .map(|(k, v)| (k, (z - v).norm()))
                    .min_by(|a, b| a.1.total_cmp(&b.1))
                    .unwrap();
                worst = worst.max(e / z.norm());
                // Relative 1e-10; for a root near zero (a real phugoid root at neutral stability, 1e-6
                // and below) no 6x6 solver does better than its backward error, a few eps |A|.
                let floor = 10.0 * f64::EPSILON * a.norm();
                assert!(
                    e < 1e-10 * z.norm() + floor,
                    "{d:?}: generic {z} vs faer {}",
                    values[k]
                );
                // faer's own vector for that eigenvalue satisfies A v = lambda v (balanced A).
                let v = Eigenvector::from_fn(|i, _| Complex64::new(u[(i, k)].re, u[(i, k)].im));
                assert!(relative_residual(&ab, values[k], &v) < 1e-12);
                if let Ok(raw) = &raw {
                    let e = raw
                        .iter()
                        .map(|v| (z - Complex64::new(v.re, v.im)).norm() / z.norm())
                        .fold(f64::INFINITY, f64::min);
                    worst_raw = worst_raw.max(e);
                }
            }
            let v = mode.eigenvector.unwrap();
            let r = relative_residual(&a, mode.roots.dominant(), &v);
            assert!(r < 1e-12, "{d:?}: generic residual {r:e}");
        }
    }
    eprintln!(
        "worst relative eigenvalue difference generic vs faer {worst:e} (faer on the raw matrix: \
         {worst_raw:e})"
    );
}
