//! The sensitivities Phillips' closed forms predict: `phillips` (Eq. 34), `phillips_level` (Eq. 38) and
//! `phillips_full` (Eq. 34 with the full model's ratios, `docs/phillips-full.md`), each differentiated
//! exactly on dual numbers along every input of the case (through the same chain rule as the exact
//! sensitivities), so that a designer sees whether the approximation also tells *what to change*.
//!
//! All are `lambda = re ± sqrt(disc)` (upper root `re + i sqrt(-disc)` where `disc < 0`), with
//! (`R_s`, `R_d`, `R_p` of Eqs. 35-37, or their full-model forms, Eqs. 35'-37')
//!
//! ```text
//! Eq. (34): re = (R_z/2) [(R_x/R_z) + R_d - R_p],   disc = -(R_z/2)^2 [-(4 R_g/R_z) R_s - ((R_x/R_z) + R_d)^2]
//! Eq. (38): re = R_g [-(C_D/C_L) - R_d + R_p],       disc = -R_g^2 [2 R_s - ((C_D/C_L) + R_d)^2]
//! ```
//!
//! evaluated on the derivatives the approximations are evaluated on ([`crate::Model::effective`]: R_x, R_z,
//! R_M with their speed parts; in `phillips` and `phillips_level` the full model's other terms do not
//! enter, in `phillips_full` they do, through [`crate::longitudinal::phillips_full::ratios`]' formulas
//! written here without their shortcuts for zero terms, which would drop a derivative along a term that
//! is zero). A test holds the dual values to [`crate::approx::phillips`]'s and
//! [`crate::longitudinal::phillips_full`]'s.

use super::dual::Dual;
use super::eigen::GRADIENT_LEN;
use super::inputs::InputDerivatives;
use super::mode::PairDerivative;
use super::{is_double_root, ModeSensitivities, Sensitivity};
use crate::approx::Method;
use crate::longitudinal::derivatives::sin_cos;
use crate::Model;
use num_complex::Complex64;

/// The approximations whose sensitivities are reported.
pub const METHODS: [Method; 3] = [
    Method::Phillips,
    Method::PhillipsLevel,
    Method::PhillipsFull,
];

/// Eqs. (35)-(37) on duals: `(R_s, R_d, R_p)`, `None` where `R_M,alpha - R_z,alpha R_M,q = 0`.
fn ratios(r: &[Dual; 8]) -> Option<(Dual, Dual, Dual)> {
    let [_, _, _, rg, rx_alpha, rz_alpha, rm_alpha, rm_q] = *r;
    let den = rm_alpha - rz_alpha * rm_q;
    if den.v == 0.0 || !den.v.is_finite() {
        return None;
    }
    let rs = rm_alpha / den;
    Some((rs, rx_alpha * rm_q / den, rg * rs * (rz_alpha + rm_q) / den))
}

/// Eqs. (35')-(37') on duals (`docs/phillips-full.md`; [`crate::longitudinal::phillips_full::ratios`]):
/// `(R_s, R_d, R_p)` of the effective eight `r`, the full model's terms `e` (in the order of
/// [`crate::longitudinal::FullDerivatives::EXTRA_NAMES`]) and the climb's `(sin, cos)`; `None` where
/// `(1 + R_z,q) R_M,alpha - R_z,alpha R_M,q = 0` or `R_z = 0`.
fn full_ratios(r: &[Dual; 8], e: &[Dual; 8], sin: Dual, cos: Dual) -> Option<(Dual, Dual, Dual)> {
    let [rx, rz, _, rg, rx_alpha, rz_alpha, rm_alpha, rm_q] = *r;
    let [_, _, rm_u, rx_q, rz_q, rz_alpha_dot, rm_alpha_dot, _] = *e;
    let one = Dual::c(1.0);
    let z = one + rz_q;
    let m = one - rz_alpha_dot;
    let den = z * rm_alpha - rz_alpha * rm_q;
    if den.v == 0.0 || !den.v.is_finite() || rz.v == 0.0 {
        return None;
    }
    let s = rz_alpha + m * rm_q + z * rm_alpha_dot;
    let climb = cos - (rx / rz) * sin;
    let stability =
        climb * (rm_alpha / den) - rm_u * (cos * rz_alpha - sin * rx_alpha) / (rz * den);
    let pitch = rx_alpha * rm_q
        + rm_alpha * (rg * sin / rz - rx_q)
        + rm_u * (rx_q * rz_alpha - z * rx_alpha) / rz;
    let speed_phase = -(rg * (m * cos * rm_u / rz));
    let phase = rg * stability * s - rg * climb * rm_alpha_dot;
    Some((stability, pitch / den, (phase + speed_phase) / den))
}

/// A point's derivatives on duals: the effective eight, the full model's eight terms, the climb's sine
/// and cosine, and C_D/C_L where the case has it.
struct Point {
    r: [Dual; 8],
    e: [Dual; 8],
    sin: Dual,
    cos: Dual,
    cd_over_cl: Option<Dual>,
}

/// Eq. (34) on duals with the ratios `(R_s, R_d, R_p)`: `(re, disc)`, `None` where `R_z = 0`.
fn eq34(r: &[Dual; 8], (rs, rd, rp): (Dual, Dual, Dual)) -> Option<(Dual, Dual)> {
    let [rx, rz, _, rg, ..] = *r;
    if rz.v == 0.0 {
        return None;
    }
    let h = 0.5 * rz;
    let x = rx / rz + rd;
    let under = -((4.0 * rg / rz) * rs) - x * x;
    Some((h * (x - rp), -(h * h * under)))
}

/// `(re, disc)` of `method` on duals, `None` where it does not apply.
fn closed_form(method: Method, p: &Point) -> Option<(Dual, Dual)> {
    let r = &p.r;
    match method {
        Method::Phillips => eq34(r, ratios(r)?),
        Method::PhillipsLevel => {
            let (rs, rd, rp) = ratios(r)?;
            let rg = r[3];
            let x = p.cd_over_cl? + rd;
            Some((rg * (-x + rp), -(rg * rg * (2.0 * rs - x * x))))
        }
        Method::PhillipsFull => eq34(r, full_ratios(r, &p.e, p.sin, p.cos)?),
        _ => None,
    }
}

/// The pair `[l1, l2]` (governing first) and its derivatives from `re ± sqrt(disc)`.
fn pair_of(re: Dual, disc: Dual) -> ([Complex64; 2], [Complex64; 2]) {
    if disc.v < 0.0 {
        let s = (-disc.v).sqrt();
        let ds = -disc.d / (2.0 * s);
        let l = Complex64::new(re.v, s);
        let dl = Complex64::new(re.d, ds);
        ([l, l.conj()], [dl, dl.conj()])
    } else {
        let s = disc.v.sqrt();
        let ds = disc.d / (2.0 * s);
        (
            [Complex64::new(re.v + s, 0.0), Complex64::new(re.v - s, 0.0)],
            [
                Complex64::new(re.d + ds, 0.0),
                Complex64::new(re.d - ds, 0.0),
            ],
        )
    }
}

/// The point of `model` on duals along the direction `d` of the sixteen derivatives (the order of
/// [`super::gradient_names`]) and `dcd` of C_D/C_L: the effective R_x, R_z, R_M move with their speed
/// parts too, the climb's sine and cosine with the climb angle.
fn point_of(model: &Model, d: &[f64; GRADIENT_LEN], dcd: f64) -> Point {
    let eff = model.effective();
    let values = eff.derivatives.to_array();
    let extras = model.extras;
    let (sin, cos) = sin_cos(extras[7]);
    let dual = |v: f64, d: f64| Dual { v, d };
    Point {
        r: std::array::from_fn(|k| dual(values[k], d[k] + if k < 3 { d[8 + k] } else { 0.0 })),
        e: std::array::from_fn(|k| dual(extras[k], d[8 + k])),
        sin: dual(sin, d[15] * cos),
        cos: dual(cos, -d[15] * sin),
        cd_over_cl: eff.cd_over_cl.map(|v| dual(v, dcd)),
    }
}

/// What `method` predicts at one point: its phugoid's governing root (upper half-plane, or the larger
/// real root), per unit tau, and `d lambda / d R` along the sixteen derivatives (the order of
/// [`super::gradient_names`]; C_D/C_L held), `None` at or near a double root (no derivative there).
/// `None` where the method does not apply (or is not one of [`METHODS`]).
pub fn phugoid_gradient(
    method: Method,
    model: &Model,
) -> Option<(Complex64, Option<[Complex64; GRADIENT_LEN]>)> {
    if !METHODS.contains(&method) {
        return None;
    }
    let (re, disc) = closed_form(method, &point_of(model, &[0.0; GRADIENT_LEN], 0.0))?;
    let (l, _) = pair_of(re, disc);
    if is_double_root((l[0] - l[1]).norm() / l[0].norm()) {
        return Some((l[0], None));
    }
    let mut grad = [Complex64::new(0.0, 0.0); GRADIENT_LEN];
    for (k, g) in grad.iter_mut().enumerate() {
        let mut d = [0.0; GRADIENT_LEN];
        d[k] = 1.0;
        let (re, disc) = closed_form(method, &point_of(model, &d, 0.0))?;
        *g = pair_of(re, disc).1[0];
    }
    Some((l[0], Some(grad)))
}

/// The phugoid sensitivities `method` predicts for every input, `None` where the method does not apply
/// (or needs C_D/C_L the case does not have).
pub(crate) fn phugoid(
    method: Method,
    model: &Model,
    inputs: &[InputDerivatives],
) -> Option<ModeSensitivities> {
    let rate = model.scales.map(|s| s.rate_factor());
    let point = |input: Option<&InputDerivatives>| match input {
        None => point_of(model, &[0.0; GRADIENT_LEN], 0.0),
        Some(i) => point_of(model, &i.derivatives, i.cd_over_cl),
    };
    let (re, disc) = closed_form(method, &point(None))?;
    let (l, _) = pair_of(re, disc);
    let distance = (l[0] - l[1]).norm() / l[0].norm();
    let unbounded = is_double_root(distance);
    let list = inputs
        .iter()
        .map(|input| {
            let s = match closed_form(method, &point(Some(input))) {
                Some((re, disc)) if !unbounded => {
                    let (l, dl) = pair_of(re, disc);
                    Sensitivity::Bounded(
                        PairDerivative {
                            l,
                            dl,
                            rate: rate.map(|f| (f, input.rate_factor)),
                            value: input.value,
                        }
                        .characteristics(),
                    )
                }
                _ => Sensitivity::Unbounded {
                    double_root_distance: distance,
                },
            };
            (input.key, s)
        })
        .collect();
    Some(ModeSensitivities {
        double_root_distance: distance,
        condition_number: None,
        inputs: list,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::approx::{estimate_roots, NotApplicable};
    use crate::Roots;

    /// The dual evaluation's values are the methods' own roots (`approx::phillips`, Eqs. 34 and 38;
    /// `longitudinal::phillips_full`), on the paper's airplane and on a full-model one in a climb with
    /// every new term non-zero.
    #[test]
    fn values_are_the_closed_forms() {
        let mut full = Model::paper();
        full.extras = [-2e-4, -3e-4, 1e-5, -1e-4, -4e-3, -2e-3, -3e-3, 0.1];
        let mut checked = 0;
        for model in [Model::paper(), full] {
            for method in METHODS {
                let want: Result<Roots, NotApplicable> = estimate_roots(method, &model);
                let Ok(Roots::Oscillatory(w)) = want else {
                    panic!("{method:?}: an oscillatory phugoid here")
                };
                let (re, disc) =
                    closed_form(method, &point_of(&model, &[0.0; GRADIENT_LEN], 0.0)).unwrap();
                let (l, _) = pair_of(re, disc);
                // The same formulas, some without the closed form's shortcuts for zero terms.
                assert!(
                    (l[0] - w.0).norm() <= 1e-14 * w.0.norm(),
                    "{method:?} {} {}",
                    l[0],
                    w.0
                );
                checked += 1;
            }
        }
        assert_eq!(checked, 6);
    }
}
