//! [`Twice`]: two lane groups side by side as one, every operation issued on both halves.
//!
//! Why: a lane group's eigenvector is one chain of dependent divisions and square roots (the inverse of
//! lambda, the row-1 value of `v`, the normalization) longer than the processor looks ahead, so one group
//! at a time leaves it waiting on that chain. Two independent halves give it the second chain to work on
//! meanwhile. Each half's operations are its own, so the values are bit for bit those of the halves.

// Lane loops index several arrays in step: the plain form the vectorizer turns into SIMD.
#![allow(clippy::needless_range_loop)]

use super::{BlockWriter, Real, VectorGroup};
use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

/// Two groups (or two masks) side by side: `.0` the first points, `.1` the next.
#[derive(Clone, Copy)]
pub(super) struct Twice<T>(pub(super) T, pub(super) T);

macro_rules! both {
    ($tr:ident, $f:ident) => {
        impl<T: $tr<Output = T>> $tr for Twice<T> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                Twice(self.0.$f(o.0), self.1.$f(o.1))
            }
        }
    };
}
both!(Add, add);
both!(Sub, sub);
both!(Mul, mul);
both!(Div, div);
both!(BitAnd, bitand);
both!(BitOr, bitor);

impl<T: Neg<Output = T>> Neg for Twice<T> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Twice(-self.0, -self.1)
    }
}

impl<T: Not<Output = T>> Not for Twice<T> {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        Twice(!self.0, !self.1)
    }
}

impl<G: Real> Real for Twice<G> {
    type Mask = Twice<G::Mask>;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        Twice(G::splat(x), G::splat(x))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Twice(self.0.sqrt(), self.1.sqrt())
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Twice(self.0.abs(), self.1.abs())
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        Twice(self.0.max(o.0), self.1.max(o.1))
    }
    #[inline(always)]
    fn min_of(self, o: Self) -> Self {
        Twice(self.0.min_of(o.0), self.1.min_of(o.1))
    }
    #[inline(always)]
    fn lt(self, o: Self) -> Self::Mask {
        Twice(self.0.lt(o.0), self.1.lt(o.1))
    }
    #[inline(always)]
    fn le(self, o: Self) -> Self::Mask {
        Twice(self.0.le(o.0), self.1.le(o.1))
    }
    #[inline(always)]
    fn ne(self, o: Self) -> Self::Mask {
        Twice(self.0.ne(o.0), self.1.ne(o.1))
    }
    #[inline(always)]
    fn finite(self) -> Self::Mask {
        Twice(self.0.finite(), self.1.finite())
    }
    #[inline(always)]
    fn select(m: Self::Mask, yes: Self, no: Self) -> Self {
        Twice(G::select(m.0, yes.0, no.0), G::select(m.1, yes.1, no.1))
    }
    #[inline(always)]
    fn all(m: Self::Mask) -> bool {
        G::all(m.0) & G::all(m.1)
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        Twice(self.0.map(&f), self.1.map(&f))
    }
}

impl<G: VectorGroup> VectorGroup for Twice<G> {
    const POINTS: usize = 2 * G::POINTS;
    #[inline(always)]
    fn load(x: &[f64]) -> Self {
        let x = &x[..Self::POINTS];
        Twice(G::load(&x[..G::POINTS]), G::load(&x[G::POINTS..]))
    }
    #[inline(always)]
    fn write(out: &mut BlockWriter, z: &[Self; 12]) {
        // The first half's points' vectors, then the second's: point after point, as one group writes.
        let (mut first, mut next) = ([G::splat(0.0); 12], [G::splat(0.0); 12]);
        for k in 0..12 {
            (first[k], next[k]) = (z[k].0, z[k].1);
        }
        G::write(out, &first);
        G::write(out, &next);
    }
    #[inline(always)]
    fn lane(m: Self::Mask, l: usize) -> bool {
        if l < G::POINTS {
            G::lane(m.0, l)
        } else {
            G::lane(m.1, l - G::POINTS)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simd::{Lanes, VECTOR_LANES};

    type Half = Lanes<VECTOR_LANES>;
    const P: usize = 2 * VECTOR_LANES;

    /// Values that exercise every operation's special cases: signed zeros, infinities, NaN, subnormals.
    fn values(seed: usize) -> [f64; P] {
        let special = [
            0.0,
            -0.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            1e-310,
            -2.5,
            3.0,
        ];
        std::array::from_fn(|l| {
            let k = (seed * 5 + l * 3) % 11;
            if k < special.len() {
                special[k]
            } else {
                (seed as f64 + 1.0) * (l as f64 - 3.5)
            }
        })
    }

    /// The lanes of a pair, in point order.
    fn lanes(x: Twice<Half>) -> [f64; P] {
        std::array::from_fn(|l| {
            if l < VECTOR_LANES {
                x.0 .0[l]
            } else {
                x.1 .0[l - VECTOR_LANES]
            }
        })
    }

    fn same_bits(a: [f64; P], b: [f64; P]) -> bool {
        a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits())
    }

    #[test]
    fn a_pair_of_groups_computes_and_masks_what_one_group_of_all_their_lanes_does() {
        for seed in 0..40 {
            let (a, b) = (values(seed), values(seed + 17));
            let (x, y) = (Twice::<Half>::load(&a), Twice::<Half>::load(&b));
            let (wx, wy) = (Lanes::<P>(a), Lanes::<P>(b));
            let ops: [(Twice<Half>, Lanes<P>); 10] = [
                (x + y, wx + wy),
                (x - y, wx - wy),
                (x * y, wx * wy),
                (x / y, wx / wy),
                (-x, -wx),
                (x.sqrt(), wx.sqrt()),
                (x.abs(), wx.abs()),
                (x.max(y), wx.max(wy)),
                (x.min_of(y), wx.min_of(wy)),
                (x.map(f64::exp), wx.map(f64::exp)),
            ];
            for (k, (pair, whole)) in ops.into_iter().enumerate() {
                assert!(
                    same_bits(lanes(pair), whole.0),
                    "seed {seed}, operation {k}"
                );
            }
            let masks = [
                (x.lt(y), wx.lt(wy)),
                (x.le(y), wx.le(wy)),
                (x.ne(y), wx.ne(wy)),
                (x.finite(), wx.finite()),
                (x.lt(y) & !x.finite(), wx.lt(wy) & !wx.finite()),
                (x.le(y) | x.ne(y), wx.le(wy) | wx.ne(wy)),
            ];
            for (k, (pair, whole)) in masks.into_iter().enumerate() {
                for l in 0..P {
                    assert_eq!(
                        Twice::<Half>::lane(pair, l),
                        whole.0[l] != 0,
                        "seed {seed}, mask {k}, lane {l}"
                    );
                }
                assert_eq!(
                    Twice::<Half>::all(pair),
                    Lanes::<P>::all(whole),
                    "seed {seed}, mask {k}"
                );
                let chosen = Twice::<Half>::select(pair, x, y);
                assert!(
                    same_bits(lanes(chosen), Lanes::<P>::select(whole, wx, wy).0),
                    "seed {seed}, select {k}"
                );
            }
        }
        let every = Twice::<Half>::splat(1.0).lt(Twice::splat(2.0));
        assert!(Twice::<Half>::all(every));
        // A single false lane in either half is seen.
        for l in 0..P {
            let mut a = [1.0; P];
            a[l] = 3.0;
            assert!(
                !Twice::<Half>::all(Twice::<Half>::load(&a).lt(Twice::splat(2.0))),
                "lane {l}"
            );
        }
    }

    #[test]
    fn a_pair_writes_its_points_vectors_in_point_order() {
        // Component k of point p is 100 p + k.
        let z: [Twice<Half>; 12] = std::array::from_fn(|k| {
            let v: [f64; P] = std::array::from_fn(|p| (100 * p + k) as f64);
            Twice::<Half>::load(&v)
        });
        for stream in [false, true] {
            let mut out = vec![-1.0; 12 * P + 5];
            let mut w = BlockWriter::new(&mut out[..12 * P], stream);
            Twice::<Half>::write(&mut w, &z);
            w.finish();
            for p in 0..P {
                for k in 0..12 {
                    assert_eq!(
                        out[12 * p + k],
                        (100 * p + k) as f64,
                        "point {p}, component {k}"
                    );
                }
            }
            assert!(
                out[12 * P..].iter().all(|&x| x == -1.0),
                "nothing written past the block"
            );
        }
    }
}
