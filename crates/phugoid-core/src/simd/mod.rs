//! Everything SIMD, and all the `unsafe` of the crate: the [`Real`] arithmetic the structured kernels are
//! written in and its lane types, the run-time choice of instruction set, the AVX-512 register type and the
//! non-temporal stores of large outputs.
//!
//! - [`Lanes`]: `L` airplanes side by side as plain arrays, vectorized by the compiler; safe everywhere.
//! - [`best`]: run a [`Compiled`] body compiled for the best instruction set the processor has (AVX-512F,
//!   AVX2 or the baseline x86-64 target), chosen at run time.
//! - [`best_group`]: the same for a body generic over a [`VectorGroup`]: eight lanes in explicit AVX-512
//!   registers (`avx512::F8`) where the processor has them, eight in two explicit AVX registers
//!   (`Twice<avx2::F4>`, `twice`) where it has AVX2, four portable [`Lanes`] elsewhere. `F8` and `F4` are
//!   private to their modules and made only there, after the processor check (an `avx512::Avx512` or
//!   `avx2::Avx2` token that only `is_x86_feature_detected!` gives): a safe caller cannot make one on a
//!   processor without the instruction set.
//! - [`select_pairs`]: two columns interleaved where a byte column holds a code, NaN elsewhere (the batch's
//!   oscillatory roots), in explicit AVX registers where the processor has AVX2.
//! - [`LineStream`] / [`BlockWriter`]: whole cache lines written with non-temporal stores.
//!
//! The kernels use only IEEE add, mul, div and sqrt and bitwise selects (no fused multiply-add), so every
//! instruction set gives the same results bit for bit; `tests` below force each and compare.

// Lane loops index several arrays in step: the plain form the vectorizer turns into SIMD.
#![allow(clippy::needless_range_loop)]

#[cfg(target_arch = "x86_64")]
mod avx2;
#[cfg(target_arch = "x86_64")]
mod avx512;
mod complex;
mod lanes;
mod pairs;
mod streaming;
mod twice;

pub(crate) use complex::Complex;
pub(crate) use lanes::{LaneMask, Lanes};
pub(crate) use pairs::select_pairs;
pub(crate) use streaming::BlockWriter;

use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

/// The larger of `a` and `b`: `a` unless `b` is greater or `a` is NaN. This is `f64::max` wherever that is
/// specified; for two zeros of opposite sign, which `f64::max` may give either of (the compiler chooses, and
/// chose differently for `f64` and for lanes in a release build), it is `a`. Every [`Real`] implements this
/// rule, so that a kernel gives the same bits on each.
#[inline(always)]
pub(crate) fn max_of(a: f64, b: f64) -> f64 {
    if b > a || a.is_nan() {
        b
    } else {
        a
    }
}

/// The smaller of `a` and `b`, the rule of [`max_of`]: `a` unless `b` is smaller or `a` is NaN.
#[inline(always)]
pub(crate) fn min_of(a: f64, b: f64) -> f64 {
    if b < a || a.is_nan() {
        b
    } else {
        a
    }
}

/// Arithmetic the kernels are written in: `f64` for one airplane, [`Lanes`] or an explicit register type
/// for several at once (the same code; independent airplanes in lanes give the processor independent work
/// and the compiler SIMD). Every operation is an IEEE operation on each lane (add, sub, mul, div, sqrt,
/// compare, bitwise select), so every implementation gives the same bits.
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
    /// [`max_of`] lane by lane.
    fn max(self, other: Self) -> Self;
    /// [`min_of`] lane by lane.
    fn min_of(self, other: Self) -> Self;
    fn lt(self, other: Self) -> Self::Mask;
    fn le(self, other: Self) -> Self::Mask;
    fn ne(self, other: Self) -> Self::Mask;
    fn finite(self) -> Self::Mask;
    fn select(mask: Self::Mask, yes: Self, no: Self) -> Self;
    /// True when every lane of `mask` is.
    fn all(mask: Self::Mask) -> bool;
    /// `f` of each lane, one by one (for a library function the kernels have no lane form of).
    fn map(self, f: impl Fn(f64) -> f64) -> Self;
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
        max_of(self, other)
    }
    #[inline(always)]
    fn min_of(self, other: Self) -> Self {
        min_of(self, other)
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
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        f(self)
    }
}

/// An instruction set the bodies of [`best`] and [`best_group`] can be compiled for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Isa {
    /// The baseline target (SSE2 on x86-64).
    Baseline,
    /// AVX2 (x86-64): [`best_group`] uses eight lanes in two explicit registers.
    Avx2,
    /// AVX-512F (x86-64): [`best_group`] uses eight lanes in explicit registers.
    Avx512,
}

impl Isa {
    /// The best the processor has.
    fn detect() -> Isa {
        #[cfg(target_arch = "x86_64")]
        {
            if avx512::Avx512::detect().is_some() {
                return Isa::Avx512;
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                return Isa::Avx2;
            }
        }
        Isa::Baseline
    }

    /// Whether the processor has this instruction set.
    #[cfg(test)]
    pub(crate) fn available(self) -> bool {
        match self {
            Isa::Baseline => true,
            Isa::Avx2 => Isa::detect() != Isa::Baseline,
            Isa::Avx512 => Isa::detect() == Isa::Avx512,
        }
    }
}

#[cfg(test)]
thread_local! {
    /// The instruction set tests force on this thread (at most the processor's; see [`forced`]).
    static FORCED: std::cell::Cell<Option<Isa>> = const { std::cell::Cell::new(None) };
}

/// Run `f` with [`best`] and [`best_group`] on this thread using `isa` (which the processor must have),
/// so that tests can compare every path.
#[cfg(test)]
pub(crate) fn forced<R>(isa: Isa, f: impl FnOnce() -> R) -> R {
    assert!(isa.available(), "{isa:?} is not available here");
    FORCED.with(|c| c.set(Some(isa)));
    let r = f();
    FORCED.with(|c| c.set(None));
    r
}

/// Whether non-temporal stores pay for an output much larger than the caches on this processor, as
/// measured with each instruction set's eigenvector pass (benches/README.md, python section): where it is
/// AVX-512's (eight points per group, twelve whole lines stored at once) streaming was about 8% faster
/// than ordinary stores; where it is AVX2's (two groups of four) ordinary stores were 4-5% faster on one
/// thread, and streaming 28% slower on two (the stores then waited on the write-combining buffers). The
/// baseline is measured nowhere and keeps ordinary stores.
#[inline]
pub(crate) fn streaming_pays() -> bool {
    current() == Isa::Avx512
}

/// The instruction set to use now.
#[inline]
fn current() -> Isa {
    #[cfg(test)]
    if let Some(isa) = FORCED.with(|c| c.get()) {
        return isa;
    }
    Isa::detect()
}

/// A body of straight-line code to compile for several instruction sets ([`best`]). Its `run` must be
/// `#[inline(always)]`, so that it is compiled into each variant of [`best`].
pub(crate) trait Compiled {
    type Out;
    fn run(self) -> Self::Out;
}

/// `body.run()` compiled for the best instruction set the processor has (AVX-512F: 8 lanes per instruction,
/// AVX2: 4, the baseline: 2), chosen at run time.
#[inline]
pub(crate) fn best<C: Compiled>(body: C) -> C::Out {
    #[cfg(target_arch = "x86_64")]
    {
        #[target_feature(enable = "avx512f")]
        fn avx512<C: Compiled>(body: C) -> C::Out {
            body.run()
        }
        #[target_feature(enable = "avx2")]
        fn avx2<C: Compiled>(body: C) -> C::Out {
            body.run()
        }
        match current() {
            // SAFETY: `current` gives AVX-512F only where the processor has it.
            Isa::Avx512 => return unsafe { avx512(body) },
            // SAFETY: `current` gives AVX2 only where the processor has it (AVX-512F implies it).
            Isa::Avx2 => return unsafe { avx2(body) },
            Isa::Baseline => {}
        }
    }
    body.run()
}

/// A lane group of the eigenvector pass: how it loads, how it writes its vectors point-major, how it reads
/// a lane's flag.
pub(crate) trait VectorGroup: Real {
    /// Points per group.
    const POINTS: usize;
    /// Lanes `x[0..POINTS]`. Panics if `x` is shorter.
    fn load(x: &[f64]) -> Self;
    /// Append to `out` the components `z[2c] + i z[2c + 1]` of every lane, point after point (`12 * POINTS`
    /// values: point `p` at `12 p .. 12 p + 12`, `[re, im]` interleaved). Panics past the end of `out`.
    fn write(out: &mut BlockWriter, z: &[Self; 12]);
    /// Lane `l` of a mask.
    fn lane(m: Self::Mask, l: usize) -> bool;
}

/// Lanes of the portable vector group (its per-lane stores favour fewer than the kernel's).
pub(crate) const VECTOR_LANES: usize = 4;

/// A body generic over the [`VectorGroup`] it runs on ([`best_group`]); `run` must be `#[inline(always)]`.
pub(crate) trait OverGroups {
    type Out;
    fn run<G: VectorGroup>(self) -> Self::Out;
}

/// `body.run::<G>()` with the best group the processor has: eight lanes in explicit AVX-512 registers, or
/// where it has AVX2 eight in two explicit AVX registers side by side (where the compiler, given
/// [`Lanes`], computes square roots and divisions lane by lane; two registers, so that the processor has a
/// second chain of them to work on: `twice`), otherwise [`VECTOR_LANES`] portable lanes compiled for the
/// baseline.
#[inline]
pub(crate) fn best_group<B: OverGroups>(body: B) -> B::Out {
    #[cfg(target_arch = "x86_64")]
    match current() {
        Isa::Avx512 => {
            if let Some(token) = avx512::Avx512::detect() {
                return token.run(body);
            }
        }
        Isa::Avx2 => {
            if let Some(token) = avx2::Avx2::detect() {
                return token.run(body);
            }
        }
        Isa::Baseline => {}
    }
    struct Portable<B>(B);
    impl<B: OverGroups> Compiled for Portable<B> {
        type Out = B::Out;
        #[inline(always)]
        fn run(self) -> B::Out {
            self.0.run::<Lanes<VECTOR_LANES>>()
        }
    }
    #[cfg(test)]
    if current() != Isa::Baseline {
        // Forced to an instruction set that is absent: `forced` refuses that, so not reached.
        unreachable!()
    }
    best(Portable(body))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;

    /// `max` and `min_of` of every pair of `values` on the group `best_group` picks, lane by lane, as bits.
    struct MaxMin<'a>(&'a [(f64, f64)]);

    impl OverGroups for MaxMin<'_> {
        type Out = Vec<[u64; 2]>;
        #[inline(always)]
        fn run<G: VectorGroup>(self) -> Self::Out {
            let mut out = Vec::new();
            for pairs in self.0.chunks_exact(G::POINTS) {
                let a: Vec<f64> = pairs.iter().map(|p| p.0).collect();
                let b: Vec<f64> = pairs.iter().map(|p| p.1).collect();
                let (a, b) = (G::load(&a), G::load(&b));
                let (max, min) = (RefCell::new(Vec::new()), RefCell::new(Vec::new()));
                // `map` visits the lanes in order: a way to read them back.
                a.max(b).map(|x| {
                    max.borrow_mut().push(x.to_bits());
                    x
                });
                a.min_of(b).map(|x| {
                    min.borrow_mut().push(x.to_bits());
                    x
                });
                out.extend(
                    max.into_inner()
                        .into_iter()
                        .zip(min.into_inner())
                        .map(|(x, n)| [x, n]),
                );
            }
            out
        }
    }

    /// Every instruction set's `max` and `min_of` follow [`max_of`] and [`min_of`] bit for bit (zeros of
    /// either sign in either order, NaN on either side or both, infinities, ordinary values), as do `f64`'s
    /// and the kernel's wider [`Lanes`]; and the rule is `f64::max` / `f64::min` wherever those are
    /// specified.
    #[test]
    fn max_and_min_follow_one_rule_on_every_instruction_set() {
        let specials = [
            0.0,
            -0.0,
            1.5,
            -2.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            -f64::NAN,
        ];
        let mut pairs: Vec<(f64, f64)> = specials
            .iter()
            .flat_map(|&a| specials.iter().map(move |&b| (a, b)))
            .collect();
        // A whole number of groups of every size.
        while !pairs.len().is_multiple_of(16) {
            pairs.push((1.0, 2.0));
        }
        let expected: Vec<[u64; 2]> = pairs
            .iter()
            .map(|&(a, b)| [max_of(a, b).to_bits(), min_of(a, b).to_bits()])
            .collect();
        // The rule against `f64::max`/`f64::min`: equal except for two zeros of opposite sign (either may
        // be given) and NaNs (a NaN either way, of either sign and payload).
        for &(a, b) in &pairs {
            let zeros = a == 0.0 && b == 0.0;
            for (rule, std) in [(max_of(a, b), a.max(b)), (min_of(a, b), a.min(b))] {
                if rule.is_nan() || std.is_nan() {
                    assert_eq!(rule.is_nan(), std.is_nan(), "({a}, {b})");
                } else if !zeros {
                    assert_eq!(rule.to_bits(), std.to_bits(), "({a}, {b})");
                }
            }
            // For zeros the rule gives the first operand.
            if zeros {
                assert_eq!(max_of(a, b).to_bits(), a.to_bits());
                assert_eq!(min_of(a, b).to_bits(), a.to_bits());
            }
        }
        // `f64` as a `Real`, and the kernel's 16 lanes.
        let scalar: Vec<[u64; 2]> = pairs
            .iter()
            .map(|&(a, b)| [Real::max(a, b).to_bits(), Real::min_of(a, b).to_bits()])
            .collect();
        assert_eq!(scalar, expected);
        let wide: Vec<[u64; 2]> = pairs
            .chunks_exact(16)
            .flat_map(|p| {
                let a = Lanes::<16>(std::array::from_fn(|l| p[l].0));
                let b = Lanes::<16>(std::array::from_fn(|l| p[l].1));
                let (max, min) = (a.max(b), a.min_of(b));
                (0..16).map(move |l| [max.0[l].to_bits(), min.0[l].to_bits()])
            })
            .collect();
        assert_eq!(wide, expected);
        for isa in [Isa::Baseline, Isa::Avx2, Isa::Avx512] {
            if !isa.available() {
                continue;
            }
            let got = forced(isa, || best_group(MaxMin(&pairs)));
            for (k, (g, e)) in got.iter().zip(&expected).enumerate() {
                assert_eq!(g, e, "{isa:?}: max/min of {:?}", pairs[k]);
            }
            assert_eq!(got.len(), expected.len());
        }
    }
}
