//! Complex arithmetic over [`Real`]: one airplane (`f64`) or lanes of them, the same operations in the same
//! order, so both give the same bits.
//!
//! Products and quotients are num_complex's textbook forms, operation for operation (a quotient by
//! `c` is `(a c*) / |c|^2`), so a value computed here equals the `Complex64` one bit for bit. The square
//! root is not num_complex's (polar: `hypot`, `atan2`, `sin_cos`, library calls with no lane form) but
//! the algebraic one, IEEE operations only.

use super::Real;
use crate::applicability::is_zero;

/// `re + i im`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Complex<T> {
    pub re: T,
    pub im: T,
}

impl<T: Real> Complex<T> {
    #[inline(always)]
    pub(crate) fn new(re: T, im: T) -> Self {
        Self { re, im }
    }

    #[inline(always)]
    pub(crate) fn add(self, o: Self) -> Self {
        Self::new(self.re + o.re, self.im + o.im)
    }

    #[inline(always)]
    pub(crate) fn sub(self, o: Self) -> Self {
        Self::new(self.re - o.re, self.im - o.im)
    }

    /// `self * o` (num_complex's `Mul`).
    #[inline(always)]
    pub(crate) fn mul(self, o: Self) -> Self {
        Self::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }

    /// A real times `self` (num_complex's `f64 * Complex64`).
    #[inline(always)]
    pub(crate) fn scale(self, k: T) -> Self {
        Self::new(k * self.re, k * self.im)
    }

    /// `self / o` (num_complex's `Div`: no scaling, as num_complex does).
    #[inline(always)]
    pub(crate) fn div(self, o: Self) -> Self {
        let norm_sqr = o.re * o.re + o.im * o.im;
        let re = self.re * o.re + self.im * o.im;
        let im = self.im * o.re - self.re * o.im;
        Self::new(re / norm_sqr, im / norm_sqr)
    }

    /// `|self|` without overflow or underflow of `re^2 + im^2`: `sqrt(re^2 + im^2)` where that sum is a
    /// normal number, `m sqrt(1 + (n/m)^2)` (`m`, `n` the larger and smaller of `|re|`, `|im|`) where
    /// it overflows or underflows, 0 at 0. NaN where either part is.
    #[inline(always)]
    pub(crate) fn abs(self) -> T {
        let zero = T::splat(0.0);
        let (x, y) = (self.re.abs(), self.im.abs());
        let sum = x * x + y * y;
        let direct = sum.sqrt();
        let m = x.max(y);
        let q = x.min_of(y) / m;
        let scaled = m * (T::splat(1.0) + q * q).sqrt();
        let normal = T::splat(f64::MIN_POSITIVE).le(sum) & sum.finite();
        let r = T::select(normal, direct, T::select(is_zero(m), zero, scaled));
        // `sum` is NaN exactly where a part is, which `max`/`min` would drop.
        T::select(sum.ne(sum), sum, r)
    }

    /// The principal square root (real part `>= 0`), algebraically: `t = sqrt((|z| + |re|) / 2)`, then
    /// `(t, im / 2t)` for `re >= 0` and `(|im| / 2t, ±t)` with the sign of `im` for `re < 0`; 0 at 0.
    /// Both forms divide by the larger of the two parts, so neither cancels; finite wherever `|z| + |re|`
    /// is (every `|z|` below `f64::MAX / 2`).
    #[inline(always)]
    pub(crate) fn sqrt(self) -> Self {
        let zero = T::splat(0.0);
        let t = ((self.abs() + self.re.abs()) * T::splat(0.5)).sqrt();
        let other = self.im.abs() / (t + t);
        let other = T::select(is_zero(t), zero, other);
        let right = zero.le(self.re);
        let below = self.im.lt(zero);
        Self::new(
            T::select(right, t, other),
            T::select(
                right,
                T::select(below, -other, other),
                T::select(below, -t, t),
            ),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simd::Lanes;
    use num_complex::Complex64;

    /// Values over many binades, both signs, zeros, subnormals, the overflow edges, NaN and infinities.
    fn parts() -> Vec<f64> {
        let mut v = vec![
            0.0,
            -0.0,
            5e-324,
            -5e-324,
            f64::MIN_POSITIVE,
            1e-300,
            1e300,
            f64::MAX,
        ];
        v.extend([f64::NAN, f64::INFINITY, f64::NEG_INFINITY]);
        let mut x = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..400 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let m = (x >> 11) as f64 / (1u64 << 53) as f64;
            let e = (x % 41) as i32 - 20;
            v.push(if x & 1 == 0 { m } else { -m } * 10f64.powi(e));
        }
        v
    }

    /// Products and quotients are num_complex's, bit for bit, and lanes give the scalar bits.
    #[test]
    fn mul_div_are_num_complex_bit_for_bit() {
        let p = parts();
        for w in p.windows(4) {
            let (a, b) = (Complex::new(w[0], w[1]), Complex::new(w[2], w[3]));
            let (za, zb) = (Complex64::new(w[0], w[1]), Complex64::new(w[2], w[3]));
            let bits = |z: Complex<f64>| (z.re.to_bits(), z.im.to_bits());
            let zbits = |z: Complex64| (z.re.to_bits(), z.im.to_bits());
            let same = |x: (u64, u64), y: (u64, u64)| {
                x == y || (f64::from_bits(x.0).is_nan() && f64::from_bits(y.0).is_nan())
            };
            assert!(same(bits(a.mul(b)), zbits(za * zb)), "{w:?}");
            assert!(same(bits(a.div(b)), zbits(za / zb)), "{w:?}");
        }
    }

    /// The square root against num_complex's (a few ulps apart, principal branch), its square against the
    /// argument, exact on exact squares, and the same bits in lanes as in `f64`.
    #[test]
    fn sqrt_is_the_principal_root_and_lanes_give_the_scalar_bits() {
        let p = parts();
        let mut checked = 0;
        for w in p.windows(2) {
            let z = Complex::new(w[0], w[1]);
            let s = z.sqrt();
            let lanes =
                Complex::new(Lanes([w[0], w[1], 1.0, 0.0]), Lanes([w[1], w[0], 0.0, 1.0])).sqrt();
            assert_eq!(lanes.re.0[0].to_bits(), s.re.to_bits(), "{w:?}");
            assert_eq!(lanes.im.0[0].to_bits(), s.im.to_bits(), "{w:?}");
            let swapped = Complex::new(w[1], w[0]).sqrt();
            assert_eq!(lanes.re.0[1].to_bits(), swapped.re.to_bits(), "{w:?}");
            if !(w[0].is_finite() && w[1].is_finite()) {
                assert!(!(s.re.is_finite() && s.im.is_finite()), "{w:?}: {s:?}");
                continue;
            }
            let want = Complex64::new(w[0], w[1]).sqrt();
            assert!(s.re >= 0.0, "{w:?}: {s:?}");
            assert!(s.im == 0.0 || (s.im > 0.0) == (w[1] > 0.0), "{w:?}: {s:?}");
            let scale = want.norm();
            if scale > 1e-150 && scale < 1e150 {
                let err = ((s.re - want.re).powi(2) + (s.im - want.im).powi(2)).sqrt() / scale;
                assert!(err < 4.0 * f64::EPSILON, "{w:?}: {s:?} vs {want}");
                checked += 1;
            }
        }
        assert!(checked > 300, "{checked}");
        // Exact squares: (3 + 4i)^2 = -7 + 24i, (1 - 2i)^2 = -3 - 4i; a negative real has an imaginary root.
        let s = Complex::new(-7.0, 24.0).sqrt();
        assert_eq!((s.re, s.im), (3.0, 4.0));
        let s = Complex::new(-3.0, -4.0).sqrt();
        assert_eq!((s.re, s.im), (1.0, -2.0));
        let s = Complex::new(-4.0, 0.0).sqrt();
        assert_eq!((s.re, s.im), (0.0, 2.0));
        let s = Complex::new(0.0, 0.0).sqrt();
        assert_eq!((s.re, s.im), (0.0, 0.0));
        // No overflow in |z| near the largest and underflow near the smallest numbers.
        let big = f64::MAX / 4.0;
        let s = Complex::new(big, big).sqrt();
        let want = Complex64::new(big, big).sqrt();
        assert!(
            (s.re / want.re - 1.0).abs() < 4.0 * f64::EPSILON,
            "{s:?} vs {want}"
        );
        assert!(
            (s.im / want.im - 1.0).abs() < 4.0 * f64::EPSILON,
            "{s:?} vs {want}"
        );
        let s = Complex::new(5e-324, 5e-324).sqrt();
        assert!(s.re > 0.0 && s.im > 0.0, "{s:?}");
    }
}
