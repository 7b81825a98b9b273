//! The structured solver's inputs: the paper's eight derivatives of Eq. (1), or the full model's
//! ([`crate::longitudinal`]) prepared lane-wise, with the closed-form quartic of each.
//!
//! The kernel and the polished tier see a point only through its quartic `[c3, c2, c1, c0]` and whether it
//! is valid ([`KernelInput`]); the eigenvector formula through [`VectorInput`]. The full model's quartic is
//! that of [`crate::longitudinal::quartic`] (this is its one implementation): Eq. (1)'s quartic where every
//! new term of a point is zero (the paper's coefficients bit for bit), the full formula elsewhere.

use super::quartic::quartic_lanes;
use crate::longitudinal::FullDerivatives;
use crate::simd::Real;

/// `a + b`, and `a` itself where `b` is zero, lane-wise: the lane form of the full model's exact
/// reduction (a zero new term leaves the paper's value bit for bit, also for `a = -0.0`).
#[inline(always)]
pub(crate) fn plus<T: Real>(a: T, b: T) -> T {
    T::select(b.ne(T::splat(0.0)), a + b, a)
}

/// The terms of the full model beyond Eq. (1)'s matrix entries, lane-wise: the pitch-rate and alpha-dot
/// derivatives and the climb angle as `(sin gamma0, cos gamma0)` (the speed derivatives are folded into
/// R_x, R_z, R_M already).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Extras<T> {
    pub rx_q: T,
    pub rz_q: T,
    pub rz_alpha_dot: T,
    pub rm_alpha_dot: T,
    pub sin: T,
    pub cos: T,
}

impl<T: Real> Extras<T> {
    /// Every term zero, level flight: the paper's model.
    #[inline(always)]
    pub(crate) fn zero() -> Self {
        let zero = T::splat(0.0);
        Self {
            rx_q: zero,
            rz_q: zero,
            rz_alpha_dot: zero,
            rm_alpha_dot: zero,
            sin: zero,
            cos: T::splat(1.0),
        }
    }
}

/// A full-model point (or lanes of them) as the structured solver takes it: the effective eight
/// derivatives of [`FullDerivatives::effective`] (Eq. 1's order, [`crate::Derivatives::to_array`]) and
/// the [`Extras`].
#[derive(Debug, Clone, Copy)]
pub(crate) struct FullInput<T> {
    pub x: [T; 8],
    pub e: Extras<T>,
}

impl FullInput<f64> {
    /// The point `d` (sin and cos of its climb angle by [`FullDerivatives::climb_sin_cos`]).
    pub(crate) fn of(d: &FullDerivatives) -> Self {
        let (sin, cos) = d.climb_sin_cos();
        Self {
            x: d.effective().to_array(),
            e: Extras {
                rx_q: d.rx_q,
                rz_q: d.rz_q,
                rz_alpha_dot: d.rz_alpha_dot,
                rm_alpha_dot: d.rm_alpha_dot,
                sin,
                cos,
            },
        }
    }
}

/// What the kernel and the polished tier need of a point: its monic quartic and whether it is valid
/// input (never answered otherwise).
pub(crate) trait KernelInput<T: Real> {
    /// `[c3, c2, c1, c0]` of the monic characteristic quartic of the 4x4 block, per unit tau.
    fn quartic(&self) -> [T; 4];
    /// Every derivative finite, `R_g > 0` and (full model) a regular mass matrix.
    fn valid(&self) -> T::Mask;
}

/// A point's quartic and validity formed ahead of the kernel, which then needs only these: the kernel pass's
/// input where forming them from the point's inputs takes more registers than a lane group of the kernel
/// has beside them (the full model's fourteen inputs; [`crate::batch`] forms them in smaller groups).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Prepared<T: Real> {
    pub c: [T; 4],
    pub valid: T::Mask,
}

impl<T: Real> KernelInput<T> for Prepared<T> {
    #[inline(always)]
    fn quartic(&self) -> [T; 4] {
        self.c
    }
    #[inline(always)]
    fn valid(&self) -> T::Mask {
        self.valid
    }
}

/// The paper's eight derivatives, [`crate::Derivatives::to_array`].
impl<T: Real> KernelInput<T> for [T; 8] {
    #[inline(always)]
    fn quartic(&self) -> [T; 4] {
        quartic_lanes(self)
    }
    #[inline(always)]
    fn valid(&self) -> T::Mask {
        T::splat(0.0).lt(self[3]) & all_finite(self)
    }
}

impl<T: Real> KernelInput<T> for FullInput<T> {
    #[inline(always)]
    fn quartic(&self) -> [T; 4] {
        full_quartic_lanes(self)
    }
    #[inline(always)]
    fn valid(&self) -> T::Mask {
        let e = &self.e;
        let extras = [e.rx_q, e.rz_q, e.rz_alpha_dot, e.rm_alpha_dot, e.sin, e.cos];
        self.x.valid() & all_finite(&extras) & (T::splat(1.0) - e.rz_alpha_dot).ne(T::splat(0.0))
    }
}

/// Every value finite, as one test: the sum of the values times zero is zero, and NaN exactly where a value
/// is infinite or NaN. Why: one compare where a finiteness compare per value does not vectorize.
#[inline(always)]
fn all_finite<T: Real>(values: &[T]) -> T::Mask {
    let zero = T::splat(0.0);
    let sum = values.iter().fold(zero, |sum, &v| sum + v * zero);
    !sum.ne(zero)
}

/// The monic quartic of the full model's 4x4 block (the formula of [`crate::longitudinal::quartic`]'s
/// documentation), lane-wise: Eq. (1)'s coefficients ([`quartic_lanes`]) in every lane whose new terms
/// are all zero, the full formula elsewhere.
///
/// Why a choice per lane, not each new term added where it is non-zero: the paper's bits are what a point
/// without new terms must get, and one test of all its new terms costs less than a test per term.
#[inline(always)]
pub(crate) fn full_quartic_lanes<T: Real>(f: &FullInput<T>) -> [T; 4] {
    let full = full_formula(f);
    let e = &f.e;
    let one = T::splat(1.0);
    // Zero exactly where every new term is zero (and NaN where one is NaN: the full formula's lane).
    let new_terms = e.rx_q.abs()
        + e.rz_q.abs()
        + e.rz_alpha_dot.abs()
        + e.rm_alpha_dot.abs()
        + e.sin.abs()
        + (e.cos - one).abs();
    let has_new_terms = new_terms.ne(T::splat(0.0));
    if T::all(has_new_terms) {
        return full;
    }
    let paper = quartic_lanes(&f.x);
    std::array::from_fn(|k| T::select(has_new_terms, full[k], paper[k]))
}

/// The full model's quartic by its formula, each coefficient Eq. (1)'s first line in the same order and
/// the new terms added.
#[inline(always)]
fn full_formula<T: Real>(f: &FullInput<T>) -> [T; 4] {
    let [rx, rz, rm, rg, rxa, rza, rma, rmq] = f.x;
    let e = &f.e;
    let (rxq, rzq, rzad, rmad) = (e.rx_q, e.rz_q, e.rz_alpha_dot, e.rm_alpha_dot);
    let (sin, cos) = (e.sin, e.cos);
    let one = T::splat(1.0);
    let m = one - rzad;
    let z = one + rzq;
    let s = rza + rmq;
    let p = rza * rmq - rma;

    let c3 = -(s + rx) + rzad * (rx + rmq) - rmad * z;
    let c2 = p + rx * s - rxa * rz - rzad * rx * rmq - rzq * rma - m * rxq * rm
        + rmad * (rx * z - rxq * rz + rg * sin);
    let c1 = -rx * p
        + rxa * (rz * rmq - rm)
        + rg * (cos * m * rm)
        + rzq * (rx * rma - rxa * rm)
        + rxq * (rza * rm - rz * rma)
        + rg * (cos * rmad * rz + sin * (rma - rmad * rx));
    let c0 = rg * (cos * (rz * rma - rm * rza) + sin * (rm * rxa - rma * rx));
    let inv_m = one / m;
    [c3 * inv_m, c2 * inv_m, c1 * inv_m, c0 * inv_m]
}

/// What the closed-form eigenvector needs of a point (module documentation of [`super::vector`]).
pub(crate) trait VectorInput<T: Real> {
    /// The unnormalized eigenvector for `lr + i li`, interleaved, and whether it is sound.
    fn raw_vector(&self, lr: T, li: T) -> ([T; 12], T::Mask);
}

impl<T: Real> VectorInput<T> for [T; 8] {
    #[inline(always)]
    fn raw_vector(&self, lr: T, li: T) -> ([T; 12], T::Mask) {
        super::vector::raw_vector_lanes(self, lr, li)
    }
}

impl<T: Real> VectorInput<T> for FullInput<T> {
    #[inline(always)]
    fn raw_vector(&self, lr: T, li: T) -> ([T; 12], T::Mask) {
        super::vector::raw_vector_model::<T, true>(&self.x, &self.e, lr, li)
    }
}
