//! Following the phugoid by continuity, and locating where it turns real or divergent.
//!
//! # Continuity
//! At each point the six eigenvalues of Eq. (1) are computed; the two closest to zero are the rigid-body
//! roots (Δξ, Δζ). The remaining four can be split into two pairs in three ways; a split is admissible
//! when each half is a conjugate pair or two real roots (a real quartic's roots pair up so). Among the
//! admissible halves, the phugoid is the one closest to the prediction from the previous points: the
//! previous pair itself after one point, its linear extrapolation after two (when both were of the same
//! kind, complex or real). The distance is `|a - p_a| + |b - p_b|` minimized over the two orderings.
//! The first point is identified by [`crate::exact::identify_modes`] (lower natural frequency).
//!
//! # Crossings
//! Along a one-parameter sweep, a method's phugoid changes class between two neighbouring points when its
//! dominant root's real part changes sign ([`Event::Divergence`]) or when the pair turns from complex to
//! real or back ([`Event::Oscillation`]). The parameter value is then refined by bisection between the two
//! points, re-evaluating the method at each midpoint (for `exact`, the pair followed by continuity from the
//! left end), to a relative width of 1e-12 of the parameter.

use super::{Parameter, Sweep, SweepError};
use crate::approx::estimate_roots;
use crate::error::Error;
use crate::mode::{magnitude, norms, Roots};
use crate::{exact, Derivatives, Method, Model};
use num_complex::Complex64;

/// The exact modes along a one-parameter sweep, followed by continuity.
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    /// The swept parameter.
    pub parameter: Parameter,
    /// Its values.
    pub values: Vec<f64>,
    /// The phugoid pair at each point (`None` where the point could not be evaluated).
    pub phugoid: Vec<Option<Roots>>,
    /// The short-period pair at each point.
    pub short_period: Vec<Option<Roots>>,
    /// Where the tracked phugoid pair turns real or oscillatory.
    pub transitions: Vec<Transition>,
    /// Indices where the tracked branch differs from the lower-frequency pair of
    /// [`crate::exact::identify_modes`] (where the modes' natural frequencies have crossed).
    pub reassigned: Vec<usize>,
}

/// A change of the exact phugoid between real and oscillatory along the track.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transition {
    /// Index of the first point past the change.
    pub index: usize,
    /// The parameter values of the two points around it.
    pub between: [f64; 2],
    /// The value refined by bisection.
    pub value: f64,
    /// True when the pair becomes oscillatory going along the axis, false when it turns real.
    pub becomes_oscillatory: bool,
}

/// Which change of class to locate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Event {
    /// Re of the dominant root changes sign.
    Divergence,
    /// The pair changes between complex and real.
    Oscillation,
}

/// A change of class of one method's phugoid along a one-parameter sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    /// The method.
    pub method: Method,
    /// Which change.
    pub event: Event,
    /// Index of the first point past the change.
    pub index: usize,
    /// The parameter values of the two points around it.
    pub between: [f64; 2],
    /// The parameter value refined by bisection.
    pub value: f64,
    /// True when, going along the axis, the phugoid becomes divergent (Divergence) or oscillatory
    /// (Oscillation); false for the reverse.
    pub entering: bool,
}

/// The four dynamic roots (the six without the two of smallest magnitude), with their magnitudes.
fn dynamic(ev: &[Complex64; 6]) -> ([Complex64; 4], [f64; 4]) {
    let (sorted, norms) = exact::generic::sorted_with_norms(ev);
    (
        [sorted[2], sorted[3], sorted[4], sorted[5]],
        [norms[2], norms[3], norms[4], norms[5]],
    )
}

/// `(a, b)` is a conjugate pair or two real roots, to `tol`. The conjugate test's magnitude
/// `|a - conj(b)|` is at least the larger of its parts' magnitudes, so it is computed only when both parts
/// are within `tol` ([`magnitude`]: without `hypot` for an exact conjugate pair, whose difference is zero).
fn admissible(a: Complex64, b: Complex64, tol: f64) -> bool {
    let real = a.im.abs() <= tol && b.im.abs() <= tol;
    if real {
        return true;
    }
    let d = a - b.conj();
    d.re.abs() <= tol && d.im.abs() <= tol && magnitude(d) <= tol
}

/// A value at most `(z - w).norm()` as computed: a magnitude is at least its larger part's.
fn norm_below(z: Complex64, w: Complex64) -> f64 {
    let d = z - w;
    d.re.abs().max(d.im.abs())
}

/// `|a - p_a| + |b - p_b|` minimized over the two orderings, when it may be below `bound` (`None` when
/// it certainly is not). Each sum is bounded below by the sum of its terms' lower bounds ([`norm_below`];
/// rounding is monotone), so a candidate or an ordering is dropped only when its exact distance could not
/// be smaller: the distances compared are those of the full computation, bit for bit.
fn distance(pair: [Complex64; 2], prediction: [Complex64; 2], bound: Option<f64>) -> Option<f64> {
    let direct_low = norm_below(pair[0], prediction[0]) + norm_below(pair[1], prediction[1]);
    let swapped_low = norm_below(pair[0], prediction[1]) + norm_below(pair[1], prediction[0]);
    if bound.is_some_and(|b| direct_low.min(swapped_low) >= b) {
        return None;
    }
    // A conjugate pair against a conjugate prediction: the second difference is the first's conjugate,
    // its magnitude computed once ([`norms`]).
    let [a, b] = norms(&[pair[0] - prediction[0], pair[1] - prediction[1]]);
    let direct = a + b;
    if swapped_low >= direct {
        // min(direct, swapped) is direct.
        return Some(direct);
    }
    let [a, b] = norms(&[pair[0] - prediction[1], pair[1] - prediction[0]]);
    Some(direct.min(a + b))
}

/// The predicted phugoid pair from the history of tracked pairs.
fn predict(history: &[Roots]) -> Option<[Complex64; 2]> {
    let last = history.last()?;
    let l = last.both();
    if history.len() >= 2 {
        let prev = history[history.len() - 2];
        if prev.is_oscillatory() == last.is_oscillatory() {
            let p = prev.both();
            return Some([2.0 * l[0] - p[0], 2.0 * l[1] - p[1]]);
        }
    }
    Some(l)
}

/// `(phugoid, short_period)` at a point with eigenvalues `ev`, continuing `history` (the tracked phugoid
/// pairs of the previous points, oldest first). Without history, [`crate::exact::identify_modes`].
pub fn follow(history: &[Roots], ev: &[Complex64; 6]) -> (Roots, Roots) {
    let Some(prediction) = predict(history) else {
        return exact::identify_modes(ev);
    };
    let (r, norms) = dynamic(ev);
    let scale = norms.iter().copied().fold(0.0, f64::max);
    let tol = 1e-9 * scale;
    let splits = [[0, 1, 2, 3], [0, 2, 1, 3], [0, 3, 1, 2]];
    // The best distance so far and the two halves, as indices into `r`.
    let mut best: Option<(f64, [usize; 2], [usize; 2])> = None;
    for s in splits {
        let a = [s[0], s[1]];
        let b = [s[2], s[3]];
        if !(admissible(r[a[0]], r[a[1]], tol) && admissible(r[b[0]], r[b[1]], tol)) {
            continue;
        }
        for (p, q) in [(a, b), (b, a)] {
            let bound = best.as_ref().map(|(d, _, _)| *d);
            let Some(d) = distance([r[p[0]], r[p[1]]], prediction, bound) else {
                continue;
            };
            let better = match bound {
                None => true,
                Some(bd) => d < bd,
            };
            if better {
                best = Some((d, p, q));
            }
        }
    }
    match best {
        Some((_, p, q)) => (pair_roots(&r, &norms, p), pair_roots(&r, &norms, q)),
        None => exact::identify_modes(ev),
    }
}

/// The pair `r[k[0]], r[k[1]]` as [`Roots`] (`norms` their magnitudes), with exact conjugates / zero
/// imaginary parts where rounding left them off.
fn pair_roots(r: &[Complex64; 4], norms: &[f64; 4], k: [usize; 2]) -> Roots {
    let p = [r[k[0]], r[k[1]]];
    let tol = 1e-9 * norms[k[0]].max(norms[k[1]]);
    if p[0].im.abs() <= tol && p[1].im.abs() <= tol {
        Roots::from_pair(Complex64::new(p[0].re, 0.0), Complex64::new(p[1].re, 0.0))
    } else {
        Roots::from_pair(p[0], p[1])
    }
}

fn one_axis(sweep: &Sweep, what: &'static str) -> Result<(), SweepError> {
    let axes = sweep.grid().axes().len();
    if axes == 1 {
        Ok(())
    } else {
        Err(SweepError::NotOneDimensional { what, axes })
    }
}

/// The six eigenvalues of Eq. (1), in no particular order: [`exact::roots`], the exact dispatch with no
/// eigenvector needed (a sweep reports none for the exact solution).
pub fn six_eigenvalues(d: &Derivatives) -> Result<[Complex64; 6], Error> {
    checked_finite(exact::roots(d)?.eigenvalues, false)
}

/// `ev` if every eigenvalue is finite, else the solver's non-convergence for the paper's model (Eq. 1) or,
/// with `full`, the full model: the one check of every exact answer a sweep uses.
pub(crate) fn checked_finite(ev: [Complex64; 6], full: bool) -> Result<[Complex64; 6], Error> {
    if ev.iter().all(|z| z.re.is_finite() && z.im.is_finite()) {
        Ok(ev)
    } else {
        Err(Error::NoConvergence {
            what: if full {
                "finite eigenvalues of the full model"
            } else {
                "finite eigenvalues of Eq. (1)"
            },
        })
    }
}

/// The six eigenvalues of a model, in no particular order: [`six_eigenvalues`] where its matrix is that of
/// an Eq. (1) (the paper's model bit for bit), else the full model's ([`crate::longitudinal::exact`]).
pub fn model_eigenvalues(model: &Model) -> Result<[Complex64; 6], Error> {
    let full = model.full();
    match full.folded() {
        Some(d) => six_eigenvalues(&d),
        None => checked_finite(crate::longitudinal::exact::eigenvalues(&full)?, true),
    }
}

/// The eigenvalues of the exact model at parameter value `x` of a one-axis sweep.
fn eigenvalues_at(sweep: &Sweep, x: f64) -> Option<[Complex64; 6]> {
    let model = sweep.model_with(&[x]).ok()?;
    model_eigenvalues(&model).ok()
}

/// See [`Sweep::track`].
pub(crate) fn track(sweep: &Sweep) -> Result<Track, SweepError> {
    one_axis(sweep, "mode tracking")?;
    let axis = sweep.grid().axes()[0];
    let values = axis.values();
    let eigen: Vec<Option<[Complex64; 6]>> = {
        use rayon::prelude::*;
        values
            .par_iter()
            .map(|x| eigenvalues_at(sweep, *x))
            .collect()
    };
    let mut history: Vec<Roots> = Vec::new();
    let mut phugoid = Vec::with_capacity(values.len());
    let mut short_period = Vec::with_capacity(values.len());
    let mut reassigned = Vec::new();
    for (i, ev) in eigen.iter().enumerate() {
        match ev {
            Some(ev) => {
                let (p, s) = follow(&history, ev);
                if exact::identify_modes(ev).0 != p {
                    reassigned.push(i);
                }
                history.push(p);
                phugoid.push(Some(p));
                short_period.push(Some(s));
            }
            None => {
                history.clear();
                phugoid.push(None);
                short_period.push(None);
            }
        }
    }
    let mut transitions = Vec::new();
    for i in 1..values.len() {
        if let (Some(a), Some(b)) = (phugoid[i - 1], phugoid[i]) {
            if a.is_oscillatory() != b.is_oscillatory() {
                let value =
                    bisect_exact(sweep, values[i - 1], values[i], a, |r| r.is_oscillatory());
                transitions.push(Transition {
                    index: i,
                    between: [values[i - 1], values[i]],
                    value,
                    becomes_oscillatory: b.is_oscillatory(),
                });
            }
        }
    }
    Ok(Track {
        parameter: axis.parameter,
        values,
        phugoid,
        short_period,
        transitions,
        reassigned,
    })
}

const BISECTION_STEPS: usize = 200;

fn converged(lo: f64, hi: f64) -> bool {
    (hi - lo).abs() <= 1e-12 * lo.abs().max(hi.abs()).max(f64::MIN_POSITIVE)
}

/// Bisection for the exact phugoid followed from the left end: where `class` changes.
fn bisect_exact(
    sweep: &Sweep,
    mut lo: f64,
    mut hi: f64,
    mut roots_lo: Roots,
    class: impl Fn(&Roots) -> bool,
) -> f64 {
    let c_lo = class(&roots_lo);
    for _ in 0..BISECTION_STEPS {
        if converged(lo, hi) {
            break;
        }
        let mid = 0.5 * (lo + hi);
        let Some(ev) = eigenvalues_at(sweep, mid) else {
            break;
        };
        let (p, _) = follow(&[roots_lo], &ev);
        if class(&p) == c_lo {
            lo = mid;
            roots_lo = p;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Bisection for an approximation: where `class` of its phugoid changes.
fn bisect_method(
    sweep: &Sweep,
    method: Method,
    mut lo: f64,
    mut hi: f64,
    c_lo: bool,
    class: impl Fn(&Roots) -> bool,
) -> f64 {
    for _ in 0..BISECTION_STEPS {
        if converged(lo, hi) {
            break;
        }
        let mid = 0.5 * (lo + hi);
        let Some(roots) = sweep
            .model_with(&[mid])
            .ok()
            .and_then(|m| estimate_roots(method, &m).ok())
        else {
            break;
        };
        if class(&roots) == c_lo {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// See [`Sweep::crossings`].
pub(crate) fn crossings(sweep: &Sweep, event: Event) -> Result<Vec<Crossing>, SweepError> {
    one_axis(sweep, "locating crossings")?;
    let class = move |r: &Roots| match event {
        Event::Divergence => r.is_divergent(),
        Event::Oscillation => r.is_oscillatory(),
    };
    let t = track(sweep)?;
    let values = &t.values;
    let mut out = Vec::new();
    for method in sweep.methods() {
        let roots: Vec<Option<Roots>> = if *method == Method::Exact {
            t.phugoid.clone()
        } else {
            use rayon::prelude::*;
            values
                .par_iter()
                .map(|x| {
                    let model = sweep.model_with(&[*x]).ok()?;
                    estimate_roots(*method, &model).ok()
                })
                .collect()
        };
        for i in 1..values.len() {
            let (Some(a), Some(b)) = (roots[i - 1], roots[i]) else {
                continue;
            };
            let (ca, cb) = (class(&a), class(&b));
            if ca == cb {
                continue;
            }
            let value = if *method == Method::Exact {
                bisect_exact(sweep, values[i - 1], values[i], a, class)
            } else {
                bisect_method(sweep, *method, values[i - 1], values[i], ca, class)
            };
            out.push(Crossing {
                method: *method,
                event,
                index: i,
                between: [values[i - 1], values[i]],
                value,
                entering: cb,
            });
        }
    }
    Ok(out)
}
