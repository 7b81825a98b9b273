//! Four airplanes in one AVX register: [`F4`], the [`Real`] arithmetic written with explicit
//! instructions, for the eigenvector pass on processors with AVX2 but not AVX-512, which runs on two of
//! them side by side ([`Twice`]: eight airplanes per group, two independent chains in flight).
//!
//! The same reason as [`super::avx512`]'s `F8`: given [`super::Lanes`], the compiler computes the
//! normalization's square roots and divisions lane by lane and moves the results through the stack. `F4`
//! makes every operation one instruction on four lanes. Every operation is an IEEE operation on each lane
//! (add, sub, mul, div, sqrt, compare, bitwise select), so results are bit for bit those of `f64` and
//! `Lanes`.
//!
//! # Safety
//! `F4`'s operations execute AVX instructions, so an `F4` must exist only on a processor that has them.
//! That holds by construction: `F4` is private to this module, the only code that makes one is the body
//! [`Avx2::run`] runs and [`Avx2::select_pairs`], which take an [`Avx2`] token, and the only way to get a
//! token is [`Avx2::detect`], which checks the processor (AVX2 implies AVX). The methods are
//! `#[inline(always)]`, so that they are compiled into those `#[target_feature(enable = "avx2")]`
//! functions.

use super::pairs::{PairBlocks, BLOCK};
use super::streaming::Place;
use super::twice::Twice;
use super::{BlockWriter, OverGroups, Real, VectorGroup};
use std::arch::x86_64::*;
use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

/// Proof that the processor has AVX2: made only by [`Avx2::detect`].
#[derive(Debug, Clone, Copy)]
pub(super) struct Avx2(());

impl Avx2 {
    /// The token, where the processor has AVX2.
    pub(super) fn detect() -> Option<Self> {
        std::arch::is_x86_feature_detected!("avx2").then_some(Avx2(()))
    }

    /// `body.run::<Twice<F4>>()`, compiled with AVX2.
    #[inline]
    pub(super) fn run<B: OverGroups>(self, body: B) -> B::Out {
        #[target_feature(enable = "avx2")]
        fn avx2<B: OverGroups>(body: B) -> B::Out {
            body.run::<Twice<F4>>()
        }
        // SAFETY: the token exists, so the processor has AVX2.
        unsafe { avx2(body) }
    }

    /// [`super::select_pairs`] over its whole blocks of [`BLOCK`] points, compiled with AVX2: per four points the status bytes compared into a lane mask, the two columns
    /// blended with NaN and interleaved in registers, and stored from there as the writer says (streamed
    /// where it gives a whole line), where the compiler, given the bit selects, moves single values.
    pub(super) fn select_pairs(self, blocks: PairBlocks) {
        #[target_feature(enable = "avx2")]
        fn avx2(blocks: PairBlocks) {
            select_blocks(blocks)
        }
        // SAFETY: the token exists, so the processor has AVX2.
        unsafe { avx2(blocks) }
    }
}

/// Four `f64` lanes (`__m256d`). Private to this module: see the module documentation for why one exists
/// only where the processor has AVX.
#[derive(Clone, Copy)]
struct F4(__m256d);

/// A lane mask of [`F4`]: all 64 bits of lane `l` set where lane `l` is true, none where false (what the
/// AVX compares give; a select is then a blend on the sign bit).
#[derive(Clone, Copy)]
struct M4(__m256d);

macro_rules! binary {
    ($tr:ident, $f:ident, $ty:ident, $intrinsic:ident) => {
        impl $tr for $ty {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                // SAFETY: AVX is available wherever an F4 or M4 exists (module documentation).
                $ty(unsafe { $intrinsic(self.0, o.0) })
            }
        }
    };
}
binary!(Add, add, F4, _mm256_add_pd);
binary!(Sub, sub, F4, _mm256_sub_pd);
binary!(Mul, mul, F4, _mm256_mul_pd);
binary!(Div, div, F4, _mm256_div_pd);
binary!(BitAnd, bitand, M4, _mm256_and_pd);
binary!(BitOr, bitor, M4, _mm256_or_pd);

impl Neg for F4 {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        // The sign bit flipped, as `-x` does.
        // SAFETY: AVX (module documentation).
        F4(unsafe { _mm256_xor_pd(self.0, _mm256_set1_pd(-0.0)) })
    }
}

impl Not for M4 {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        // SAFETY: AVX (module documentation).
        M4(unsafe { _mm256_xor_pd(self.0, _mm256_castsi256_pd(_mm256_set1_epi64x(-1))) })
    }
}

impl M4 {
    /// Bit `l` set where lane `l` is true.
    #[inline(always)]
    fn bits(self) -> i32 {
        // SAFETY: AVX (module documentation).
        unsafe { _mm256_movemask_pd(self.0) }
    }
}

impl F4 {
    /// Lanes `x[0..4]`. Panics if `x` is shorter.
    #[inline(always)]
    fn load(x: &[f64]) -> Self {
        let x = &x[..4];
        // SAFETY: four values are readable at `x` (sliced above); AVX (module documentation).
        F4(unsafe { _mm256_loadu_pd(x.as_ptr()) })
    }

    #[inline(always)]
    fn compare<const P: i32>(self, o: Self) -> M4 {
        // SAFETY: AVX (module documentation).
        M4(unsafe { _mm256_cmp_pd::<P>(self.0, o.0) })
    }
}

impl Real for F4 {
    type Mask = M4;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        // SAFETY: AVX (module documentation).
        F4(unsafe { _mm256_set1_pd(x) })
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        // SAFETY: AVX (module documentation).
        F4(unsafe { _mm256_sqrt_pd(self.0) })
    }
    #[inline(always)]
    fn abs(self) -> Self {
        // The sign bit cleared, as `f64::abs` does.
        // SAFETY: AVX (module documentation).
        F4(unsafe { _mm256_andnot_pd(_mm256_set1_pd(-0.0), self.0) })
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        // [`super::max_of`]: `vmaxpd` with the operands swapped (it gives its second operand, `self`, unless
        // `o` is greater: also when they are equal, as +-0 are, or one is NaN), and `o` where `self` is NaN.
        // SAFETY: AVX (module documentation).
        let r = unsafe { _mm256_max_pd(o.0, self.0) };
        Self::select(self.compare::<_CMP_UNORD_Q>(self), o, F4(r))
    }
    #[inline(always)]
    fn min_of(self, o: Self) -> Self {
        // [`super::min_of`], the same way (see `max` above).
        // SAFETY: AVX (module documentation).
        let r = unsafe { _mm256_min_pd(o.0, self.0) };
        Self::select(self.compare::<_CMP_UNORD_Q>(self), o, F4(r))
    }
    #[inline(always)]
    fn lt(self, o: Self) -> M4 {
        self.compare::<_CMP_LT_OQ>(o)
    }
    #[inline(always)]
    fn le(self, o: Self) -> M4 {
        self.compare::<_CMP_LE_OQ>(o)
    }
    #[inline(always)]
    fn ne(self, o: Self) -> M4 {
        // Unordered: true for NaN, as `!=`.
        self.compare::<_CMP_NEQ_UQ>(o)
    }
    #[inline(always)]
    fn finite(self) -> M4 {
        self.abs().lt(Self::splat(f64::INFINITY))
    }
    #[inline(always)]
    fn select(m: M4, yes: Self, no: Self) -> Self {
        // SAFETY: AVX (module documentation). Every lane of `m` is all ones or all zeros, so the blend on
        // the sign bit is the bitwise select.
        F4(unsafe { _mm256_blendv_pd(no.0, yes.0, m.0) })
    }
    #[inline(always)]
    fn all(m: M4) -> bool {
        m.bits() == 0b1111
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        let mut x = [0.0; 4];
        // SAFETY: four values are writable at `x`; AVX (module documentation).
        unsafe { _mm256_storeu_pd(x.as_mut_ptr(), self.0) };
        F4::load(&x.map(f))
    }
}

/// Six complex components of four points, `z[2c] + i z[2c + 1]` for component `c`, as the points' vectors
/// one after the other into `out` (point `p` at `12 p .. 12 p + 12`, `[re, im]` interleaved): each
/// component pair unpacked into 128-bit `[re, im]` blocks (points 0 and 2 in one register, 1 and 3 in the
/// other), then two blocks of one point joined per store (`vperm2f128`), where the compiler, given the
/// same as index arithmetic, gathers and scatters. Stored straight from the registers, with non-temporal
/// stores where `stream` (`out` then starts a 64-byte aligned line), so that the values do not go through
/// a block on the stack and a copy.
#[inline(always)]
fn point_major(z: &[F4; 12], out: &mut [f64; 48], stream: bool) {
    debug_assert!(!stream || (out.as_ptr() as usize).is_multiple_of(64));
    // SAFETY: AVX (module documentation); every store writes 4 values at `12 p + 4 k`, p < 4, k < 3, of
    // `out`; with `stream`, `out` is 64-byte aligned (a `Place::Streamed`), so each of these stores is at a
    // 32-byte boundary, as vmovntpd requires.
    unsafe {
        // even[c]: component c of point 0 (low block) and point 2 (high); odd[c]: points 1 and 3.
        let even: [__m256d; 6] =
            std::array::from_fn(|c| _mm256_unpacklo_pd(z[2 * c].0, z[2 * c + 1].0));
        let odd: [__m256d; 6] =
            std::array::from_fn(|c| _mm256_unpackhi_pd(z[2 * c].0, z[2 * c + 1].0));
        for k in 0..3 {
            let (a, b) = (2 * k, 2 * k + 1);
            let stores = [
                (0, _mm256_permute2f128_pd::<0x20>(even[a], even[b])),
                (1, _mm256_permute2f128_pd::<0x20>(odd[a], odd[b])),
                (2, _mm256_permute2f128_pd::<0x31>(even[a], even[b])),
                (3, _mm256_permute2f128_pd::<0x31>(odd[a], odd[b])),
            ];
            for (p, v) in stores {
                store_register(out.as_mut_ptr().add(12 * p + 4 * k), v, stream);
            }
        }
    }
}

impl M4 {
    /// Lane `l` true where `bytes[l] == code`.
    #[inline(always)]
    fn bytes_equal(bytes: [u8; 4], code: u8) -> M4 {
        // SAFETY: AVX2 (module documentation; the sign extension of bytes is an AVX2 instruction, and
        // `M4`s are made only in code compiled with it). Equal bytes compare to all ones, which sign
        // extend to all 64 bits of their lane.
        unsafe {
            let b = _mm_cvtsi32_si128(i32::from_le_bytes(bytes));
            let eq = _mm_cmpeq_epi8(b, _mm_set1_epi8(code as i8));
            M4(_mm256_castsi256_pd(_mm256_cvtepi8_epi64(eq)))
        }
    }
}

/// `[re, im]` of four points interleaved: points 0 and 1 in the first register, 2 and 3 in the second.
#[inline(always)]
fn interleaved(re: F4, im: F4) -> [__m256d; 2] {
    // SAFETY: AVX (module documentation).
    unsafe {
        // [re0, im0, re2, im2] and [re1, im1, re3, im3]; then their low and their high halves joined.
        let (even, odd) = (
            _mm256_unpacklo_pd(re.0, im.0),
            _mm256_unpackhi_pd(re.0, im.0),
        );
        [
            _mm256_permute2f128_pd::<0x20>(even, odd),
            _mm256_permute2f128_pd::<0x31>(even, odd),
        ]
    }
}

/// `[re, im]` of four points where their status byte is `code`, `nan` elsewhere, interleaved
/// ([`interleaved`]). Panics if a slice is shorter than four.
#[inline(always)]
fn selected_pairs(re: &[f64], im: &[f64], status: &[u8], code: u8, nan: F4) -> [__m256d; 2] {
    let s = &status[..4];
    let keep = M4::bytes_equal([s[0], s[1], s[2], s[3]], code);
    interleaved(
        F4::select(keep, F4::load(re), nan),
        F4::select(keep, F4::load(im), nan),
    )
}

/// The body of [`Avx2::select_pairs`]: blocks of [`BLOCK`] points, each two cache lines of `flat`, where
/// a block's values are stored straight from the registers (non-temporal where the writer gives a
/// streamed line), or through the stack where it gives no place (a streamed output's ragged head).
#[inline(always)]
fn select_blocks(blocks: PairBlocks) {
    const { assert!(BLOCK == 8) };
    let PairBlocks {
        re,
        im,
        status,
        code,
        flat,
        stream,
    } = blocks;
    let mut written = BlockWriter::new(flat, stream);
    let nan = F4::splat(f64::NAN);
    let blocks = re
        .chunks_exact(BLOCK)
        .zip(im.chunks_exact(BLOCK))
        .zip(status.chunks_exact(BLOCK));
    for ((re, im), status) in blocks {
        // (Not a closure per half: a closure is not compiled with the target features of the function
        // it is in.)
        let [a, b] = selected_pairs(&re[..4], &im[..4], &status[..4], code, nan);
        let [c, d] = selected_pairs(&re[4..], &im[4..], &status[4..], code, nan);
        let lines = [a, b, c, d];
        match written.place::<16>() {
            Some(Place::Cached(place)) => store(&lines, place, false),
            Some(Place::Streamed(place)) => store(&lines, place, true),
            None => {
                let mut block = [0.0; 16];
                store(&lines, &mut block, false);
                written.push_block(&block);
            }
        }
    }
    written.finish();
}

/// `v[k]` into `out[4 k..4 k + 4]`, with non-temporal stores where `stream` (`out` then starts a 64-byte
/// aligned line).
#[inline(always)]
fn store(v: &[__m256d; 4], out: &mut [f64; 16], stream: bool) {
    debug_assert!(!stream || (out.as_ptr() as usize).is_multiple_of(64));
    for (k, &v) in v.iter().enumerate() {
        // SAFETY: each store writes 4 values at `4 k`, k < 4, of `out`; with `stream`, `out` is 64-byte
        // aligned (a `Place::Streamed`), so each store is at a 32-byte boundary.
        unsafe { store_register(out.as_mut_ptr().add(4 * k), v, stream) }
    }
}

/// `v` into the four values at `at`: `vmovntpd` where `stream`, else `vmovupd`.
///
/// # Safety
/// `at` must be valid for writing four `f64`s, and 32-byte aligned where `stream` (as vmovntpd requires);
/// AVX must be available (module documentation).
#[inline(always)]
unsafe fn store_register(at: *mut f64, v: __m256d, stream: bool) {
    // SAFETY: the caller's contract.
    unsafe {
        if stream {
            _mm256_stream_pd(at, v);
        } else {
            _mm256_storeu_pd(at, v);
        }
    }
}

impl VectorGroup for F4 {
    const POINTS: usize = 4;
    #[inline(always)]
    fn load(x: &[f64]) -> Self {
        F4::load(x)
    }
    #[inline(always)]
    fn write(out: &mut BlockWriter, z: &[Self; 12]) {
        match out.place::<48>() {
            Some(Place::Cached(place)) => point_major(z, place, false),
            Some(Place::Streamed(place)) => point_major(z, place, true),
            None => {
                let mut block = [0.0; 48];
                point_major(z, &mut block, false);
                out.push_block(&block);
            }
        }
    }
    #[inline(always)]
    fn lane(m: Self::Mask, l: usize) -> bool {
        m.bits() & (1 << l) != 0
    }
}
