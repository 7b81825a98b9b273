//! The kernel tier: the structured solve in straight-line code over lanes of airplanes, in [`Stage`]s.

// Lane loops index several arrays in step: the plain form the vectorizer turns into SIMD.
#![allow(clippy::needless_range_loop)]

use super::full::KernelInput;
use super::quartic::{
    factor_roots_lanes, horner, horner_scale, ordered_roots, Factor, RESIDUAL_BOUND,
};
use super::Fallback;
use crate::mode::Roots;
use crate::simd::Real;
use crate::units::PerTau;
use num_complex::Complex64;

// Tuning constants are crate-private: they are the kernel's design, not an interface.

/// Bairstow steps on the phugoid factor from the low-frequency quadratic in the first stage, for every
/// airplane ([`Stage::Fast`]). The start is off by about `(omega_ph / omega_sp)^2` (1e-4 for a
/// conventional airplane), so quadratic convergence reaches rounding level in three; the last is the
/// convergence test. The fifth lets a start some percent off converge here too, so that fewer points are
/// left to [`Stage::Thorough`], which costs more than the step.
pub(crate) const PHUGOID_ITERATIONS: usize = 5;

/// Bairstow steps of [`Stage::Thorough`] in all, counting the [`PHUGOID_ITERATIONS`] of the first stage it
/// resumes from (modes less well separated, a start some percent off).
pub(crate) const THOROUGH_ITERATIONS: usize = 9;
const _: () = assert!(THOROUGH_ITERATIONS > PHUGOID_ITERATIONS);

/// Bairstow steps polishing the short-period factor from the deflated quartic (already accurate to about
/// the phugoid factor's relative error times the mode separation).
pub(crate) const SHORT_PERIOD_ITERATIONS: usize = 3;

/// Modes taken as well separated when `omega_n(phugoid) <= SEPARATION * omega_n(short period)` (and, with
/// four real roots, both phugoid roots within it of the smaller short-period root): then the deflated
/// short-period factor decides the identification without a polish.
pub(crate) const SEPARATION: f64 = 0.3;

/// The roots the structured kernel found, or the fallback reason (`reason != 0`), for one airplane (`T =
/// f64`) or several.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct KernelRoots<T> {
    /// The phugoid root in the upper half-plane, or the larger of two real roots (`ph_im == 0`).
    pub ph_re: T,
    pub ph_im: T,
    /// The smaller root of a real phugoid pair (`ph_im == 0`; `ph_re` is then the larger).
    pub ph_re2: T,
    /// Short period: the upper root of a complex pair (`sp_im > 0`), or the real root of larger magnitude
    /// (`sp_im = 0`).
    pub sp_re: T,
    pub sp_im: T,
    /// The second real short-period root when `sp_im == 0`.
    pub sp_re2: T,
    /// 0, or a [`Fallback`] code, as a float.
    pub reason: T,
    /// The phugoid factor's iterate `(u, v)` at the end of the stage, before the identification: where
    /// [`Stage::Thorough`] resumes a point the first stage declined.
    pub resume: [T; 2],
}

impl KernelRoots<f64> {
    /// The phugoid pair (meaningful where `reason == 0`).
    pub(crate) fn phugoid(&self) -> Roots {
        pair(self.ph_re, self.ph_im, self.ph_re2)
    }

    /// The short-period pair (meaningful where `reason == 0`).
    pub(crate) fn short_period(&self) -> Roots {
        pair(self.sp_re, self.sp_im, self.sp_re2)
    }
}

/// A pair from the kernel's `(re, im, re2)`: the upper root of a conjugate pair (`im > 0`), or two real
/// roots.
fn pair(re: f64, im: f64, re2: f64) -> Roots {
    if im > 0.0 {
        Roots::Oscillatory(PerTau(Complex64::new(re, im)))
    } else {
        Roots::from_pair(re.into(), re2.into())
    }
}

/// The stages of the structured kernel, each run only on the points the one before declines with a reason
/// it can retry (the batch gathers those points into full lane groups, so that a rare case costs its own
/// points, not the lane groups that contain it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Stage {
    /// Every point: [`PHUGOID_ITERATIONS`] Bairstow steps from the low-frequency quadratic; the
    /// short-period factor polished only when both modes are wanted.
    Fast = 0,
    /// The first stage's iteration resumed ([`KernelRoots::resume`]) to [`THOROUGH_ITERATIONS`] steps in
    /// all (the same iterates as that many from the start), the short-period factor always polished and the
    /// identification decided on the two converged factors: modes not well separated.
    Thorough = 1,
    /// From [`dominant_start`]: a phugoid among three small roots (statically unstable airplanes).
    Dominant = 2,
}

impl Stage {
    /// The stage that retries a point this stage declined with `reason`, if any.
    #[inline(always)]
    pub(crate) fn retry(self, reason: f64) -> Option<Stage> {
        let code = |f: Fallback| f64::from(f.code());
        match self {
            Stage::Fast if reason == code(Fallback::NoConvergence) => Some(Stage::Thorough),
            Stage::Fast if reason == code(Fallback::RootsClose) => Some(Stage::Thorough),
            Stage::Thorough if reason == code(Fallback::NoConvergence) => Some(Stage::Dominant),
            _ => None,
        }
    }

    /// Whether this stage's result (`reason` its code) replaces what the stage before gave: always, except
    /// that a failed [`Stage::Dominant`] keeps [`Stage::Thorough`]'s answer and reason.
    #[inline(always)]
    pub(crate) fn keeps(self, reason: f64) -> bool {
        reason == 0.0 || self != Stage::Dominant
    }
}

/// [`kernel_lanes`] at stage `stage` (a run-time value, for the scalar path).
#[inline(always)]
pub(crate) fn kernel_stage<T: Real, I: KernelInput<T>, const POLISH_SP: bool>(
    stage: Stage,
    x: &I,
    resume: &[T; 2],
) -> KernelRoots<T> {
    match stage {
        Stage::Fast => kernel_lanes::<T, I, POLISH_SP, 0>(x, resume),
        Stage::Thorough => kernel_lanes::<T, I, POLISH_SP, 1>(x, resume),
        Stage::Dominant => kernel_lanes::<T, I, POLISH_SP, 2>(x, resume),
    }
}

/// The structured solve of one airplane: the [`Stage`]s in turn, each where the one before declined with a
/// reason it retries (the batch does the same over gathered points). The reason reported is the last
/// stage's that ran, except that a failed [`Stage::Dominant`] reports [`Stage::Thorough`]'s.
#[inline(always)]
pub(crate) fn kernel<I: KernelInput<f64>, const POLISH_SP: bool>(x: &I) -> KernelRoots<f64> {
    match kernel_from::<I, POLISH_SP>(x, Stage::Fast, [0.0; 2]) {
        Some(k) => k,
        // Not reached: the first stage always gives roots or a reason.
        None => kernel_stage::<f64, I, POLISH_SP>(Stage::Fast, x, &[0.0; 2]),
    }
}

/// [`kernel`] from stage `from` on (`resume`: the first stage's [`KernelRoots::resume`] when `from` is
/// [`Stage::Thorough`]); `None` where `from` is [`Stage::Dominant`] and it declines (the caller keeps what
/// the stage before gave).
#[inline(always)]
pub(crate) fn kernel_from<I: KernelInput<f64>, const POLISH_SP: bool>(
    x: &I,
    from: Stage,
    resume: [f64; 2],
) -> Option<KernelRoots<f64>> {
    let mut stage = from;
    let mut k = kernel_stage::<f64, I, POLISH_SP>(stage, x, &resume);
    let mut keep = stage.keeps(k.reason).then_some(k);
    while let Some(next) = stage.retry(k.reason) {
        k = kernel_stage::<f64, I, POLISH_SP>(next, x, &k.resume);
        if next.keeps(k.reason) {
            keep = Some(k);
        }
        stage = next;
    }
    keep
}

/// Real Newton steps on the quartic for each of the two real roots of [`dominant_start`].
pub(crate) const DOMINANT_ITERATIONS: usize = 6;

/// Bairstow steps from [`dominant_start`], on the factor and on its deflated cofactor (the large roots
/// deflated first, so the cofactor starts less accurate than in the low-frequency route).
pub(crate) const DOMINANT_BAIRSTOW_ITERATIONS: usize = 8;

/// The second start, for a statically unstable airplane whose phugoid lies among three small roots (where
/// the low-frequency quadratic is no model of the small roots): the factor of the dominant real root `r4`
/// (real Newton on `P` from `-c3`; it is well apart from the rest) and the small real root `r3` beside the
/// phugoid (real Newton on `P` from `-c0 / c1`, the root of the linear terms; of opposite sign to `r4`
/// when `c0 < 0`). The iteration then converges to the short-period factor and the phugoid is its
/// cofactor, polished too. It answers most of the airplanes the low-frequency start leaves unconverged.
#[inline(always)]
fn dominant_start<T: Real>(c: &[T; 4]) -> (T, T) {
    let (r4, r3) = (real_newton(c, -c[0]), real_newton(c, -c[3] / c[2]));
    (-(r3 + r4), r3 * r4)
}

/// [`DOMINANT_ITERATIONS`] real Newton steps on the quartic from `x`.
#[inline(always)]
fn real_newton<T: Real>(c: &[T; 4], mut x: T) -> T {
    let [c3, c2, c1, c0] = *c;
    for _ in 0..DOMINANT_ITERATIONS {
        let p = (((x + c3) * x + c2) * x + c1) * x + c0;
        let dp = ((T::splat(4.0) * x + T::splat(3.0) * c3) * x + T::splat(2.0) * c2) * x + c1;
        x = x - p / dp;
    }
    x
}

/// One [`Stage`] (`STAGE` its number) of the structured solve of `x` (lane-wise: Eq. (1)'s
/// `Derivatives::to_array()` or a full-model point, seen only through its quartic and validity), in
/// straight-line code: no early exit, selects instead of branches.
///
/// `POLISH_SP = false` skips the Bairstow polish of the short-period factor in the first stage (the
/// phugoid-only batch needs the short period only for the separation and identification tests, which the
/// deflated factor gives well enough where the modes are well separated).
///
/// Inlined into its callers in optimized builds, so that the batch's AVX-512/AVX2 functions compile it with
/// their instruction sets; a function of its own in unoptimized (debug-assertion) builds, where inlining
/// would put every stage's unoptimized temporaries into one stack frame larger than a worker thread's
/// stack.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline(never))]
pub(crate) fn kernel_lanes<T: Real, I: KernelInput<T>, const POLISH_SP: bool, const STAGE: u8>(
    x: &I,
    resume: &[T; 2],
) -> KernelRoots<T> {
    const { assert!(STAGE <= Stage::Dominant as u8) };
    let dominant = STAGE == Stage::Dominant as u8;
    let fast = STAGE == Stage::Fast as u8;
    let thorough = STAGE == Stage::Thorough as u8;
    // Every stage but the first polishes the short-period factor.
    let polish = POLISH_SP || !fast;
    let c = x.quartic();
    // Taken with the quartic, while the inputs are at hand (after it, only `c` need stay live).
    let valid = x.valid();
    let zero = T::splat(0.0);
    let sep = T::splat(SEPARATION);

    // The phugoid factor from the low-frequency quadratic c2 l^2 + c1 l + c0 (the quartic's two
    // high-order terms dropped: relative error of order (omega_ph / omega_sp)^2), polished by Bairstow;
    // or, in [`Stage::Dominant`], the short-period factor from [`dominant_start`] (the identification below then
    // swaps the two).
    // [`Stage::Thorough`] resumes the first stage's iterate as it is (a start the first stage accepted;
    // where that iterate diverged, this one does too and the point is declined as not converged).
    let (u0, v0, start_ok) = if thorough {
        (resume[0], resume[1], zero.le(zero))
    } else {
        let (u, v) = if dominant {
            dominant_start(&c)
        } else {
            let inv_c2 = T::splat(1.0) / c[1];
            (c[2] * inv_c2, c[3] * inv_c2)
        };
        let ok = u.finite() & v.finite();
        (T::select(ok, u, zero), T::select(ok, v, zero), ok)
    };
    let start = Factor::start(u0, v0);
    let ph = match STAGE {
        0 => start.steps::<PHUGOID_ITERATIONS>(&c),
        1 => start.steps::<{ THOROUGH_ITERATIONS - PHUGOID_ITERATIONS }>(&c),
        _ => start.steps::<DOMINANT_BAIRSTOW_ITERATIONS>(&c),
    };
    let ph_converged = ph.converged();

    // The short-period factor by deflation, P = (l^2 + u l + v)(l^2 + q1 l + q0) (the small roots
    // deflated first: the stable order).
    let q1 = c[0] - ph.u;
    let q0 = c[1] - ph.u * q1 - ph.v;
    let deflated = factor_roots_lanes(q1, q0);
    let (ph_roots, ph_complex) = ordered_roots(ph.u, ph.v);
    // Well separated: the phugoid's undamped frequency within [`SEPARATION`] of the short period's
    // (sqrt|v| of each factor) and, with four real roots, both phugoid roots within it of the smaller
    // short-period root (the generic path pairs four real roots by magnitude). There the deflated factor
    // decides the identification safely without a polish.
    let ph_big = ph_roots.0.abs().max(ph_roots.2.abs());
    let four_real_separated =
        ph_complex | deflated.3 | ph_big.le(sep * deflated.0.abs().min_of(deflated.2.abs()));
    let well = ph.v.abs().le(sep * sep * q0.abs()) & four_real_separated;
    // Otherwise (and always when both modes are wanted, and in the later stages) the short-period factor is
    // polished on the quartic too, and the identification decided on the two converged factors; the first
    // stage of the phugoid-only kernel leaves the point to [`Stage::Thorough`] (`RootsClose`, retried).
    let (sp_u, sp_v, sp_converged) = if polish {
        let f = if dominant {
            Factor::start(q1, q0).steps::<DOMINANT_BAIRSTOW_ITERATIONS>(&c)
        } else {
            Factor::start(q1, q0).steps::<SHORT_PERIOD_ITERATIONS>(&c)
        };
        (f.u, f.v, f.converged())
    } else {
        (q1, q0, zero.le(zero))
    };
    // The factors multiply back to the quartic (the polish did not move to the phugoid's factor).
    let product = [
        ph.u + sp_u,
        ph.v + ph.u * sp_u + sp_v,
        ph.u * sp_v + sp_u * ph.v,
        ph.v * sp_v,
    ];
    let scales = [
        ph.u.abs() + sp_u.abs(),
        ph.v.abs() + (ph.u * sp_u).abs() + sp_v.abs(),
        (ph.u * sp_v).abs() + (sp_u * ph.v).abs(),
        (ph.v * sp_v).abs(),
    ];
    let mut factors_ok = zero.le(zero);
    for k in 0..4 {
        factors_ok = factors_ok & (product[k] - c[k]).abs().le(T::splat(1e-10) * scales[k]);
    }
    // Identification as the generic path does it ([`super::identify_pairs`]): the phugoid is the factor of
    // lower undamped frequency (the iteration from the low-frequency quadratic may have found the other one
    // where the modes are not well separated), decided only when the two differ by more than rounding; with
    // four real roots the generic path pairs the two nearest zero.
    let swap = sp_v.abs().lt(ph.v.abs());
    let (lo_u, lo_v) = (T::select(swap, sp_u, ph.u), T::select(swap, sp_v, ph.v));
    let (hi_u, hi_v) = (T::select(swap, ph.u, sp_u), T::select(swap, ph.v, sp_v));
    // Without the polish nothing has moved: where the point is answered (`well`) there is no swap and the
    // roots are those already formed.
    let ((ph_roots, ph_complex), sp_roots) = if polish {
        (ordered_roots(lo_u, lo_v), factor_roots_lanes(hi_u, hi_v))
    } else {
        ((ph_roots, ph_complex), deflated)
    };
    let (ph_re, ph_im, ph_re2) = ph_roots;
    let (sp_re, sp_im, sp_re2, sp_complex) = sp_roots;
    let ph_big = ph_re.abs().max(ph_re2.abs());
    let ph_small = ph_re.abs().min_of(ph_re2.abs());
    let frequencies_apart = lo_v.abs().le(T::splat(1.0 - 2e-8) * hi_v.abs());
    let magnitudes_apart = ph_complex
        | sp_complex
        | ph_big.le(T::splat(1.0 - 1e-8) * sp_re.abs().min_of(sp_re2.abs()));
    let identified = if polish {
        well | (factors_ok & frequencies_apart & magnitudes_apart)
    } else {
        well
    };

    // The root whose eigenvector is used is a root of P to rounding.
    let (pr, pi) = horner(&c, ph_re, ph_im);
    let modulus = (ph_re * ph_re + ph_im * ph_im).sqrt();
    let bound = T::splat(RESIDUAL_BOUND * f64::EPSILON) * horner_scale(&c, modulus);
    let residual = (pr * pr + pi * pi).le(bound * bound);

    // A real phugoid root within 1e-3 of the short-period frequency of zero is ill-conditioned in the 6x6
    // problem (it nearly forms a triple root with the two rigid-body roots), where the generic path can be
    // off by 1e-7 relative (the structured root is right, checked at 50 digits): the second tier decides.
    let away_from_zero = ph_complex | (T::splat(1e-6) * hi_v.abs()).lt(ph_small * ph_small);
    let finite = ph_re.finite()
        & ph_im.finite()
        & ph_re2.finite()
        & sp_re.finite()
        & sp_im.finite()
        & sp_re2.finite();

    // Reason, in reverse order of priority: a quartic that is not finite, no start, a result that is not
    // finite, then the lowest code.
    let code = |f: Fallback| T::splat(f64::from(f.code()));
    let mut reason = zero;
    reason = T::select(identified, reason, code(Fallback::RootsClose));
    // (The phugoid is known only once identified: an unidentified point stays RootsClose, retried.)
    reason = T::select(
        away_from_zero | !identified,
        reason,
        code(Fallback::NotOscillatory),
    );
    reason = T::select(
        ph_converged & sp_converged & residual,
        reason,
        code(Fallback::NoConvergence),
    );
    reason = T::select(finite, reason, code(Fallback::NonFinite));
    reason = T::select(start_ok, reason, code(Fallback::NoStartingPoint));
    let c_finite = c[0].finite() & c[1].finite() & c[2].finite() & c[3].finite();
    reason = T::select(c_finite, reason, code(Fallback::NonFinite));
    // Input the caller has not validated (a derivative not finite, or R_g <= 0) is never answered here:
    // the batch then validates the point and reports it invalid.
    reason = T::select(valid, reason, code(Fallback::NonFinite));
    KernelRoots {
        ph_re,
        ph_im,
        ph_re2,
        sp_re,
        sp_im,
        sp_re2,
        reason,
        resume: [ph.u, ph.v],
    }
}
