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
//! conventional airplane; the low-frequency quadratic of the quartic, `c2 l^2 + c1 l + c0 = 0`, is a second
//! candidate that also keeps `R_M`. Complex Newton on `P` from whichever of the two gives the smaller first
//! step (a fixed number of steps, so that the batch loop is straight-line code) converges to full double
//! precision; the quartic divided by the phugoid factor `lambda^2 - 2 Re(l) lambda + |l|^2` leaves the
//! short-period quadratic, whose roots are polished by Newton on `P` too.
//!
//! A phugoid split into two real roots (statically unstable or heavily damped airplanes) is solved by a
//! real branch computed alongside: real Newton from the two real roots of the low-frequency quadratic,
//! deflation by `(lambda - r1)(lambda - r2)`, the same short-period polish. It answers where the complex
//! branch does not and its own tests pass.
//!
//! # When it does not apply
//! The solver reports a [`Fallback`] reason (the complex branch's), and [`super::solve`] hands the airplane
//! to the second tier, [`solve_polished`] (quartic roots from closed-form or Schur starts, each quadratic
//! factor polished by Bairstow's method, the same closed-form eigenvectors), and only where that declines
//! too to the generic path, whenever neither branch passes. The complex branch fails when: neither start is
//! oscillatory; Newton's last step is above [`STEP_TOLERANCE`] of the root, or did not contract by
//! [`CONTRACTION`] without being at rounding level, or the residual is above its rounding bound; the
//! converged phugoid is real; the phugoid's undamped frequency is above [`SEPARATION`] times the short
//! period's (the pairing and the identification become delicate); anything is not finite. The real branch
//! fails when: no real start; a root did not converge; the two roots coincide to 1e-6; a root lies within
//! 1e-3 of the short-period frequency of zero (there it is ill-conditioned in the 6x6 problem and the
//! generic path cannot be matched); the pair is not separated from the short period as above (with four
//! real roots, both phugoid roots within [`SEPARATION`] of the smaller short-period root). The eigenvector
//! formula cancelling is a reason too ([`Fallback::DegenerateVector`]). The phugoid is the pair with the
//! lower undamped natural frequency, as in [`super::identify_modes`], so both paths identify the modes
//! alike.

// Lane loops index several arrays in step: the plain form the vectorizer turns into SIMD.
#![allow(clippy::needless_range_loop)]

use super::ExactSolution;
use crate::mode::{ModeSolution, Roots};
use crate::system::{normalize, Eigenvector};
use crate::units::PerTau;
use crate::Derivatives;
use num_complex::Complex64;
use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

/// Newton steps on the phugoid root from Eq. (34) (or the low-frequency quadratic). From a 1% start,
/// quadratic convergence reaches rounding level in three or four; the rest is margin for starts some tens
/// of percent off, and the last step is the convergence test.
pub const PHUGOID_ITERATIONS: usize = 6;

/// Newton steps polishing each short-period root from the deflated quadratic (already accurate to about
/// the phugoid's relative error times the mode separation).
pub const SHORT_PERIOD_ITERATIONS: usize = 3;

/// Converged only when the last Newton step is at most this fraction of the root's magnitude (with quadratic
/// convergence the error left is then of the order of its square).
pub const STEP_TOLERANCE: f64 = 1e-10;

/// Modes taken as well separated when `omega_n(phugoid) <= SEPARATION * omega_n(short period)`.
pub const SEPARATION: f64 = 0.3;

/// The last Newton step must be at most this fraction of the one before (quadratic convergence under way)...
pub const CONTRACTION: f64 = 0.1;

/// ... or at most this fraction of the root (rounding level, where steps no longer contract).
pub const NOISE_FLOOR: f64 = 1e-14;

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
    /// The phugoid root the complex Newton iteration converged to is real (and the real branch did not
    /// apply).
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
    quartic_lanes::<f64>(x)
}

/// Arithmetic the kernel is written in: `f64` for one airplane, [`Lanes`] for several at once (the same
/// code; independent airplanes in lanes give the processor independent work and the compiler SIMD).
pub(crate) trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    type Mask: Copy
        + BitAnd<Output = Self::Mask>
        + BitOr<Output = Self::Mask>
        + Not<Output = Self::Mask>;
    fn splat(x: f64) -> Self;
    fn sqrt(self) -> Self;
    fn abs(self) -> Self;
    fn max(self, other: Self) -> Self;
    fn min_of(self, other: Self) -> Self;
    fn lt(self, other: Self) -> Self::Mask;
    fn le(self, other: Self) -> Self::Mask;
    fn ne(self, other: Self) -> Self::Mask;
    fn finite(self) -> Self::Mask;
    fn select(mask: Self::Mask, yes: Self, no: Self) -> Self;
    /// True when every lane of `mask` is.
    fn all(mask: Self::Mask) -> bool;
}

impl Real for f64 {
    type Mask = bool;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        f64::max(self, other)
    }
    #[inline(always)]
    fn min_of(self, other: Self) -> Self {
        f64::min(self, other)
    }
    #[inline(always)]
    fn lt(self, other: Self) -> bool {
        self < other
    }
    #[inline(always)]
    fn le(self, other: Self) -> bool {
        self <= other
    }
    #[inline(always)]
    fn ne(self, other: Self) -> bool {
        self != other
    }
    #[inline(always)]
    fn finite(self) -> bool {
        self.is_finite()
    }
    #[inline(always)]
    fn all(mask: bool) -> bool {
        mask
    }
    #[inline(always)]
    fn select(mask: bool, yes: Self, no: Self) -> Self {
        if mask {
            yes
        } else {
            no
        }
    }
}

/// `L` airplanes side by side.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Lanes<const L: usize>(pub [f64; L]);

/// A lane-wise condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct LaneMask<const L: usize>(pub [bool; L]);

macro_rules! lane_op {
    ($tr:ident, $f:ident, $op:tt, $ty:ident, $el:ty) => {
        impl<const L: usize> $tr for $ty<L> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                let mut r = self.0;
                for i in 0..L {
                    r[i] = self.0[i] $op o.0[i];
                }
                $ty(r)
            }
        }
    };
}
lane_op!(Add, add, +, Lanes, f64);
lane_op!(Sub, sub, -, Lanes, f64);
lane_op!(Mul, mul, *, Lanes, f64);
lane_op!(Div, div, /, Lanes, f64);
lane_op!(BitAnd, bitand, &, LaneMask, bool);
lane_op!(BitOr, bitor, |, LaneMask, bool);

impl<const L: usize> Neg for Lanes<L> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Lanes(self.0.map(|x| -x))
    }
}

impl<const L: usize> Not for LaneMask<L> {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        LaneMask(self.0.map(|x| !x))
    }
}

impl<const L: usize> Real for Lanes<L> {
    type Mask = LaneMask<L>;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        Lanes([x; L])
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Lanes(self.0.map(f64::sqrt))
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Lanes(self.0.map(f64::abs))
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        let mut r = self.0;
        for i in 0..L {
            r[i] = self.0[i].max(o.0[i]);
        }
        Lanes(r)
    }
    #[inline(always)]
    fn min_of(self, o: Self) -> Self {
        let mut r = self.0;
        for i in 0..L {
            r[i] = self.0[i].min(o.0[i]);
        }
        Lanes(r)
    }
    #[inline(always)]
    fn lt(self, o: Self) -> Self::Mask {
        let mut r = [false; L];
        for i in 0..L {
            r[i] = self.0[i] < o.0[i];
        }
        LaneMask(r)
    }
    #[inline(always)]
    fn le(self, o: Self) -> Self::Mask {
        let mut r = [false; L];
        for i in 0..L {
            r[i] = self.0[i] <= o.0[i];
        }
        LaneMask(r)
    }
    #[inline(always)]
    fn ne(self, o: Self) -> Self::Mask {
        let mut r = [false; L];
        for i in 0..L {
            r[i] = self.0[i] != o.0[i];
        }
        LaneMask(r)
    }
    #[inline(always)]
    fn finite(self) -> Self::Mask {
        LaneMask(self.0.map(f64::is_finite))
    }
    #[inline(always)]
    fn all(m: Self::Mask) -> bool {
        m.0.iter().all(|&x| x)
    }
    #[inline(always)]
    fn select(m: Self::Mask, yes: Self, no: Self) -> Self {
        let mut r = no.0;
        for i in 0..L {
            r[i] = if m.0[i] { yes.0[i] } else { no.0[i] };
        }
        Lanes(r)
    }
}

#[inline(always)]
fn quartic_lanes<T: Real>(x: &[T; 8]) -> [T; 4] {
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

/// `P(z)` by Horner in complex arithmetic.
#[inline(always)]
fn horner<T: Real>(c: &[T; 4], zr: T, zi: T) -> (T, T) {
    let [c3, c2, c1, c0] = *c;
    let (mut pr, mut pi) = (zr + c3, zi);
    (pr, pi) = (pr * zr - pi * zi + c2, pr * zi + pi * zr);
    (pr, pi) = (pr * zr - pi * zi + c1, pr * zi + pi * zr);
    (pr * zr - pi * zi + c0, pr * zi + pi * zr)
}

/// One complex Newton step on the quartic at `z = (zr, zi)`: the step `P(z)/P'(z)`.
#[inline(always)]
fn newton_step<T: Real>(c: &[T; 4], zr: T, zi: T) -> (T, T) {
    let [c3, c2, c1, _] = *c;
    let (pr, pi) = horner(c, zr, zi);
    let (mut dr, mut di) = (T::splat(4.0) * zr + T::splat(3.0) * c3, T::splat(4.0) * zi);
    (dr, di) = (dr * zr - di * zi + T::splat(2.0) * c2, dr * zi + di * zr);
    (dr, di) = (dr * zr - di * zi + c1, dr * zi + di * zr);
    let inv = T::splat(1.0) / (dr * dr + di * di);
    ((pr * dr + pi * di) * inv, (pi * dr - pr * di) * inv)
}

/// `sum |c_k| |z|^k` with `c_4 = 1`: the scale of the Horner rounding error of `P(z)`.
#[inline(always)]
fn horner_scale<T: Real>(c: &[T; 4], modulus: T) -> T {
    let [c3, c2, c1, c0] = *c;
    (((modulus + c3.abs()) * modulus + c2.abs()) * modulus + c1.abs()) * modulus + c0.abs()
}

/// `|P(z)/P'(z)|^2 / |z|^2` where `ok`, infinite elsewhere: how good a Newton start `z` is.
#[inline(always)]
fn relative_step<T: Real>(c: &[T; 4], ok: T::Mask, re: T, im: T) -> T {
    let (dr, di) = newton_step(c, re, im);
    let r = (dr * dr + di * di) / (re * re + im * im);
    T::select(ok & r.finite(), r, T::splat(f64::INFINITY))
}

/// A polished root and whether its convergence test passed.
#[derive(Clone, Copy)]
struct Polished<T: Real> {
    re: T,
    im: T,
    converged: T::Mask,
}

/// `N` Newton steps from `(re, im)`, straight-line. Converged when the last step is below
/// [`STEP_TOLERANCE`] of the root and either contracted by [`CONTRACTION`] on the step before (quadratic
/// convergence under way, so the error left is of the order of the step squared) or is at rounding level
/// ([`NOISE_FLOOR`]); and the residual `|P|` at the result is within its rounding bound.
#[inline(always)]
fn polish<T: Real, const N: usize>(c: &[T; 4], mut re: T, mut im: T) -> Polished<T> {
    let mut last = T::splat(f64::INFINITY);
    let mut before_last = T::splat(f64::INFINITY);
    for _ in 0..N {
        let (dr, di) = newton_step(c, re, im);
        re = re - dr;
        im = im - di;
        before_last = last;
        last = dr * dr + di * di;
    }
    let m2 = re * re + im * im;
    let (pr, pi) = horner(c, re, im);
    let bound = T::splat(RESIDUAL_BOUND * f64::EPSILON) * horner_scale(c, m2.sqrt());
    let small = last.le(T::splat(STEP_TOLERANCE * STEP_TOLERANCE) * m2);
    let contracted = last.le(T::splat(CONTRACTION * CONTRACTION) * before_last);
    let noise = last.le(T::splat(NOISE_FLOOR * NOISE_FLOOR) * m2);
    let residual = (pr * pr + pi * pi).le(bound * bound);
    Polished {
        re,
        im,
        converged: small & (contracted | noise) & residual,
    }
}

/// The roots the structured kernel found, or the fallback reason (`reason != 0`), for one airplane (`T =
/// f64`) or several.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct KernelRoots<T> {
    /// The phugoid root in the upper half-plane, or the larger of two real roots (`ph_im == 0`).
    pub ph_re: T,
    pub ph_im: T,
    /// The smaller root of a real phugoid pair (`ph_im == 0`; `ph_re` is then the larger).
    pub ph_re2: T,
    /// Short period: the upper root of a complex pair (`sp_im > 0`), or the first real root (`sp_im = 0`).
    pub sp_re: T,
    pub sp_im: T,
    /// The second real short-period root when `sp_im == 0`.
    pub sp_re2: T,
    /// 0, or a [`Fallback`] code, as a float.
    pub reason: T,
}

/// The structured solve of one airplane.
#[inline(always)]
pub(crate) fn kernel<const POLISH_SP: bool>(x: &[f64; 8]) -> KernelRoots<f64> {
    kernel_lanes::<f64, POLISH_SP>(x)
}

/// The structured solve, `x = Derivatives::to_array()` (lane-wise), in straight-line code: no early exit,
/// selects instead of branches.
///
/// `POLISH_SP = false` skips the Newton polish of the short-period roots (the phugoid-only batch needs the
/// short-period frequency only for the separation test, which the deflated quadratic gives well enough).
#[inline(always)]
pub(crate) fn kernel_lanes<T: Real, const POLISH_SP: bool>(x: &[T; 8]) -> KernelRoots<T> {
    let [rx, rz, _rm, rg, rxa, rza, rma, rmq] = *x;
    let c = quartic_lanes(x);
    let zero = T::splat(0.0);
    let half_ = T::splat(0.5);

    // First candidate start: Eq. (34) with the ratios of Eqs. (35)-(37).
    let den = rma - rza * rmq;
    let stability = rma / den;
    let pitch_damping = rxa * rmq / den;
    let phase_divergence = rg * stability * (rza + rmq) / den;
    let h = half_ * rz;
    let xr = rx / rz + pitch_damping;
    let under = -(T::splat(4.0) * rg / rz) * stability - xr * xr;
    let e_re = h * (xr - phase_divergence);
    let e_im = h.abs() * under.max(zero).sqrt();
    let eq34_ok = zero.lt(under) & e_re.finite() & e_im.finite() & zero.lt(e_im);
    // Second candidate: the low-frequency quadratic of the quartic, c2 l^2 + c1 l + c0 = 0 (the two
    // high-order terms dropped, an error of order (omega_ph / omega_sp)^2). Unlike Eq. (34) it keeps R_M.
    let q_disc = T::splat(4.0) * c[1] * c[3] - c[2] * c[2];
    let q_re = -half_ * c[2] / c[1];
    let q_im = half_ * q_disc.max(zero).sqrt() / c[1].abs();
    let quad_ok = zero.lt(q_disc) & q_re.finite() & q_im.finite() & zero.lt(q_im);
    // Of the two, start from the one with the smaller relative Newton step.
    let step34 = relative_step(&c, eq34_ok, e_re, e_im);
    let step_q = relative_step(&c, quad_ok, q_re, q_im);
    let start_ok = eq34_ok | quad_ok;
    let use34 = step34.le(step_q);
    // A harmless start where neither applies, so that the straight-line code stays finite.
    let start_re = T::select(start_ok, T::select(use34, e_re, q_re), zero);
    let start_im = T::select(start_ok, T::select(use34, e_im, q_im), T::splat(1.0));

    // Complex branch: an oscillatory phugoid.
    let ph = polish::<T, PHUGOID_ITERATIONS>(&c, start_re, start_im);
    let ph_im = ph.im.abs();
    let ph_oscillatory = (T::splat(1e-9) * ph.re.abs()).lt(ph_im);
    let osc =
        short_period::<T, POLISH_SP>(&c, T::splat(-2.0) * ph.re, ph.re * ph.re + ph_im * ph_im);
    let osc_finite = ph.re.finite() & ph_im.finite() & osc.finite;

    // Complex-branch reason, lowest code wins: select in reverse order of priority.
    let code = |f: Fallback| T::splat(f64::from(f.code()));
    let mut reason = zero;
    reason = T::select(osc.separated, reason, code(Fallback::RootsClose));
    reason = T::select(ph_oscillatory, reason, code(Fallback::NotOscillatory));
    reason = T::select(
        ph.converged & osc.converged,
        reason,
        code(Fallback::NoConvergence),
    );
    reason = T::select(start_ok, reason, code(Fallback::NoStartingPoint));
    reason = T::select(osc_finite, reason, code(Fallback::NonFinite));
    let osc_ok = reason.le(zero);
    if T::all(osc_ok) {
        // The common case, every lane answered: skip the real branch.
        return KernelRoots {
            ph_re: ph.re,
            ph_im,
            ph_re2: ph.re,
            sp_re: osc.re,
            sp_im: osc.im,
            sp_re2: osc.re2,
            reason,
        };
    }
    // Real branch: a phugoid split into two real roots, from the real roots of the low-frequency quadratic
    // (t = -(c1 + sign(c1) sqrt(disc)) / 2 without cancellation; roots t / c2 and c0 / t).
    let r_disc = -q_disc;
    let real_start = zero.le(r_disc) & c[1].ne(zero);
    let sq = r_disc.max(zero).sqrt();
    let t = -half_ * (c[2] + T::select(zero.le(c[2]), sq, -sq));
    let x1 = T::select(real_start, t / c[1], zero);
    let x2 = T::select(real_start & t.ne(zero), c[3] / t, zero);
    let r1 = polish_real::<T, PHUGOID_ITERATIONS>(&c, x1);
    let r2 = polish_real::<T, PHUGOID_ITERATIONS>(&c, x2);
    let r_big = r1.re.abs().max(r2.re.abs());
    // Two distinct roots (not one root found twice, not a near-double root) and both away from the two
    // rigid-body roots at zero: a root within 1e-3 of the short-period frequency of zero is ill-conditioned
    // in the 6x6 problem (it nearly forms a triple root with them), where the generic path can be off by
    // 1e-7 relative (the structured root is right, checked at 50 digits) and agreement cannot be claimed.
    let distinct = (T::splat(1e-6) * r_big).lt((r1.re - r2.re).abs());
    let real = short_period::<T, POLISH_SP>(&c, -(r1.re + r2.re), r1.re * r2.re);
    let away_from_zero = (T::splat(1e-3) * real.omega2.sqrt()).lt(r1.re.abs().min_of(r2.re.abs()));
    // Identification as the generic path does it: with a complex short period the real pair is the
    // phugoid when its undamped frequency is the lower (the separation test); with four real roots the
    // phugoid is the two nearest zero, so both must lie within the separation of the short-period roots.
    let four_real_ok =
        !real.complex & r_big.le(T::splat(SEPARATION) * real.re.abs().min_of(real.re2.abs()));
    let real_ok = real_start
        & r1.converged
        & r2.converged
        & distinct
        & away_from_zero
        & real.converged
        & real.separated
        & (real.complex | four_real_ok)
        & r1.re.finite()
        & r2.re.finite()
        & real.finite;

    // The real branch answers where the complex one does not (both cannot pass: each requires its phugoid
    // pair to be the lower-frequency one).
    let use_real = !osc_ok & real_ok;
    let pick = |a: T, b: T| T::select(use_real, a, b);
    KernelRoots {
        // Real phugoid: the dominant (larger) root first.
        ph_re: pick(r1.re.max(r2.re), ph.re),
        ph_im: pick(zero, ph_im),
        ph_re2: pick(r1.re.min_of(r2.re), ph.re),
        sp_re: pick(real.re, osc.re),
        sp_im: pick(real.im, osc.im),
        sp_re2: pick(real.re2, osc.re2),
        reason: pick(zero, reason),
    }
}

/// `N` real Newton steps from `x`, with the convergence test of [`polish`]. Straight-line.
#[inline(always)]
fn polish_real<T: Real, const N: usize>(c: &[T; 4], mut x: T) -> Polished<T> {
    let [c3, c2, c1, c0] = *c;
    let mut last = T::splat(f64::INFINITY);
    let mut before_last = T::splat(f64::INFINITY);
    for _ in 0..N {
        let p = (((x + c3) * x + c2) * x + c1) * x + c0;
        let dp = ((T::splat(4.0) * x + T::splat(3.0) * c3) * x + T::splat(2.0) * c2) * x + c1;
        let dx = p / dp;
        x = x - dx;
        before_last = last;
        last = dx * dx;
    }
    let m2 = x * x;
    let p = (((x + c3) * x + c2) * x + c1) * x + c0;
    let bound = T::splat(RESIDUAL_BOUND * f64::EPSILON) * horner_scale(c, x.abs());
    let small = last.le(T::splat(STEP_TOLERANCE * STEP_TOLERANCE) * m2);
    let contracted = last.le(T::splat(CONTRACTION * CONTRACTION) * before_last);
    let noise = last.le(T::splat(NOISE_FLOOR * NOISE_FLOOR) * m2);
    let residual = (p * p).le(bound * bound);
    Polished {
        re: x,
        im: T::splat(0.0),
        converged: small & (contracted | noise) & residual,
    }
}

/// The short period from the quartic and the phugoid factor `lambda^2 + a lambda + b`.
#[derive(Clone, Copy)]
struct ShortPeriod<T: Real> {
    /// Upper root of a complex pair, or the larger-magnitude real root.
    re: T,
    im: T,
    /// The other real root (for a complex pair, `re` again).
    re2: T,
    complex: T::Mask,
    converged: T::Mask,
    /// Undamped frequency squared: `|l|^2` for a pair, `|l1 l2|` for real roots.
    omega2: T,
    /// The phugoid's undamped frequency within [`SEPARATION`] of it.
    separated: T::Mask,
    finite: T::Mask,
}

/// Deflation `P = (l^2 + a l + b)(l^2 + b1 l + b0)` (phugoid factor first: the small roots deflated first
/// is the stable order), the quadratic's roots, polished by Newton on `P` when `POLISH_SP`.
#[inline(always)]
fn short_period<T: Real, const POLISH_SP: bool>(c: &[T; 4], a: T, b: T) -> ShortPeriod<T> {
    let zero = T::splat(0.0);
    let b1 = c[0] - a;
    let b0 = c[1] - b - a * b1;
    let half = T::splat(-0.5) * b1;
    let disc = half * half - b0;
    let complex = disc.lt(zero);
    let root = disc.abs().sqrt();
    // Real roots without cancellation: the larger in magnitude first, the other from the product.
    let big = half + T::select(zero.le(half), root, -root);
    let small = T::select(big.ne(zero), b0 / big, zero);
    let s1_re = T::select(complex, half, big);
    let s1_im = T::select(complex, root, zero);
    let s2_re = T::select(complex, half, small);
    let s2_im = T::select(complex, -root, zero);
    let (sp, sp2) = if POLISH_SP {
        (
            polish::<T, SHORT_PERIOD_ITERATIONS>(c, s1_re, s1_im),
            polish::<T, SHORT_PERIOD_ITERATIONS>(c, s2_re, s2_im),
        )
    } else {
        let yes = zero.le(zero);
        (
            Polished {
                re: s1_re,
                im: s1_im,
                converged: yes,
            },
            Polished {
                re: s2_re,
                im: s2_im,
                converged: yes,
            },
        )
    };
    // A complex pair stays a pair: only its upper root is used, and the second polish is ignored.
    let converged = sp.converged & (complex | sp2.converged);
    let im = T::select(complex, sp.im.abs(), zero);
    let re2 = T::select(complex, sp.re, sp2.re);
    let omega2 = T::select(complex, sp.re * sp.re + im * im, (sp.re * sp2.re).abs());
    ShortPeriod {
        re: sp.re,
        im,
        re2,
        complex,
        converged,
        omega2,
        separated: b.abs().le(T::splat(SEPARATION * SEPARATION) * omega2),
        finite: sp.re.finite() & im.finite() & re2.finite(),
    }
}

/// The unnormalized closed-form eigenvector `(v, alpha, q, xi, zeta, theta)` for `lambda` (module docs),
/// interleaved `[re, im]`, and whether it is free of cancellation (its `(v, alpha, q)` part not below `1e-8`
/// of the size of the terms that form it).
#[inline(always)]
pub(crate) fn raw_vector(x: &[f64; 8], lr: f64, li: f64) -> ([f64; 12], bool) {
    raw_vector_lanes::<f64>(x, lr, li)
}

/// [`raw_vector`], lane-wise.
#[inline(always)]
pub(crate) fn raw_vector_lanes<T: Real>(x: &[T; 8], lr: T, li: T) -> ([T; 12], T::Mask) {
    let [_rx, rz, rm, _rg, _rxa, rza, rma, rmq] = *x;
    let s = rza + rmq;
    let p = rza * rmq - rma;
    // v = D(lambda) = lambda^2 - s lambda + p.
    let vr = lr * lr - li * li - s * lr + p;
    let vi = T::splat(2.0) * lr * li - s * li;
    // alpha = R_z (lambda - R_M,q) + R_M; q = R_M (lambda - R_z,alpha) + R_z R_M,alpha.
    let ar = rz * (lr - rmq) + rm;
    let ai = rz * li;
    let qr = rm * (lr - rza) + rz * rma;
    let qi = rm * li;
    // 1 / lambda.
    let m2 = lr * lr + li * li;
    let inv = T::splat(1.0) / m2;
    let (ir, ii) = (lr * inv, -li * inv);
    let mul = |xr: T, xi: T| (xr * ir - xi * ii, xr * ii + xi * ir);
    let (xir, xii) = mul(vr, vi);
    let (thr, thi) = mul(qr, qi);
    let (zr, zi) = mul(ar - thr, ai - thi);
    let modulus = m2.sqrt();
    let scale = modulus * modulus
        + s.abs() * modulus
        + p.abs()
        + rz.abs() * (modulus + rmq.abs())
        + rm.abs() * (T::splat(1.0) + modulus + rza.abs())
        + (rz * rma).abs();
    let size = vr * vr + vi * vi + ar * ar + ai * ai + qr * qr + qi * qi;
    let sound = (T::splat(1e-16) * scale * scale).lt(size);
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
    if let Some(reason) = Fallback::from_code(k.reason as u8) {
        return Err(reason);
    }
    let phugoid = if k.ph_im > 0.0 {
        Roots::Oscillatory(PerTau(Complex64::new(k.ph_re, k.ph_im)))
    } else {
        Roots::from_pair(k.ph_re.into(), k.ph_re2.into())
    };
    let short_period = if k.sp_im > 0.0 {
        Roots::Oscillatory(PerTau(Complex64::new(k.sp_re, k.sp_im)))
    } else {
        Roots::from_pair(k.sp_re.into(), k.sp_re2.into())
    };
    assemble(d, phugoid, short_period).ok_or(Fallback::DegenerateVector)
}

/// The solution from the two identified pairs: the rigid pair as exact zeros and the closed-form
/// eigenvector of each pair's dominant root; `None` where an eigenvector formula cancels.
fn assemble(d: &Derivatives, phugoid: Roots, short_period: Roots) -> Option<ExactSolution> {
    let ph_vector = eigenvector(d, phugoid.dominant())?;
    let sp_vector = eigenvector(d, short_period.dominant())?;
    let [p1, p2] = phugoid.both();
    let [s1, s2] = short_period.both();
    let zero = Complex64::new(0.0, 0.0);
    Some(ExactSolution {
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

// ---------------------------------------------------------------------------------------------------------
// Second tier: where the fast kernel declines.

/// Bairstow steps at most on each quadratic factor (from Schur roots correct to about `sqrt(eps)` near a
/// double root and to rounding elsewhere, quadratic convergence needs two to four).
pub const BAIRSTOW_ITERATIONS: usize = 12;

/// Maximum QR sweeps of the 4x4 Schur decomposition (a bound for pathological input).
const MAX_SCHUR_ITERATIONS_4: usize = 1_000;

/// The quadratic factor `lambda^2 + u lambda + v` of the quartic `c`, polished by Bairstow's method: Newton
/// on `(u, v)` for a zero remainder of `P / (lambda^2 + u lambda + v)`. Converges quadratically whenever the
/// factor and its cofactor share no root — in particular when the factor's own two roots coincide (a
/// critically damped mode), where Newton on `P` itself is only linear. `None` when the steps do not shrink
/// to rounding level (the test of the fast kernel's Newton polish: last step below [`STEP_TOLERANCE`] of
/// the factor's scale and contracted by [`CONTRACTION`] or at [`NOISE_FLOOR`]) or anything is not finite.
///
/// With `P = (lambda^2 + q1 lambda + q0)(lambda^2 + u lambda + v) + r1 lambda + r0` and the cofactor
/// reduced, `Q = F + s1 lambda + s0`, the Jacobian of the remainder is (from `dP = 0`, reduced mod `F`)
/// `d(r1, r0)/du = (-(s0 - u s1), v s1)`, `d(r1, r0)/dv = (-s1, -s0)`.
pub fn bairstow(c: &[f64; 4], mut u: f64, mut v: f64) -> Option<(f64, f64)> {
    let [c3, c2, c1, c0] = *c;
    let mut last = f64::INFINITY;
    let mut before_last = f64::INFINITY;
    for _ in 0..BAIRSTOW_ITERATIONS {
        let q1 = c3 - u;
        let q0 = c2 - u * q1 - v;
        let r1 = c1 - u * q0 - v * q1;
        let r0 = c0 - v * q0;
        let (s1, s0) = (q1 - u, q0 - v);
        let (j11, j12) = (-(s0 - u * s1), -s1);
        let (j21, j22) = (v * s1, -s0);
        let det = j11 * j22 - j12 * j21;
        let du = -(r1 * j22 - j12 * r0) / det;
        let dv = -(j11 * r0 - j21 * r1) / det;
        if !(du.is_finite() && dv.is_finite()) {
            // A zero remainder already (det = 0 only with a shared root): keep what is there when exact.
            if r1 == 0.0 && r0 == 0.0 {
                break;
            }
            return None;
        }
        u += du;
        v += dv;
        // The step relative to the factor's scale: its undamped frequency m for u, m^2 for v.
        let m2 = v.abs().max(0.25 * u * u);
        before_last = last;
        last = (du * du) / m2 + (dv * dv) / (m2 * m2);
        if last <= (NOISE_FLOOR * NOISE_FLOOR) * 1e-2 {
            break;
        }
    }
    let small = last <= STEP_TOLERANCE * STEP_TOLERANCE;
    let contracted = last <= CONTRACTION * CONTRACTION * before_last;
    let noise = last <= NOISE_FLOOR * NOISE_FLOOR;
    (u.is_finite() && v.is_finite() && small && (contracted || noise)).then_some((u, v))
}

/// The roots of `lambda^2 + u lambda + v`, without cancellation: a conjugate pair, or two real roots (the
/// larger in magnitude from the formula, the other from the product).
fn factor_roots(u: f64, v: f64) -> Roots {
    let half = -0.5 * u;
    let disc = half * half - v;
    if disc < 0.0 {
        Roots::Oscillatory(PerTau(Complex64::new(half, (-disc).sqrt())))
    } else {
        let big = half + disc.sqrt().copysign(half);
        let small = if big != 0.0 { v / big } else { 0.0 };
        Roots::from_pair(big.into(), small.into())
    }
}

/// `a b - c d` to about one rounding error (Kahan's algorithm with fused multiply-adds).
fn difference_of_products(a: f64, b: f64, c: f64, d: f64) -> f64 {
    let w = c * d;
    let e = (-c).mul_add(d, w);
    let f = a.mul_add(b, -w);
    f + e
}

/// `|P(lambda)|` within its rounding bound (`RESIDUAL_BOUND eps sum |c_k| |lambda|^k`).
fn residual_ok(c: &[f64; 4], l: Complex64) -> bool {
    let (pr, pi) = horner(c, l.re, l.im);
    let bound = RESIDUAL_BOUND * f64::EPSILON * horner_scale(c, l.norm());
    (pr * pr + pi * pi).sqrt() <= bound
}

/// The real roots of the monic cubic `y^3 + b y^2 + c y + d` (one or three), by Cardano's formula without
/// cancellation or the trigonometric form. A start, not an answer: it is only used through [`bairstow`].
fn cubic_real_roots(b: f64, c: f64, d: f64) -> ([f64; 3], usize) {
    let shift = b / 3.0;
    let p = c - b * shift;
    let q = (2.0 * shift * shift - c) * shift + d;
    let disc = 0.25 * q * q + p * p * p / 27.0;
    if disc > 0.0 || p == 0.0 {
        let w = -0.5 * q - disc.max(0.0).sqrt().copysign(q);
        let u = w.cbrt();
        let t = if u != 0.0 { u - p / (3.0 * u) } else { 0.0 };
        ([t - shift, 0.0, 0.0], 1)
    } else {
        let r = 2.0 * (-p / 3.0).sqrt();
        let cos3 = (3.0 * q / (p * r)).clamp(-1.0, 1.0);
        let phi = cos3.acos() / 3.0;
        let k = 2.0 * std::f64::consts::PI / 3.0;
        (
            [
                r * phi.cos() - shift,
                r * (phi - k).cos() - shift,
                r * (phi + k).cos() - shift,
            ],
            3,
        )
    }
}

/// Starting roots for the second tier in closed form (no iteration): the quartic split into two real
/// quadratic factors `(l^2 + p1 l + q1)(l^2 + p2 l + q2)` through a real root `y = q1 + q2` of its
/// resolvent cubic `y^3 - c2 y^2 + (c3 c1 - 4 c0) y - (c3^2 c0 - 4 c2 c0 + c1^2) = 0` (Ferrari), the root
/// chosen that makes both factors real. Rounding can make these starts poor (a root near zero, a
/// near-double root); the polish and its checks decide, and the Schur start is the fallback.
fn closed_form_roots(c: &[f64; 4]) -> Option<[Complex64; 4]> {
    let [a, b, cc, d] = *c;
    let (ys, n) = cubic_real_roots(-b, a * cc - 4.0 * d, 4.0 * b * d - a * a * d - cc * cc);
    // The resolvent root making both discriminants non-negative (relative to their terms), best first.
    let mut best: Option<(f64, f64)> = None;
    for &y in &ys[..n] {
        let dp = (a * a - 4.0 * (b - y)) / (a * a + 4.0 * (b - y).abs());
        let dq = (y * y - 4.0 * d) / (y * y + 4.0 * d.abs());
        let score = dp.min(dq);
        if score.is_finite() && best.is_none_or(|(s, _)| score > s) {
            best = Some((score, y));
        }
    }
    let (score, y) = best?;
    if score < -1e-8 {
        return None;
    }
    let sp = (a * a - 4.0 * (b - y)).max(0.0).sqrt();
    let sq = (y * y - 4.0 * d).max(0.0).sqrt();
    let (p1, p2) = (0.5 * (a + sp), 0.5 * (a - sp));
    let (mut q1, mut q2) = (0.5 * (y + sq), 0.5 * (y - sq));
    // Match the q's to the p's by the l^1 coefficient, p1 q2 + p2 q1 = c1.
    if (p1 * q1 + p2 * q2 - cc).abs() < (p1 * q2 + p2 * q1 - cc).abs() {
        std::mem::swap(&mut q1, &mut q2);
    }
    let [r1, r2] = factor_roots(p1, q1).both();
    let [r3, r4] = factor_roots(p2, q2).both();
    let r = [r1, r2, r3, r4];
    r.iter()
        .all(|z| z.re.is_finite() && z.im.is_finite())
        .then_some(r)
}

/// The four eigenvalues of the 4x4 block `B` in `(v, alpha, q, theta)` of Eq. (1) (the roots of
/// [`quartic`]), by nalgebra's real Schur decomposition of the balanced block.
pub fn block_eigenvalues(d: &Derivatives) -> Option<[Complex64; 4]> {
    #[rustfmt::skip]
    let mut b = nalgebra::Matrix4::new(
        d.rx, d.rx_alpha, 0.0,      -d.rg,
        d.rz, d.rz_alpha, 1.0,      0.0,
        d.rm, d.rm_alpha, d.rm_q,   0.0,
        0.0,  0.0,        1.0,      0.0,
    );
    super::generic::balance(&mut b);
    let schur = nalgebra::Schur::try_new(b, f64::EPSILON, MAX_SCHUR_ITERATIONS_4)?;
    let ev = schur.complex_eigenvalues();
    Some([ev[0], ev[1], ev[2], ev[3]])
}

/// The second tier of [`super::solve`], for the airplanes the fast kernel declines: four starting roots
/// of the quartic, paired and identified as [`super::identify_modes`] does, each pair's quadratic factor
/// polished by [`bairstow`] on the quartic, the closed-form eigenvectors ([`eigenvector`]). The starts come
/// from the quartic in closed form (Ferrari's resolvent cubic, cheap) and, where the polish from those
/// does not pass its checks, from the Schur decomposition of the balanced 4x4 block
/// ([`block_eigenvalues`], robust).
///
/// `None` (then the generic 6x6 path answers) when, from both starts: the Schur decomposition fails or is
/// not finite; a factor does not converge; the polished factors do not multiply back to the quartic (to
/// `1e-10` of each coefficient's scale: both iterations found the same factor, or a different one); a
/// polished root's residual is above its rounding bound or it moved more than `1e-4` of its size from its
/// start (a different root); the pairing of the polished roots differs from the factors (the
/// identification would not be the generic path's); the two modes' undamped frequencies are within `1e-8`
/// of each other (the identification is decided by rounding there); an eigenvector formula cancels.
pub fn solve_polished(d: &Derivatives) -> Option<ExactSolution> {
    let mut c = quartic(d);
    // c0 = R_g (R_z R_M,alpha - R_M R_z,alpha) with the difference of products formed without cancellation
    // (Kahan's fused-multiply-add form): a root near zero (statically near-neutral airplanes) is about
    // -c0 / c1, and the plain difference loses the digits the two products share (about 5e-12 relative
    // on such a root, 50-digit check in `tests/structured_polished.rs`). `mul_add` is correctly rounded
    // with or without a hardware FMA, so the result does not depend on the processor.
    c[3] = d.rg * difference_of_products(d.rz, d.rm_alpha, d.rm, d.rz_alpha);
    if !c.iter().all(|x| x.is_finite()) {
        return None;
    }
    if let Some(s) = closed_form_roots(&c).and_then(|ev| polish_from(d, &c, ev)) {
        return Some(s);
    }
    let ev = block_eigenvalues(d)?;
    polish_from(d, &c, ev)
}

/// The second tier from the starting roots `ev` (see [`solve_polished`]).
fn polish_from(d: &Derivatives, c: &[f64; 4], ev: [Complex64; 4]) -> Option<ExactSolution> {
    if !ev.iter().all(|z| z.re.is_finite() && z.im.is_finite()) {
        return None;
    }
    let c = *c;
    let (ph0, sp0) = super::generic::identify_pairs(ev);
    let factor = |r: Roots| {
        let [a, b] = r.both();
        (-(a + b).re, (a * b).re)
    };
    let (u1, v1) = factor(ph0);
    let (u2, v2) = factor(sp0);
    let (u1, v1) = bairstow(&c, u1, v1)?;
    let (u2, v2) = bairstow(&c, u2, v2)?;
    // The two factors multiply back to the quartic: (l^2 + u1 l + v1)(l^2 + u2 l + v2).
    let product = [u1 + u2, v1 + u1 * u2 + v2, u1 * v2 + u2 * v1, v1 * v2];
    let scales = [
        u1.abs() + u2.abs(),
        v1.abs() + (u1 * u2).abs() + v2.abs(),
        (u1 * v2).abs() + (u2 * v1).abs(),
        (v1 * v2).abs(),
    ];
    for k in 0..4 {
        if (product[k] - c[k]).abs() > 1e-10 * scales[k] {
            return None;
        }
    }
    let phugoid = factor_roots(u1, v1);
    let short_period = factor_roots(u2, v2);
    let [p1, p2] = phugoid.both();
    let [s1, s2] = short_period.both();
    let polished = [p1, p2, s1, s2];
    let start = [ph0.both(), sp0.both()].concat();
    for (l, l0) in polished.iter().zip(&start) {
        let near = (l - l0).norm() <= 1e-4 * l.norm().max(l0.norm());
        if !(residual_ok(&c, *l) && near) {
            return None;
        }
    }
    if super::generic::identify_pairs(polished) != (phugoid, short_period) {
        return None;
    }
    let (wp, ws) = (
        phugoid.undamped_frequency(),
        short_period.undamped_frequency(),
    );
    if (wp - ws).abs() <= 1e-8 * ws {
        return None;
    }
    assemble(d, phugoid, short_period)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cancelling_eigenvector_formula_is_detected() {
        // With R_z = R_M = 0, alpha and q of the formula vanish, and at a root of
        // D(lambda) = lambda^2 - s lambda + p so does v: the formula gives the zero vector.
        let d = Derivatives {
            rz: 0.0,
            rm: 0.0,
            ..Derivatives::PAPER
        };
        let s = d.rz_alpha + d.rm_q;
        let p = d.rz_alpha * d.rm_q - d.rm_alpha;
        let disc = s * s / 4.0 - p;
        let root = if disc < 0.0 {
            Complex64::new(s / 2.0, (-disc).sqrt())
        } else {
            Complex64::new(s / 2.0 + disc.sqrt(), 0.0)
        };
        let (_, sound) = raw_vector(&d.to_array(), root.re, root.im);
        assert!(!sound);
        assert_eq!(eigenvector(&d, root), None);
        // Away from that root the same airplane gives a sound vector.
        let (_, sound) = raw_vector(&d.to_array(), 0.01, 0.02);
        assert!(sound);
    }

    #[test]
    fn cubic_real_roots_one_and_three() {
        // (y - 1)(y - 2)(y - 3) = y^3 - 6 y^2 + 11 y - 6.
        let (mut r, n) = cubic_real_roots(-6.0, 11.0, -6.0);
        assert_eq!(n, 3);
        r.sort_by(f64::total_cmp);
        for (x, e) in r.iter().zip([1.0, 2.0, 3.0]) {
            assert!((x - e).abs() < 1e-14, "{r:?}");
        }
        // y^3 - 8 = (y - 2)(y^2 + 2 y + 4): one real root.
        let (r, n) = cubic_real_roots(0.0, 0.0, -8.0);
        assert_eq!(n, 1);
        assert!((r[0] - 2.0).abs() < 1e-15, "{r:?}");
    }

    #[test]
    fn closed_form_and_schur_starts_polish_to_the_same_factors() {
        // The paper's airplane and a nearly critically damped phugoid (tests/structured_polished.rs).
        let critical = Derivatives::from_array([
            -0.0009613939775402494,
            -0.0028978459909556765,
            -7.452040580246903e-05,
            0.004099321715078992,
            0.0003771190670847139,
            -0.05039760829985929,
            -0.0013663749184466257,
            -0.054345874897383135,
        ]);
        for d in [Derivatives::PAPER, critical] {
            let c = quartic(&d);
            let closed = closed_form_roots(&c).and_then(|ev| polish_from(&d, &c, ev));
            let schur = block_eigenvalues(&d).and_then(|ev| polish_from(&d, &c, ev));
            let (Some(a), Some(b)) = (closed, schur) else {
                panic!("both starts should pass: {closed:?} {schur:?}");
            };
            for (x, y) in a.eigenvalues.iter().zip(&b.eigenvalues) {
                assert!((x - y).norm() <= 1e-13 * y.norm(), "{x} vs {y}");
            }
        }
    }

    #[test]
    fn codes_round_trip() {
        for f in Fallback::ALL {
            assert_eq!(Fallback::from_code(f.code()), Some(f));
        }
        assert_eq!(Fallback::from_code(0), None);
        assert_eq!(Fallback::from_code(7), None);
    }
}
