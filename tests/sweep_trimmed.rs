//! The paper's Discussion as a sweep: a trimmed airplane with a drag polar against airspeed. Checked
//! against Eqs. (41), (44), (46), (47) written out here, against `damping::drag_polar_split`, and the
//! divergence speed against nalgebra's eigenvalues of Eq. (1).

use nalgebra::Matrix6;
use num_complex::Complex64;
use phugoid_core::case::{DragPolar, FlightCondition};
use phugoid_core::damping::drag_polar_split;
use phugoid_core::sweep::{discussion, figures::discussion_case, Event, SweepTable};
use phugoid_core::units::{KilogramsPerCubicMeter, MetersPerSecond};
use phugoid_core::{LiftDrag, Method};
use std::f64::consts::PI;

/// Sea-level density of the 1976 standard from its defining constants, rho0 = P0 / (R T0) with
/// R = R* / M0 = 8314.32 / 28.9644 J/(kg K) (printed as 1.2250 kg/m^3).
const RHO: f64 = 101_325.0 / (8314.32 / 28.9644 * 288.15);

struct Plane {
    m: f64,
    s: f64,
    c: f64,
    iyy: f64,
    g: f64,
    cl_a: f64,
    cm_a: f64,
    cm_q: f64,
    polar: DragPolar,
}

fn plane() -> Plane {
    let spec = discussion_case();
    let LiftDrag::Polar { polar, cl: None } = spec.lift_drag else {
        panic!("the Discussion case is trimmed with a polar")
    };
    Plane {
        m: spec.airplane.mass.0,
        s: spec.airplane.wing_area.0,
        c: spec.airplane.chord.0,
        iyy: spec.airplane.iyy.0,
        g: spec.gravity.0,
        cl_a: spec.cl_alpha,
        cm_a: spec.cm_alpha,
        cm_q: spec.cm_q,
        polar,
    }
}

impl Plane {
    fn q(&self, v: f64) -> f64 {
        0.5 * RHO * v * v
    }
    fn cl(&self, v: f64) -> f64 {
        self.m * self.g / (self.q(v) * self.s)
    }
    fn induced(&self) -> f64 {
        1.0 / (PI * self.polar.oswald * self.polar.aspect_ratio)
    }
    fn cd(&self, v: f64) -> f64 {
        self.polar.cd0 + self.cl(v).powi(2) * self.induced()
    }
    /// Eq. (41).
    fn drag_damping(&self, v: f64) -> f64 {
        let qs = self.q(v) * self.s;
        let w = self.m * self.g;
        (self.g / v)
            * (self.polar.cd0 * qs / w
                + w / (PI * self.polar.oswald * self.polar.aspect_ratio * qs))
    }
    fn mass(&self) -> f64 {
        4.0 * self.m / (RHO * self.s * self.c)
    }
    fn inertia(&self) -> f64 {
        8.0 * self.iyy / (RHO * self.s * self.c.powi(3))
    }
    fn cz_a(&self, v: f64) -> f64 {
        -self.cl_a - self.cd(v)
    }
    fn den(&self, v: f64) -> f64 {
        self.mass() * self.cm_a - self.cz_a(v) * self.cm_q
    }
    /// The C_L-dependent factor of Eq. (46) beyond 1/V0^3.
    fn pitch_factor(&self, v: f64) -> f64 {
        self.cm_q / self.den(v)
    }
    /// Eq. (46).
    fn pitch_damping(&self, v: f64) -> f64 {
        self.m * self.g * self.g / (0.5 * RHO * v.powi(3) * self.s)
            * (1.0 - 2.0 * self.cl_a * self.induced())
            * self.pitch_factor(v)
    }
    /// The C_L-dependent factor of Eq. (47) beyond 1/V0^3.
    fn phase_factor(&self, v: f64) -> f64 {
        let rs = self.mass() * self.cm_a / self.den(v);
        rs * (self.inertia() * self.cz_a(v) + self.mass() * self.cm_q) / self.den(v)
    }
    /// Eq. (47).
    fn phase_damping(&self, v: f64) -> f64 {
        -self.g * self.g * self.c / (2.0 * v.powi(3)) * self.phase_factor(v)
    }
    /// Eq. (4) and the eigenvalues of Eq. (1) by nalgebra: the phugoid root of the upper half-plane.
    fn exact_phugoid(&self, v: f64) -> Complex64 {
        let k = RHO * self.s * self.c / (2.0 * self.m);
        let km = RHO * self.s * self.c.powi(3) / (8.0 * self.iyy);
        let (cl, cd) = (self.cl(v), self.cd(v));
        let cd_a = 2.0 * self.cl_a * cl * self.induced();
        let (rx, rz, rg) = (-k * cd, -k * cl, self.g * self.c / (2.0 * v * v));
        let (rxa, rza) = (k * (cl - cd_a) / 2.0, k * (-self.cl_a - cd) / 2.0);
        let (rma, rmq) = (km * self.cm_a, km * self.cm_q);
        #[rustfmt::skip]
        let a = Matrix6::new(
            rx, rxa, 0.0, 0.0, 0.0, -rg,
            rz, rza, 1.0, 0.0, 0.0, 0.0,
            0.0, rma, rmq, 0.0, 0.0, 0.0,
            1.0, 0.0, 0.0, 0.0, 0.0, 0.0,
            0.0, 1.0, 0.0, 0.0, 0.0, -1.0,
            0.0, 0.0, 1.0, 0.0, 0.0, 0.0,
        );
        let mut ev: Vec<Complex64> = a.complex_eigenvalues().iter().copied().collect();
        ev.sort_by(|x, y| x.norm().total_cmp(&y.norm()));
        Complex64::new(ev[2].re, ev[2].im.abs())
    }
}

fn col<'a>(t: &'a SweepTable, name: &str) -> &'a [f64] {
    t.values(name).unwrap_or_else(|| panic!("no column {name}"))
}

fn rel(got: f64, want: f64) -> f64 {
    ((got - want) / want).abs()
}

#[test]
fn trim_and_polar_recomputed_at_every_point() {
    let p = plane();
    let t = discussion().run().unwrap();
    assert!(t.failures.is_empty());
    for (i, &v) in col(&t, "airspeed").iter().enumerate() {
        assert!(rel(col(&t, "point_density")[i], RHO) < 1e-12);
        assert!(
            rel(col(&t, "point_density")[i], 1.2250) < 5e-5,
            "the printed table value"
        );
        assert!(rel(col(&t, "point_cl")[i], p.cl(v)) < 1e-6, "C_L at {}", v);
        assert!(
            rel(col(&t, "point_cd")[i], p.cd(v)) < 1e-6,
            "C_D at {}: {} vs {}",
            v,
            col(&t, "point_cd")[i],
            p.cd(v)
        );
        let cd_a = 2.0 * p.cl_a * p.cl(v) * p.induced();
        assert!(
            rel(col(&t, "point_cd_alpha")[i], cd_a) < 1e-6,
            "Eq. 44 at {}",
            v
        );
    }
}

#[test]
fn drag_damping_has_a_minimum_at_an_intermediate_speed() {
    let p = plane();
    let t = discussion().run().unwrap();
    let v = col(&t, "airspeed");
    let drag = col(&t, "damping_drag_per_s");
    for i in 0..t.len() {
        assert!(
            rel(drag[i], p.drag_damping(v[i])) < 1e-6,
            "Eq. 41 at {}",
            v[i]
        );
    }
    let argmin = (0..t.len())
        .min_by(|a, b| drag[*a].total_cmp(&drag[*b]))
        .unwrap();
    assert!(
        argmin > 0 && argmin < t.len() - 1,
        "minimum at an end: {}",
        v[argmin]
    );
    // Eq. (41) is g (a V0 + b / V0^3) with a, b constant: least where a = 3 b / V0^4, i.e. where the
    // parasitic term C_Dp/C_L is three times the induced one C_L/(pi e R_A): C_L^2 = pi e R_A C_Dp / 3.
    let cl_min = (PI * p.polar.oswald * p.polar.aspect_ratio * p.polar.cd0 / 3.0).sqrt();
    let v_min = (2.0 * p.m * p.g / (RHO * p.s * cl_min)).sqrt();
    assert!(
        (v[argmin] - v_min).abs() <= 1.0,
        "grid minimum {} vs {v_min}",
        v[argmin]
    );
}

#[test]
fn pitch_and_phase_damping_scale_as_one_over_v_cubed() {
    let p = plane();
    let t = discussion().run().unwrap();
    let v = col(&t, "airspeed");
    let pitch = col(&t, "damping_pitch_per_s");
    let phase = col(&t, "damping_phase_per_s");
    for i in 0..t.len() {
        assert!(
            rel(pitch[i], p.pitch_damping(v[i])) < 1e-9,
            "Eq. 46 at {}",
            v[i]
        );
        assert!(
            rel(phase[i], p.phase_damping(v[i])) < 1e-9,
            "Eq. 47 at {}",
            v[i]
        );
    }
    // Between 40 and 80 m/s: (80/40)^3 times the ratio of the C_L-dependent factors.
    let at = |x: f64| v.iter().position(|y| *y == x).unwrap();
    let (i1, i2) = (at(40.0), at(80.0));
    let cube = (80.0f64 / 40.0).powi(3);
    let want_pitch = cube * p.pitch_factor(40.0) / p.pitch_factor(80.0);
    let want_phase = cube * p.phase_factor(40.0) / p.phase_factor(80.0);
    assert!(rel(pitch[i1] / pitch[i2], want_pitch) < 1e-9);
    assert!(rel(phase[i1] / phase[i2], want_phase) < 1e-9);
    // The factors vary little with C_L, so the ratio is close to the cube itself.
    assert!(rel(pitch[i1] / pitch[i2], cube) < 0.05);
    assert!(rel(phase[i1] / phase[i2], cube) < 0.05);
    // Phase damping is negative throughout (statically stable airplane) and pitch damping positive here.
    assert!(phase.iter().all(|x| *x < 0.0) && pitch.iter().all(|x| *x > 0.0));
}

#[test]
fn drag_polar_split_equals_the_derivative_based_split() {
    let spec = discussion_case();
    let LiftDrag::Polar { polar, .. } = spec.lift_drag else {
        panic!()
    };
    let t = discussion().run().unwrap();
    for (i, &v) in col(&t, "airspeed").iter().enumerate() {
        let condition = FlightCondition {
            airspeed: MetersPerSecond(v),
            density: KilogramsPerCubicMeter(col(&t, "point_density")[i]),
            gravity: spec.gravity,
        };
        let split = drag_polar_split(
            &spec.airplane,
            &condition,
            &polar,
            spec.cl_alpha,
            spec.cm_alpha,
            spec.cm_q,
        );
        assert!(rel(split.drag.0, col(&t, "damping_drag_per_s")[i]) < 1e-12);
        assert!(rel(split.pitch.0, col(&t, "damping_pitch_per_s")[i]) < 1e-12);
        assert!(rel(split.phase.0, col(&t, "damping_phase_per_s")[i]) < 1e-12);
        let total = split.drag.0 + split.pitch.0 + split.phase.0;
        assert!(rel(total, col(&t, "damping_total_per_s")[i]) < 1e-12);
    }
}

#[test]
fn phugoid_turns_divergent_at_low_speed() {
    let p = plane();
    let sweep = discussion().build().unwrap();
    let t = sweep.evaluate().unwrap();
    let divergent = col(&t, "exact_divergent");
    assert_eq!(divergent[0], 1.0, "divergent at 25 m/s");
    assert_eq!(divergent[t.len() - 1], 0.0, "convergent at 120 m/s");
    let crossings = sweep.crossings(Event::Divergence).unwrap();
    let exact: Vec<_> = crossings
        .iter()
        .filter(|c| c.method == Method::Exact)
        .collect();
    assert_eq!(exact.len(), 1, "{crossings:?}");
    let c = exact[0];
    assert!(
        !c.entering,
        "going up in speed the phugoid becomes convergent"
    );
    assert!(c.between[0] <= c.value && c.value <= c.between[1]);
    // At the refined speed the exact real part is zero to the bisection's precision; on either side it
    // has the signs reported.
    let rg = p.g * p.c / (2.0 * c.value * c.value);
    assert!(p.exact_phugoid(c.value).re.abs() < 1e-9 * rg);
    assert!(p.exact_phugoid(c.value * 0.999).re > 0.0);
    assert!(p.exact_phugoid(c.value * 1.001).re < 0.0);
    // The Phillips approximations find it within 1% (Eq. 38 is what the Discussion reasons with); Eq. (11)
    // never predicts it.
    for m in [Method::Phillips, Method::PhillipsLevel] {
        let found = crossings.iter().find(|x| x.method == m).unwrap();
        assert!(
            rel(found.value, c.value) < 0.01,
            "{m}: {} vs {}",
            found.value,
            c.value
        );
    }
    assert!(!crossings.iter().any(|x| x.method == Method::Classic));
}
