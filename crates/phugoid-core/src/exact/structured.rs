//! The structured exact solution of Eq. (1): the characteristic quartic in closed form, Newton's method
//! from Phillips' Eq. (34), the short period by deflation, the eigenvectors in closed form.
//!
//! # The structure used
//! In Eq. (1) the positions Δξ and Δζ feed nothing back (columns 4 and 5 of the matrix are zero), so
//! `det(lambda I - A) = lambda^2 P(lambda)`: two rigid-body roots at zero exactly and the quartic
//! `P(lambda) = det(lambda I - B)` of the 4x4 block `B` in `(v, alpha, q, theta)`. Expanding along the row
//! `theta' = q` gives, with `s = R_z,alpha + R_M,q` and `p = R_z,alpha R_M,q - R_M,alpha`,
//!
//! ```text
//! P(lambda) = lambda [(lambda - R_x) D(lambda) - R_x,alpha (R_z (lambda - R_M,q) + R_M)]
//!           + R_g (R_M (lambda - R_z,alpha) + R_z R_M,alpha),      D(lambda) = lambda^2 - s lambda + p,
//!
//! P(lambda) = lambda^4 + c3 lambda^3 + c2 lambda^2 + c1 lambda + c0,
//!   c3 = -(s + R_x)
//!   c2 = p + R_x s - R_x,alpha R_z
//!   c1 = -R_x p + R_x,alpha (R_z R_M,q - R_M) + R_g R_M
//!   c0 = R_g (R_z R_M,alpha - R_M R_z,alpha).
//! ```
//!
//! # The eigenvector
//! Rows 4-6 of Eq. (1) give `xi = v / lambda`, `theta = q / lambda`, `zeta = (alpha - theta) / lambda`;
//! rows 2-3 fix `alpha` and `q` in proportion to `v` (Cramer's rule on the 2x2 system), which, scaled by the
//! determinant `D(lambda)`, is
//!
//! ```text
//! v = D(lambda),   alpha = R_z (lambda - R_M,q) + R_M,   q = R_M (lambda - R_z,alpha) + R_z R_M,alpha.
//! ```
//!
//! Row 1 is then satisfied exactly when `P(lambda) = 0` (its residual is `P(lambda) / lambda`). The vector is
//! normalized by [`crate::system::normalize`], as the generic path does.
//!
//! # The roots
//! Phillips' Eq. (34) (with the ratios of Eqs. 35-37) is within about 1% of the phugoid root for a
//! conventional airplane. Complex Newton on `P` from there (a fixed number of steps, so that the batch loop
//! is straight-line code) converges to full double precision; the quartic divided by the phugoid factor
//! `lambda^2 - 2 Re(l) lambda + |l|^2` leaves the short-period quadratic, whose roots are polished by Newton
//! on `P` too.
//!
//! # When it does not apply
//! The solver reports a [`Fallback`] reason, and [`super::solve`] falls back to the generic path, whenever:
//! Eq. (34) gives no oscillatory starting point; Newton's last two steps are not both below
//! [`STEP_TOLERANCE`] of the root, or the Horner residual is above its rounding bound; the converged phugoid
//! is real; the two modes are close (phugoid undamped frequency above [`SEPARATION`] times the short
//! period's, where the pairing and the identification become delicate); the eigenvector formula cancels;
//! or anything is not finite. The phugoid is the pair with the lower undamped natural frequency, as in
//! [`super::identify_modes`], so both paths identify the modes alike.

use super::ExactSolution;
use crate::mode::{ModeSolution, Roots};
use crate::system::{normalize, Eigenvector};
use crate::units::PerTau;
use crate::Derivatives;
use num_complex::Complex64;

/// Newton steps on the phugoid root from Eq. (34). From a 1% start, quadratic convergence reaches rounding
/// level in four; the rest is margin for starts up to tens of percent off, and the last two steps are the
/// convergence test.
pub const PHUGOID_ITERATIONS: usize = 7;

/// Newton steps polishing each short-period root from the deflated quadratic (already accurate to about
/// the phugoid's relative error times the mode separation).
pub const SHORT_PERIOD_ITERATIONS: usize = 3;

/// Converged when each of the last two Newton steps is at most this fraction of the root's magnitude.
pub const STEP_TOLERANCE: f64 = 1e-12;

/// Modes taken as well separated when `omega_n(phugoid) <= SEPARATION * omega_n(short period)`.
pub const SEPARATION: f64 = 0.3;

/// Bound on the Horner residual `|P(lambda)|` in units of `eps * sum |c_k| |lambda|^k` (its rounding bound).
const RESIDUAL_BOUND: f64 = 64.0;

/// Why the structured solver did not answer (the generic solver then does).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(u8)]
pub enum Fallback {
    /// Eq. (34) is not applicable or predicts no oscillation: no starting point for Newton's method.
    NoStartingPoint = 1,
    /// Newton's method on the phugoid or the short-period root did not converge (steps not contracting to
    /// rounding level, or residual above its rounding bound), e.g. a double root.
    NoConvergence = 2,
    /// The phugoid root Newton converged to is real: a non-oscillatory phugoid.
    NotOscillatory = 3,
    /// The phugoid and short-period undamped frequencies are within the factor [`SEPARATION`].
    RootsClose = 4,
    /// A value is not finite (overflow, or non-finite input).
    NonFinite = 5,
    /// The closed-form eigenvector cancels to (nearly) zero.
    DegenerateVector = 6,
}

impl Fallback {
    /// Every reason, in code order (code = index + 1).
    pub const ALL: [Fallback; 6] = [
        Fallback::NoStartingPoint,
        Fallback::NoConvergence,
        Fallback::NotOscillatory,
        Fallback::RootsClose,
        Fallback::NonFinite,
        Fallback::DegenerateVector,
    ];

    /// The reason of a nonzero code (see [`Fallback::code`]); `None` for 0 (no fallback) or an unknown code.
    pub fn from_code(code: u8) -> Option<Self> {
        Self::ALL.get(usize::from(code).checked_sub(1)?).copied()
    }

    /// The reason as a small integer, 1 to 6.
    pub fn code(self) -> u8 {
        self as u8
    }

    /// A short name for reports.
    pub fn name(self) -> &'static str {
        match self {
            Fallback::NoStartingPoint => "no starting point",
            Fallback::NoConvergence => "no convergence",
            Fallback::NotOscillatory => "non-oscillatory phugoid",
            Fallback::RootsClose => "roots close",
            Fallback::NonFinite => "non-finite",
            Fallback::DegenerateVector => "degenerate eigenvector",
        }
    }
}

impl std::fmt::Display for Fallback {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The monic characteristic quartic of the 4x4 block, `[c3, c2, c1, c0]` (see the module documentation):
/// `P(lambda) = lambda^4 + c3 lambda^3 + c2 lambda^2 + c1 lambda + c0`, per unit tau.
#[inline(always)]
pub fn quartic(d: &Derivatives) -> [f64; 4] {
    quartic_of(&d.to_array())
}

#[inline(always)]
fn quartic_of(x: &[f64; 8]) -> [f64; 4] {
    let [rx, rz, rm, rg, rxa, rza, rma, rmq] = *x;
    let s = rza + rmq;
    let p = rza * rmq - rma;
    [
        -(s + rx),
        p + rx * s - rxa * rz,
        -rx * p + rxa * (rz * rmq - rm) + rg * rm,
        rg * (rz * rma - rm * rza),
    ]
}

/// One complex Newton step on the quartic at `z = (zr, zi)`: returns the step `P(z)/P'(z)` and `P(z)`.
#[inline(always)]
fn newton_step(c: &[f64; 4], zr: f64, zi: f64) -> (f64, f64, f64, f64) {
    let [c3, c2, c1, c0] = *c;
    // Horner for P.
    let (mut pr, mut pi) = (zr + c3, zi);
    (pr, pi) = (pr * zr - pi * zi + c2, pr * zi + pi * zr);
    (pr, pi) = (pr * zr - pi * zi + c1, pr * zi + pi * zr);
    (pr, pi) = (pr * zr - pi * zi + c0, pr * zi + pi * zr);
    // Horner for P'.
    let (mut dr, mut di) = (4.0 * zr + 3.0 * c3, 4.0 * zi);
    (dr, di) = (dr * zr - di * zi + 2.0 * c2, dr * zi + di * zr);
    (dr, di) = (dr * zr - di * zi + c1, dr * zi + di * zr);
    let inv = 1.0 / (dr * dr + di * di);
    ((pr * dr + pi * di) * inv, (pi * dr - pr * di) * inv, pr, pi)
}

/// `sum |c_k| |z|^k` with `c_4 = 1`: the scale of the Horner rounding error of `P(z)`.
#[inline(always)]
fn horner_scale(c: &[f64; 4], modulus: f64) -> f64 {
    let [c3, c2, c1, c0] = *c;
    (((modulus + c3.abs()) * modulus + c2.abs()) * modulus + c1.abs()) * modulus + c0.abs()
}

/// A polished root and whether its convergence test passed.
#[derive(Clone, Copy)]
struct Polished {
    re: f64,
    im: f64,
    converged: bool,
}

/// `N` Newton steps from `(re, im)`; converged when the last two steps are below [`STEP_TOLERANCE`] of the
/// root and the residual before the last step is within its rounding bound. Straight-line code.
#[inline(always)]
fn polish<const N: usize>(c: &[f64; 4], mut re: f64, mut im: f64) -> Polished {
    let mut last = f64::INFINITY;
    let mut before_last = f64::INFINITY;
    let mut residual = f64::INFINITY;
    for _ in 0..N {
        let (dr, di, pr, pi) = newton_step(c, re, im);
        re -= dr;
        im -= di;
        before_last = last;
        last = dr * dr + di * di;
        residual = pr * pr + pi * pi;
    }
    let m2 = re * re + im * im;
    let tol2 = STEP_TOLERANCE * STEP_TOLERANCE * m2;
    let bound = RESIDUAL_BOUND * f64::EPSILON * horner_scale(c, m2.sqrt());
    Polished {
        re,
        im,
        converged: last <= tol2 && before_last <= tol2 && residual <= bound * bound,
    }
}

/// The roots the structured kernel found, or the fallback reason (`reason != 0`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct KernelRoots {
    /// The phugoid root in the upper half-plane.
    pub ph_re: f64,
    pub ph_im: f64,
    /// Short period: the upper root of a complex pair (`sp_im > 0`), or the first real root (`sp_im = 0`).
    pub sp_re: f64,
    pub sp_im: f64,
    /// The second real short-period root when `sp_im == 0`.
    pub sp_re2: f64,
    /// 0, or a [`Fallback`] code.
    pub reason: u8,
}

/// The structured solve of one airplane, `x = Derivatives::to_array()`, in straight-line code (no early
/// exit, selects instead of branches) so that a loop over it can be vectorized.
///
/// `POLISH_SP = false` skips the Newton polish of the short-period roots (the phugoid-only batch needs the
/// short-period frequency only for the separation test, which the deflated quadratic gives well enough).
#[inline(always)]
pub(crate) fn kernel<const POLISH_SP: bool>(x: &[f64; 8]) -> KernelRoots {
    let [rx, rz, _rm, rg, rxa, rza, rma, rmq] = *x;
    let c = quartic_of(x);

    // Starting point: Eq. (34) with the ratios of Eqs. (35)-(37).
    let den = rma - rza * rmq;
    let stability = rma / den;
    let pitch_damping = rxa * rmq / den;
    let phase_divergence = rg * stability * (rza + rmq) / den;
    let h = 0.5 * rz;
    let xr = rx / rz + pitch_damping;
    let under = -(4.0 * rg / rz) * stability - xr * xr;
    let start_re = h * (xr - phase_divergence);
    let start_im = h.abs() * under.max(0.0).sqrt();
    let start_ok = under > 0.0 && start_re.is_finite() && start_im.is_finite() && start_im > 0.0;
    // A harmless start where Eq. (34) does not apply, so that the straight-line code stays finite.
    let (start_re, start_im) = if start_ok {
        (start_re, start_im)
    } else {
        (0.0, 1.0)
    };

    let ph = polish::<PHUGOID_ITERATIONS>(&c, start_re, start_im);
    let ph_im = ph.im.abs();
    let ph_oscillatory = ph_im > 1e-9 * ph.re.abs();

    // Deflation: P = (lambda^2 + a lambda + b)(lambda^2 + b1 lambda + b0), phugoid factor first (the small
    // roots deflated first is the stable order).
    let a = -2.0 * ph.re;
    let b = ph.re * ph.re + ph_im * ph_im;
    let b1 = c[0] - a;
    let b0 = c[1] - b - a * b1;
    let half = -0.5 * b1;
    let disc = half * half - b0;
    let sp_complex = disc < 0.0;
    let root = disc.abs().sqrt();
    // Real roots without cancellation: the larger in magnitude first, the other from the product.
    let big = half + if half >= 0.0 { root } else { -root };
    let small = if big != 0.0 { b0 / big } else { 0.0 };
    let (s1_re, s1_im) = if sp_complex { (half, root) } else { (big, 0.0) };
    let (s2_re, s2_im) = if sp_complex {
        (half, -root)
    } else {
        (small, 0.0)
    };

    let (sp, sp2) = if POLISH_SP {
        (
            polish::<SHORT_PERIOD_ITERATIONS>(&c, s1_re, s1_im),
            polish::<SHORT_PERIOD_ITERATIONS>(&c, s2_re, s2_im),
        )
    } else {
        let keep = |re, im| Polished {
            re,
            im,
            converged: true,
        };
        (keep(s1_re, s1_im), keep(s2_re, s2_im))
    };
    // A complex pair stays a pair: only its upper root is used, and the second polish is ignored.
    let sp_converged = sp.converged && (sp_complex || sp2.converged);
    let sp_im = if sp_complex { sp.im.abs() } else { 0.0 };
    let sp_re2 = if sp_complex { sp.re } else { sp2.re };
    // Undamped frequencies squared: |l|^2 for a pair, |l1 l2| for real roots.
    let omega_sp2 = if sp_complex {
        sp.re * sp.re + sp_im * sp_im
    } else {
        (sp.re * sp2.re).abs()
    };
    let separated = b <= SEPARATION * SEPARATION * omega_sp2;
    let finite = ph.re.is_finite()
        && ph_im.is_finite()
        && sp.re.is_finite()
        && sp_im.is_finite()
        && sp_re2.is_finite();

    // Lowest code wins: select in reverse order of priority.
    let mut reason = 0u8;
    reason = if separated {
        reason
    } else {
        Fallback::RootsClose as u8
    };
    reason = if ph_oscillatory {
        reason
    } else {
        Fallback::NotOscillatory as u8
    };
    reason = if ph.converged && sp_converged {
        reason
    } else {
        Fallback::NoConvergence as u8
    };
    reason = if start_ok {
        reason
    } else {
        Fallback::NoStartingPoint as u8
    };
    reason = if finite {
        reason
    } else {
        Fallback::NonFinite as u8
    };
    KernelRoots {
        ph_re: ph.re,
        ph_im,
        sp_re: sp.re,
        sp_im,
        sp_re2,
        reason,
    }
}

/// The unnormalized closed-form eigenvector `(v, alpha, q, xi, zeta, theta)` for `lambda` (module docs),
/// and whether it is free of cancellation (its `(v, alpha, q)` part not below `1e-8` of the size of the
/// terms that form it).
#[inline(always)]
pub(crate) fn raw_vector(x: &[f64; 8], lr: f64, li: f64) -> ([f64; 12], bool) {
    let [_rx, rz, rm, _rg, _rxa, rza, rma, rmq] = *x;
    let s = rza + rmq;
    let p = rza * rmq - rma;
    // v = D(lambda) = lambda^2 - s lambda + p.
    let vr = lr * lr - li * li - s * lr + p;
    let vi = 2.0 * lr * li - s * li;
    // alpha = R_z (lambda - R_M,q) + R_M; q = R_M (lambda - R_z,alpha) + R_z R_M,alpha.
    let ar = rz * (lr - rmq) + rm;
    let ai = rz * li;
    let qr = rm * (lr - rza) + rz * rma;
    let qi = rm * li;
    // 1 / lambda.
    let m2 = lr * lr + li * li;
    let (ir, ii) = (lr / m2, -li / m2);
    let mul = |xr: f64, xi: f64| (xr * ir - xi * ii, xr * ii + xi * ir);
    let (xir, xii) = mul(vr, vi);
    let (thr, thi) = mul(qr, qi);
    let (zr, zi) = mul(ar - thr, ai - thi);
    let modulus = m2.sqrt();
    let scale = modulus * modulus
        + s.abs() * modulus
        + p.abs()
        + rz.abs() * (modulus + rmq.abs())
        + rm.abs() * (1.0 + modulus + rza.abs())
        + (rz * rma).abs();
    let size = vr * vr + vi * vi + ar * ar + ai * ai + qr * qr + qi * qi;
    let sound = size > 1e-16 * scale * scale;
    ([vr, vi, ar, ai, qr, qi, xir, xii, zr, zi, thr, thi], sound)
}

/// The closed-form eigenvector for `lambda` (module docs), normalized as the paper prints it; `None` where
/// the formula cancels or is not finite.
pub fn eigenvector(d: &Derivatives, lambda: Complex64) -> Option<Eigenvector> {
    let (w, sound) = raw_vector(&d.to_array(), lambda.re, lambda.im);
    if !sound {
        return None;
    }
    let v = Eigenvector::new(
        Complex64::new(w[0], w[1]),
        Complex64::new(w[2], w[3]),
        Complex64::new(w[4], w[5]),
        Complex64::new(w[6], w[7]),
        Complex64::new(w[8], w[9]),
        Complex64::new(w[10], w[11]),
    );
    normalize(&v)
}

/// The exact solution of Eq. (1) by the structured path, or why it does not apply. Unvalidated input gives
/// [`Fallback::NonFinite`] or another reason, never a wrong answer; [`super::solve`] validates first.
pub fn solve(d: &Derivatives) -> Result<ExactSolution, Fallback> {
    let x = d.to_array();
    let k = kernel::<true>(&x);
    if let Some(reason) = Fallback::from_code(k.reason) {
        return Err(reason);
    }
    let ph = Complex64::new(k.ph_re, k.ph_im);
    let phugoid = Roots::Oscillatory(PerTau(ph));
    let short_period = if k.sp_im > 0.0 {
        Roots::Oscillatory(PerTau(Complex64::new(k.sp_re, k.sp_im)))
    } else {
        Roots::from_pair(k.sp_re.into(), k.sp_re2.into())
    };
    let ph_vector = eigenvector(d, ph).ok_or(Fallback::DegenerateVector)?;
    let sp_vector = eigenvector(d, short_period.dominant()).ok_or(Fallback::DegenerateVector)?;
    let [p1, p2] = phugoid.both();
    let [s1, s2] = short_period.both();
    let zero = Complex64::new(0.0, 0.0);
    Ok(ExactSolution {
        eigenvalues: [zero, zero, p1, p2, s1, s2],
        phugoid: ModeSolution {
            roots: phugoid,
            eigenvector: Some(ph_vector),
        },
        short_period: ModeSolution {
            roots: short_period,
            eigenvector: Some(sp_vector),
        },
    })
}
