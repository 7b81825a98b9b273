//! The paper's Figures 1-3 as sweeps, checked at sampled points against the paper's formulas written out
//! here (Eq. 4, Eq. 11, Eqs. 35-38) and against the eigenvalues of Eq. (1) from nalgebra directly.

use nalgebra::Matrix6;
use num_complex::Complex64;
use phugoid_core::sweep::{figure, Event, Parameter, SweepTable};
use phugoid_core::Method;

/// The Results airplane in SI, written out independently of `Case::mechanics_of_flight`.
struct Airplane {
    rho: f64,
    s: f64,
    c: f64,
    m: f64,
    iyy: f64,
    v: f64,
    g: f64,
    cl: f64,
    cd: f64,
    cl_a: f64,
    cd_a: f64,
    cm_a: f64,
    cm_q: f64,
}

fn example() -> Airplane {
    let ft: f64 = 0.3048;
    let lbf = 4.448_221_615_260_5;
    let slug = lbf / ft;
    let g = 9.80665;
    Airplane {
        rho: 0.002377 * slug / ft.powi(3),
        s: 185.0 * ft * ft,
        c: 185.0 / 33.0 * ft,
        m: 2800.0 * lbf / g,
        iyy: 3000.0 * slug * ft * ft,
        v: 180.0 * ft,
        g,
        cl: 0.393,
        cd: 0.050,
        cl_a: 4.40,
        cd_a: 0.35,
        cm_a: -0.68,
        cm_q: -9.95,
    }
}

/// Eq. (4) without thrust: [rx, rz, rm, rg, rx_alpha, rz_alpha, rm_alpha, rm_q].
fn eq4(a: &Airplane) -> [f64; 8] {
    let k = a.rho * a.s * a.c / (2.0 * a.m);
    let km = a.rho * a.s * a.c.powi(3) / (8.0 * a.iyy);
    [
        -k * a.cd,
        -k * a.cl,
        0.0,
        a.g * a.c / (2.0 * a.v * a.v),
        k * (a.cl - a.cd_a) / 2.0,
        k * (-a.cl_a - a.cd) / 2.0,
        km * a.cm_a,
        km * a.cm_q,
    ]
}

/// The phugoid eigenvalue (upper half-plane) of Eq. (1) by nalgebra: the complex root of smallest modulus
/// that is not a rigid-body zero. `None` when the phugoid pair is real.
fn exact_phugoid(r: [f64; 8]) -> Option<Complex64> {
    let [rx, rz, rm, rg, rxa, rza, rma, rmq] = r;
    #[rustfmt::skip]
    let a = Matrix6::new(
        rx, rxa, 0.0, 0.0, 0.0, -rg,
        rz, rza, 1.0, 0.0, 0.0, 0.0,
        rm, rma, rmq, 0.0, 0.0, 0.0,
        1.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 1.0, 0.0, 0.0, 0.0, -1.0,
        0.0, 0.0, 1.0, 0.0, 0.0, 0.0,
    );
    let mut ev: Vec<Complex64> = a.complex_eigenvalues().iter().copied().collect();
    ev.sort_by(|x, y| x.norm().total_cmp(&y.norm()));
    let dynamic = &ev[2..];
    // Real phugoid: the two smallest dynamic roots are real.
    let smallest = dynamic[0];
    if smallest.im.abs() < 1e-12 {
        return None;
    }
    Some(Complex64::new(smallest.re, smallest.im.abs()))
}

/// Eq. (11): lambda = R_g [-C_D/C_L ± i sqrt(2 - (C_D/C_L)^2)].
fn eq11(r: [f64; 8], cd_over_cl: f64) -> Complex64 {
    let rg = r[3];
    Complex64::new(
        -rg * cd_over_cl,
        rg * (2.0 - cd_over_cl * cd_over_cl).sqrt(),
    )
}

/// Eq. (38) with Eqs. (35)-(37).
fn eq38(r: [f64; 8], cd_over_cl: f64) -> Complex64 {
    let [_, _, _, rg, rxa, rza, rma, rmq] = r;
    let den = rma - rza * rmq;
    let rs = rma / den;
    let rd = rxa * rmq / den;
    let rp = rg * rs * (rza + rmq) / den;
    let disc = 2.0 * rs - (cd_over_cl + rd).powi(2);
    Complex64::new(rg * (-cd_over_cl - rd + rp), rg * disc.sqrt())
}

fn cell(table: &SweepTable, name: &str, i: usize) -> f64 {
    table
        .values(name)
        .unwrap_or_else(|| panic!("no column {name}"))[i]
}

fn close(what: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got:e}, expected {want:e} (tolerance {tol:e})"
    );
}

/// Check a figure table at every 10th point against the formulas above, with `set` applying the swept
/// value to the independent airplane.
fn check_against_formulas(n: u32, set: impl Fn(&mut Airplane, f64)) -> SweepTable {
    let spec = figure(n).unwrap();
    let table = spec.run().unwrap();
    assert!(table.failures.is_empty(), "{:?}", table.failures);
    let name = spec.axes[0].parameter.name();
    for i in (0..table.len()).step_by(10) {
        let x = cell(&table, name, i);
        let mut a = example();
        set(&mut a, x);
        let r = eq4(&a);
        let cdcl = a.cd / a.cl;
        let scale = r[3]; // eigenvalues are of order R_g
        let e11 = eq11(r, cdcl);
        close(
            &format!("fig {n} classic_re at {x}"),
            cell(&table, "classic_re", i),
            e11.re,
            1e-12 * scale,
        );
        close(
            &format!("fig {n} classic_im at {x}"),
            cell(&table, "classic_im", i),
            e11.im,
            1e-12 * scale,
        );
        let e38 = eq38(r, cdcl);
        if e38.im.is_nan() {
            assert!(cell(&table, "phillips_level_im", i).is_nan());
            assert_eq!(cell(&table, "phillips_level_oscillatory", i), 0.0);
        } else {
            close(
                &format!("fig {n} eq38 re at {x}"),
                cell(&table, "phillips_level_re", i),
                e38.re,
                1e-12 * scale,
            );
            close(
                &format!("fig {n} eq38 im at {x}"),
                cell(&table, "phillips_level_im", i),
                e38.im,
                1e-12 * scale,
            );
        }
        match exact_phugoid(r) {
            Some(e) => {
                close(
                    &format!("fig {n} exact re at {x}"),
                    cell(&table, "exact_re", i),
                    e.re,
                    1e-9 * scale,
                );
                close(
                    &format!("fig {n} exact im at {x}"),
                    cell(&table, "exact_im", i),
                    e.im,
                    1e-9 * scale,
                );
                assert_eq!(cell(&table, "exact_oscillatory", i), 1.0);
            }
            None => {
                assert!(
                    cell(&table, "exact_re", i).is_nan(),
                    "fig {n} at {x}: exact should be real"
                );
                assert_eq!(cell(&table, "exact_oscillatory", i), 0.0);
            }
        }
    }
    table
}

#[test]
fn figure_1_pitch_stability() {
    let table = check_against_formulas(1, |a, x| a.cm_a = x);
    let cm: Vec<f64> = table.values("cm_alpha").unwrap().to_vec();
    let (re, im) = (
        table.values("exact_re").unwrap(),
        table.values("exact_im").unwrap(),
    );
    let (c_re, c_im) = (
        table.values("classic_re").unwrap(),
        table.values("classic_im").unwrap(),
    );
    let (p_re, p_im) = (
        table.values("phillips_level_re").unwrap(),
        table.values("phillips_level_im").unwrap(),
    );
    let last = table.len() - 1;
    // Eq. (11) does not depend on C_M,alpha: a constant.
    assert!(c_re.iter().all(|x| *x == c_re[0]) && c_im.iter().all(|x| *x == c_im[0]));
    // ... and the exact root approaches it as C_M,alpha grows: the error falls monotonically over the
    // stable end of the range and is within 2% at C_M,alpha = -10.
    let err = |i: usize| (Complex64::new(re[i], im[i]) - Complex64::new(c_re[i], c_im[i])).norm();
    let e0 = err(last);
    assert!(e0 < 0.02 * Complex64::new(c_re[0], c_im[0]).norm(), "{e0}");
    for i in (last - 60)..last {
        assert!(
            err(i + 1) < err(i),
            "Eq. (11) not approached at {}",
            cm[i + 1]
        );
    }
    // Eq. (38) tracks the exact root wherever both are oscillatory: within 1% of the root's scale
    // |Eq. 11| everywhere (near the transition to real roots the frequency itself goes to zero, so a
    // relative error there says nothing), and from C_M,alpha = -0.05 on, frequency within 1% and damping
    // within 2% of the exact values.
    let scale = Complex64::new(c_re[0], c_im[0]).norm();
    let mut compared = 0;
    for i in 0..table.len() {
        if im[i].is_nan() || p_im[i].is_nan() {
            continue;
        }
        compared += 1;
        let gap = (Complex64::new(p_re[i], p_im[i]) - Complex64::new(re[i], im[i])).norm();
        assert!(gap <= 0.01 * scale, "Eq. 38 at {}: {gap:e}", cm[i]);
        if cm[i] <= -0.05 {
            assert!(
                (p_im[i] - im[i]).abs() <= 0.01 * im[i],
                "Eq. 38 frequency at {}",
                cm[i]
            );
            assert!(
                (p_re[i] - re[i]).abs() <= 0.02 * re[i].abs(),
                "Eq. 38 damping at {}",
                cm[i]
            );
        }
    }
    assert!(compared > 170, "{compared}");
    // The low-stability region: the exact phugoid is two real roots at the low end, where Eq. (11) still
    // predicts the full frequency; and at moderate stability Eq. (11) overstates the damping by > 40%.
    assert!(im[0].is_nan() && c_im[0] > 0.0039);
    let worst = (0..table.len())
        .filter(|i| !re[*i].is_nan())
        .map(|i| (c_re[i] - re[i]).abs() / re[i].abs())
        .fold(0.0, f64::max);
    assert!(worst > 0.4, "{worst}");
    // The transition to real roots is reported and lies where Eq. (1)'s discriminant changes: real just
    // below the refined value (in magnitude), complex just above.
    let sweep = figure(1).unwrap().build().unwrap();
    let track = sweep.track().unwrap();
    assert_eq!(track.transitions.len(), 1, "{:?}", track.transitions);
    let t = track.transitions[0];
    assert!(t.becomes_oscillatory);
    let at = |x: f64| {
        let mut a = example();
        a.cm_a = x;
        exact_phugoid(eq4(&a))
    };
    assert!(at(t.value * (1.0 - 1e-6)).is_none(), "{}", t.value);
    assert!(at(t.value * (1.0 + 1e-6)).is_some(), "{}", t.value);
    assert!(t.value < t.between[0] && t.value > t.between[1]);
}

#[test]
fn figure_2_lift_to_drag() {
    let table = check_against_formulas(2, |a, x| a.cd = a.cl / x);
    let (re, c_re) = (
        table.values("exact_re").unwrap(),
        table.values("classic_re").unwrap(),
    );
    // Eq. (11) always damps (drag only); the exact phugoid turns divergent at high L/D.
    assert!(c_re.iter().all(|x| *x < 0.0));
    assert!(re[0] < 0.0 && re[table.len() - 1] > 0.0);
    let sweep = figure(2).unwrap().build().unwrap();
    let crossings = sweep.crossings(Event::Divergence).unwrap();
    let exact: Vec<_> = crossings
        .iter()
        .filter(|c| c.method == Method::Exact)
        .collect();
    assert_eq!(exact.len(), 1, "{crossings:?}");
    assert!(exact[0].entering);
    assert!(!crossings.iter().any(|c| c.method == Method::Classic));
    // At the refined L/D the exact real part vanishes (to the bisection tolerance).
    let ld = exact[0].value;
    let mut a = example();
    a.cd = a.cl / ld;
    let r = eq4(&a);
    let e = exact_phugoid(r).unwrap();
    assert!(e.re.abs() < 1e-9 * r[3], "{e}");
    // Eq. (38) predicts the divergence too, within 1% of the exact L/D.
    let eq38 = crossings
        .iter()
        .find(|c| c.method == Method::PhillipsLevel)
        .unwrap();
    assert!(
        (eq38.value - ld).abs() < 0.01 * ld,
        "{} vs {ld}",
        eq38.value
    );
}

#[test]
fn figure_3_pitch_damping() {
    let table = check_against_formulas(3, |a, x| a.cm_q = x);
    let im = table.values("exact_im").unwrap();
    let p_im = table.values("phillips_level_im").unwrap();
    // Frequency falls as pitch damping grows (R_s -> 0) and Eq. (38) follows it within 2%.
    for i in 1..table.len() {
        assert!(im[i] < im[i - 1]);
        assert!((p_im[i] - im[i]).abs() < 0.02 * im[i]);
    }
    assert!(im[table.len() - 1] < 0.2 * im[0]);
}

#[test]
fn figures_are_the_three_parameters_and_default_is_figure_1() {
    use phugoid_core::sweep::default_sweep;
    let params: Vec<Parameter> = (1..=3)
        .map(|n| figure(n).unwrap().axes[0].parameter)
        .collect();
    assert_eq!(
        params,
        [Parameter::CmAlpha, Parameter::LiftToDrag, Parameter::CmQ]
    );
    assert_eq!(default_sweep(), figure(1).unwrap());
    assert!(figure(4).is_err() && figure(0).is_err());
    // Each figure compares exact, Eq. (11) and Eq. (38).
    let sweep = figure(2).unwrap().build().unwrap();
    assert_eq!(
        sweep.methods(),
        [Method::Exact, Method::Classic, Method::PhillipsLevel]
    );
}
