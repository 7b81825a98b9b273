//! [`Lanes`]: `L` airplanes side by side as plain `f64` arrays, the portable [`Real`] arithmetic the
//! compiler vectorizes for whatever instruction set its caller is compiled for.

use super::{BlockWriter, Real, VectorGroup, VECTOR_LANES};
use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

/// `L` airplanes side by side.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Lanes<const L: usize>(pub [f64; L]);

/// A lane-wise condition: all bits set where true, none where false (the form SIMD compares produce, so
/// that a select is three bitwise operations).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct LaneMask<const L: usize>(pub [u64; L]);

impl<const L: usize> LaneMask<L> {
    #[inline(always)]
    fn from_fn(f: impl Fn(usize) -> bool) -> Self {
        let mut r = [0u64; L];
        for i in 0..L {
            r[i] = 0u64.wrapping_sub(u64::from(f(i)));
        }
        LaneMask(r)
    }
}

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
lane_op!(BitAnd, bitand, &, LaneMask, u64);
lane_op!(BitOr, bitor, |, LaneMask, u64);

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
            r[i] = super::max_of(self.0[i], o.0[i]);
        }
        Lanes(r)
    }
    #[inline(always)]
    fn min_of(self, o: Self) -> Self {
        let mut r = self.0;
        for i in 0..L {
            r[i] = super::min_of(self.0[i], o.0[i]);
        }
        Lanes(r)
    }
    #[inline(always)]
    fn lt(self, o: Self) -> Self::Mask {
        LaneMask::from_fn(|i| self.0[i] < o.0[i])
    }
    #[inline(always)]
    fn le(self, o: Self) -> Self::Mask {
        LaneMask::from_fn(|i| self.0[i] <= o.0[i])
    }
    #[inline(always)]
    fn ne(self, o: Self) -> Self::Mask {
        LaneMask::from_fn(|i| self.0[i] != o.0[i])
    }
    #[inline(always)]
    fn finite(self) -> Self::Mask {
        LaneMask::from_fn(|i| self.0[i].is_finite())
    }
    #[inline(always)]
    fn all(m: Self::Mask) -> bool {
        m.0.iter().fold(!0u64, |a, &x| a & x) != 0
    }
    #[inline(always)]
    fn select(m: Self::Mask, yes: Self, no: Self) -> Self {
        let mut r = no.0;
        for i in 0..L {
            r[i] = f64::from_bits((yes.0[i].to_bits() & m.0[i]) | (no.0[i].to_bits() & !m.0[i]));
        }
        Lanes(r)
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        Lanes(self.0.map(f))
    }
}

impl<const L: usize> Lanes<L> {
    /// `L` consecutive values of a slice. Panics if it is shorter.
    #[inline(always)]
    pub(crate) fn load(x: &[f64]) -> Self {
        let mut r = [0.0; L];
        r.copy_from_slice(&x[..L]);
        Lanes(r)
    }
}

impl VectorGroup for Lanes<VECTOR_LANES> {
    const POINTS: usize = VECTOR_LANES;
    #[inline(always)]
    fn load(x: &[f64]) -> Self {
        Lanes::load(x)
    }
    #[inline(always)]
    fn write(out: &mut BlockWriter, z: &[Self; 12]) {
        let mut points = [0.0; 12 * VECTOR_LANES];
        for l in 0..VECTOR_LANES {
            for j in 0..12 {
                points[12 * l + j] = z[j].0[l];
            }
        }
        out.push_block(&points);
    }
    #[inline(always)]
    fn lane(m: Self::Mask, l: usize) -> bool {
        m.0[l] != 0
    }
}
