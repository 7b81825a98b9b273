//! Eight airplanes in one AVX-512 register: [`F8`], the [`Real`] arithmetic written with explicit
//! instructions, for the eigenvector pass.
//!
//! [`super::Lanes`] leaves the vectorization to the compiler, which does it well for the kernel's long
//! chains of arithmetic but, in the eigenvector pass, computes the normalization's square roots and
//! divisions lane by lane and moves the results through the stack. `F8` makes every operation one
//! instruction on eight lanes. Every operation is an IEEE operation on each lane (add, sub, mul, div, sqrt,
//! compare, bitwise select), so results are bit for bit those of `f64` and `Lanes`.
//!
//! # Safety
//! `F8`'s operations execute AVX-512F instructions, so an `F8` must exist only on a processor that has
//! them. That holds by construction: `F8` is private to this module, and the only code that makes one is
//! the body [`Avx512::run`] runs, which takes an [`Avx512`] token, and the only way to get a token is
//! [`Avx512::detect`], which checks the processor. The methods are `#[inline(always)]`, so that they are
//! compiled into `run`'s `#[target_feature(enable = "avx512f")]` function.

use super::{BlockWriter, OverGroups, Real, VectorGroup};
use std::arch::x86_64::*;
use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

/// Proof that the processor has AVX-512F: made only by [`Avx512::detect`].
#[derive(Debug, Clone, Copy)]
pub(super) struct Avx512(());

impl Avx512 {
    /// The token, where the processor has AVX-512F.
    pub(super) fn detect() -> Option<Self> {
        std::arch::is_x86_feature_detected!("avx512f").then_some(Avx512(()))
    }

    /// `body.run::<F8>()`, compiled with AVX-512F.
    #[inline]
    pub(super) fn run<B: OverGroups>(self, body: B) -> B::Out {
        #[target_feature(enable = "avx512f")]
        fn avx512<B: OverGroups>(body: B) -> B::Out {
            body.run::<F8>()
        }
        // SAFETY: the token exists, so the processor has AVX-512F.
        unsafe { avx512(body) }
    }
}

/// Eight `f64` lanes (`__m512d`). Private to this module: see the module documentation for why one exists
/// only where the processor has AVX-512F.
#[derive(Clone, Copy)]
struct F8(__m512d);

/// A lane mask of [`F8`]: bit `l` set where lane `l` is true.
#[derive(Clone, Copy, PartialEq, Eq)]
struct M8(__mmask8);

macro_rules! binary {
    ($tr:ident, $f:ident, $intrinsic:ident) => {
        impl $tr for F8 {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                // SAFETY: AVX-512F is available wherever an F8 exists (module documentation).
                F8(unsafe { $intrinsic(self.0, o.0) })
            }
        }
    };
}
binary!(Add, add, _mm512_add_pd);
binary!(Sub, sub, _mm512_sub_pd);
binary!(Mul, mul, _mm512_mul_pd);
binary!(Div, div, _mm512_div_pd);

impl Neg for F8 {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        // The sign bit flipped, as `-x` does (integer xor: the float xor is AVX-512DQ).
        // SAFETY: AVX-512F (module documentation).
        F8(unsafe {
            _mm512_castsi512_pd(_mm512_xor_si512(
                _mm512_castpd_si512(self.0),
                _mm512_set1_epi64(i64::MIN),
            ))
        })
    }
}

impl BitAnd for M8 {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        M8(self.0 & o.0)
    }
}

impl BitOr for M8 {
    type Output = Self;
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        M8(self.0 | o.0)
    }
}

impl Not for M8 {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        M8(!self.0)
    }
}

impl F8 {
    /// Lanes `x[0..8]`. Panics if `x` is shorter.
    #[inline(always)]
    fn load(x: &[f64]) -> Self {
        let x = &x[..8];
        // SAFETY: eight values are readable at `x` (sliced above); AVX-512F (module documentation).
        F8(unsafe { _mm512_loadu_pd(x.as_ptr()) })
    }

    #[inline(always)]
    fn compare<const P: i32>(self, o: Self) -> M8 {
        // SAFETY: AVX-512F (module documentation).
        M8(unsafe { _mm512_cmp_pd_mask::<P>(self.0, o.0) })
    }
}

impl Real for F8 {
    type Mask = M8;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        // SAFETY: AVX-512F (module documentation).
        F8(unsafe { _mm512_set1_pd(x) })
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        // SAFETY: AVX-512F (module documentation).
        F8(unsafe { _mm512_sqrt_pd(self.0) })
    }
    #[inline(always)]
    fn abs(self) -> Self {
        // SAFETY: AVX-512F (module documentation).
        F8(unsafe { _mm512_abs_pd(self.0) })
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        // [`super::max_of`]: `vmaxpd` with the operands swapped (it gives its second operand, `self`, unless
        // `o` is greater: also when they are equal, as +-0 are, or one is NaN), and `o` where `self` is NaN.
        // SAFETY: AVX-512F (module documentation).
        let r = unsafe { _mm512_max_pd(o.0, self.0) };
        Self::select(self.compare::<_CMP_UNORD_Q>(self), o, F8(r))
    }
    #[inline(always)]
    fn min_of(self, o: Self) -> Self {
        // [`super::min_of`], the same way (see `max` above).
        // SAFETY: AVX-512F (module documentation).
        let r = unsafe { _mm512_min_pd(o.0, self.0) };
        Self::select(self.compare::<_CMP_UNORD_Q>(self), o, F8(r))
    }
    #[inline(always)]
    fn lt(self, o: Self) -> M8 {
        self.compare::<_CMP_LT_OQ>(o)
    }
    #[inline(always)]
    fn le(self, o: Self) -> M8 {
        self.compare::<_CMP_LE_OQ>(o)
    }
    #[inline(always)]
    fn ne(self, o: Self) -> M8 {
        // Unordered: true for NaN, as `!=`.
        self.compare::<_CMP_NEQ_UQ>(o)
    }
    #[inline(always)]
    fn finite(self) -> M8 {
        self.abs().lt(Self::splat(f64::INFINITY))
    }
    #[inline(always)]
    fn select(m: M8, yes: Self, no: Self) -> Self {
        // SAFETY: AVX-512F (module documentation).
        F8(unsafe { _mm512_mask_blend_pd(m.0, no.0, yes.0) })
    }
    #[inline(always)]
    fn all(m: M8) -> bool {
        m.0 == u8::MAX
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        let mut x = [0.0; 8];
        // SAFETY: eight values are writable at `x`; AVX-512F (module documentation).
        unsafe { _mm512_storeu_pd(x.as_mut_ptr(), self.0) };
        F8::load(&x.map(f))
    }
}

/// Six complex components of eight points, `z[2c] + i z[2c + 1]` for component `c`, as the points' vectors
/// one after the other (point `p` at `12 p .. 12 p + 12`, `[re, im]` interleaved): a transposition of
/// 128-bit blocks in registers (unpack, then two rounds of `vshuff64x2`), where the compiler, given the
/// same as index arithmetic, gathers and scatters.
#[inline(always)]
fn point_major(z: &[F8; 12]) -> [f64; 96] {
    // SAFETY: AVX-512F (module documentation); every store writes 8 values at `8 k`, k < 12, of `out`.
    unsafe {
        // Block k of even[c] is component c of point 2k, of odd[c] that of point 2k + 1.
        let even: [__m512d; 6] =
            std::array::from_fn(|c| _mm512_unpacklo_pd(z[2 * c].0, z[2 * c + 1].0));
        let odd: [__m512d; 6] =
            std::array::from_fn(|c| _mm512_unpackhi_pd(z[2 * c].0, z[2 * c + 1].0));
        // Output register 3k + g holds, for the point pair k, the four blocks of source group g.
        let groups = [
            [even[0], even[1], even[2], even[3]],
            [even[4], even[5], odd[0], odd[1]],
            [odd[2], odd[3], odd[4], odd[5]],
        ];
        let mut out = [0.0; 96];
        for (g, [x, y, z, w]) in groups.into_iter().enumerate() {
            let low = [
                _mm512_shuffle_f64x2::<0x44>(x, y),
                _mm512_shuffle_f64x2::<0x44>(z, w),
            ];
            let high = [
                _mm512_shuffle_f64x2::<0xEE>(x, y),
                _mm512_shuffle_f64x2::<0xEE>(z, w),
            ];
            let pairs = [
                _mm512_shuffle_f64x2::<0x88>(low[0], low[1]),
                _mm512_shuffle_f64x2::<0xDD>(low[0], low[1]),
                _mm512_shuffle_f64x2::<0x88>(high[0], high[1]),
                _mm512_shuffle_f64x2::<0xDD>(high[0], high[1]),
            ];
            for (k, v) in pairs.into_iter().enumerate() {
                _mm512_storeu_pd(out.as_mut_ptr().add(8 * (3 * k + g)), v);
            }
        }
        out
    }
}

impl VectorGroup for F8 {
    const POINTS: usize = 8;
    #[inline(always)]
    fn load(x: &[f64]) -> Self {
        F8::load(x)
    }
    #[inline(always)]
    fn write(out: &mut BlockWriter, z: &[Self; 12]) {
        out.push_block(&point_major(z));
    }
    #[inline(always)]
    fn lane(m: Self::Mask, l: usize) -> bool {
        m.0 & (1 << l) != 0
    }
}
