//! An approximation's roots over a chunk, without eigenvectors: the closed forms over lane groups
//! ([`approx::lane_pair`], the arithmetic [`approx::estimate_roots`] runs for one airplane), each point read
//! and its validity tested once, compiled for the best instruction set the processor has.
//!
//! A point the lane test of validity does not pass ([`KernelInput::valid`] and C_D/C_L finite where
//! given: a sufficient condition of [`model_at`]'s rule, see [`read`]) is decided again by that rule, one
//! by one, with the scalar [`approx::estimate_roots`] where it is valid after all.

// Lane loops index several arrays in step: the plain form the vectorizer turns into SIMD.
#![allow(clippy::needless_range_loop)]

use super::approx::model_at;
use super::source::{At, Fetch, FullChunk, One, Source};
use super::{DerivativeColumns, ModeOutput};
use crate::applicability::Verdict;
use crate::approx::{self, Method};
use crate::exact::structured::{Extras, FullInput, KernelInput};
use crate::simd::{self, Compiled, Lanes, Real};
use crate::status::Status;

/// Airplanes side by side: one AVX-512 register per value (two AVX2 ones).
const LANES: usize = 8;

/// A point, or lanes of points, as the closed forms take them.
struct Group<T: Real> {
    /// The effective derivatives ([`crate::longitudinal::FullDerivatives::effective`]).
    x: [T; 8],
    /// The full model's other terms (zero, level flight, for Eq. (1)'s columns).
    e: Extras<T>,
    /// R_M,u.
    rm_u: T,
    /// C_D/C_L, where given.
    cd_over_cl: Option<T>,
    /// Valid input (a sufficient condition: see [`read`]).
    valid: T::Mask,
}

/// The point or lanes `f` reads. `valid` is the exact kernel's test of its input
/// ([`KernelInput::valid`]: the effective derivatives finite, `R_g > 0`, the other terms finite, a
/// regular mass matrix) and C_D/C_L finite where it is given; where it holds, [`model_at`] accepts the point
/// (an effective derivative is finite only where its two parts are, and `sin gamma0` only where gamma0
/// is). The converse fails only where a derivative and its speed part are finite and their sum is not:
/// such points are decided by [`model_at`] itself.
#[inline(always)]
fn read<T: Real, F: Fetch<T>>(
    cols: &DerivativeColumns,
    full: Option<&FullChunk>,
    cd_over_cl: Option<&[f64]>,
    f: &F,
) -> Group<T> {
    let zero = T::splat(0.0);
    let (x, e, valid) = match full {
        Some(chunk) => {
            let input: FullInput<T> = chunk.input(f);
            let valid = input.valid();
            (input.x, input.e, valid)
        }
        None => {
            let x: [T; 8] = cols.input(f);
            (x, Extras::zero(), x.valid())
        }
    };
    // EXTRA_NAMES order: R_M,u is the third.
    let rm_u = match cols.extras[2] {
        Some(c) => f.fetch(c),
        None => zero,
    };
    let cd_over_cl = cd_over_cl.map(|c| f.fetch(c));
    let valid = match cd_over_cl {
        Some(r) => valid & r.finite(),
        None => valid,
    };
    Group {
        x,
        e,
        rm_u,
        cd_over_cl,
        valid,
    }
}

/// The status code as a value of the lanes.
#[inline(always)]
fn code<T: Real>(s: Status) -> T {
    T::splat(f64::from(s.code()))
}

/// `(re, im, low, status code)` of the pair by `method` (one [`approx::has_lane_form`]): the dominant root
/// and the smaller real root as [`crate::mode::PairLanes`] gives them where the method applies and the
/// roots are finite (an `Ok` of [`approx::estimate_roots`]), NaN with [`Status::NotApplicable`] for an `Err`,
/// NaN with [`Status::InvalidInput`] where `g` is not `valid`.
#[inline(always)]
fn evaluate<T: Verdict>(method: Method, g: &Group<T>) -> [T; 4] {
    let nan = T::splat(f64::NAN);
    let Some((pair, why)) = approx::lane_pair(method, &g.x, &g.e, g.rm_u, g.cd_over_cl) else {
        return [nan, nan, nan, code(Status::NotApplicable)];
    };
    let ok = g.valid & !T::fails(why) & pair.finite();
    let status = T::select(
        g.valid,
        T::select(
            ok,
            T::select(pair.osc, code(Status::Oscillatory), code(Status::Real)),
            code(Status::NotApplicable),
        ),
        code(Status::InvalidInput),
    );
    [
        T::select(ok, pair.re, nan),
        T::select(ok, pair.im, nan),
        T::select(ok, pair.low, nan),
        status,
    ]
}

/// Where [`lane_loop`] puts a point's `[re, im, low, status code]` (see [`evaluate`]).
trait Sink {
    /// Points `i0..i0 + LANES`.
    fn lanes(&mut self, i0: usize, v: &[Lanes<LANES>; 4]);
    /// Point `i`.
    fn one(&mut self, i: usize, v: &[f64; 4]);
}

impl Sink for ModeOutput<'_> {
    #[inline(always)]
    fn lanes(&mut self, i0: usize, [re, im, _, status]: &[Lanes<LANES>; 4]) {
        self.re[i0..i0 + LANES].copy_from_slice(&re.0);
        self.im[i0..i0 + LANES].copy_from_slice(&im.0);
        for l in 0..LANES {
            self.status[i0 + l] = status.0[l] as u8;
        }
    }
    #[inline(always)]
    fn one(&mut self, i: usize, &[re, im, _, status]: &[f64; 4]) {
        self.re[i] = re;
        self.im[i] = im;
        self.status[i] = status as u8;
    }
}

/// Every point of the chunk `cols` by `method` (one [`approx::has_lane_form`]) into `sink`, in lane
/// groups and the remainder one by one; returns the points the lane test of validity did not pass
/// (written [`Status::InvalidInput`]), for the caller to decide by the scalar rule.
#[inline(always)]
fn lane_loop<S: Sink>(
    method: Method,
    cols: &DerivativeColumns,
    full: Option<&FullChunk>,
    cd_over_cl: Option<&[f64]>,
    sink: &mut S,
) -> Vec<usize> {
    let n = cols.len();
    let invalid = f64::from(Status::InvalidInput.code());
    let mut redo = Vec::new();
    let whole = n - n % LANES;
    for i0 in (0..whole).step_by(LANES) {
        let g: Group<Lanes<LANES>> = read(cols, full, cd_over_cl, &At(i0));
        let v = evaluate(method, &g);
        sink.lanes(i0, &v);
        if !Lanes::all(g.valid) {
            redo.extend((0..LANES).filter(|&l| v[3].0[l] == invalid).map(|l| i0 + l));
        }
    }
    for i in whole..n {
        let g: Group<f64> = read(cols, full, cd_over_cl, &One(i));
        let v = evaluate(method, &g);
        sink.one(i, &v);
        if !g.valid {
            redo.push(i);
        }
    }
    redo
}

/// The pairs of every point of `cols` by `method` (one [`approx::has_lane_form`]) into `out`, through the
/// batch's lane path ([`roots_pass`] without the scalar decision of the points it rejects): returns those
/// points (written NaN, [`Status::InvalidInput`]), which the caller decides by the scalar rule
/// ([`approx::estimate_roots`] of the point's model).
pub(crate) fn pairs_pass(
    method: Method,
    cols: &DerivativeColumns,
    cd_over_cl: Option<&[f64]>,
    out: &mut PairOutput,
) -> Vec<usize> {
    struct Pass<'a, 'b, 'c> {
        method: Method,
        cols: &'a DerivativeColumns<'b>,
        cd_over_cl: Option<&'a [f64]>,
        out: &'a mut PairOutput<'c>,
    }
    impl Compiled for Pass<'_, '_, '_> {
        type Out = Vec<usize>;
        #[inline(always)]
        fn run(self) -> Vec<usize> {
            let full = self.cols.is_full().then(|| FullChunk::new(self.cols));
            lane_loop(
                self.method,
                self.cols,
                full.as_ref(),
                self.cd_over_cl,
                self.out,
            )
        }
    }
    debug_assert!(approx::has_lane_form(method));
    debug_assert_eq!(out.status.len(), cols.len());
    simd::best(Pass {
        method,
        cols,
        cd_over_cl,
        out,
    })
}

/// A pair per point as [`pairs_pass`] writes it: the dominant root `re + i im` (`im = 0` for a real
/// pair), the smaller real root `low` of a real pair, the [`Status`] code; slices of the chunk's length.
pub(crate) struct PairOutput<'a> {
    pub re: &'a mut [f64],
    pub im: &'a mut [f64],
    pub low: &'a mut [f64],
    pub status: &'a mut [u8],
}

impl Sink for PairOutput<'_> {
    #[inline(always)]
    fn lanes(&mut self, i0: usize, [re, im, low, status]: &[Lanes<LANES>; 4]) {
        self.re[i0..i0 + LANES].copy_from_slice(&re.0);
        self.im[i0..i0 + LANES].copy_from_slice(&im.0);
        self.low[i0..i0 + LANES].copy_from_slice(&low.0);
        for l in 0..LANES {
            self.status[i0 + l] = status.0[l] as u8;
        }
    }
    #[inline(always)]
    fn one(&mut self, i: usize, &[re, im, low, status]: &[f64; 4]) {
        self.re[i] = re;
        self.im[i] = im;
        self.low[i] = low;
        self.status[i] = status as u8;
    }
}

/// The roots of every point of the chunk `cols` by the approximation `method` (every one has a lane form,
/// [`approx::has_lane_form`]) into `out` (its `re`, `im`, `status`), as [`super::approx_phugoid`] defines
/// them.
pub(super) fn roots_pass(
    method: Method,
    cols: &DerivativeColumns,
    cd_over_cl: Option<&[f64]>,
    out: &mut ModeOutput,
) {
    struct Pass<'a, 'b, 'c> {
        method: Method,
        cols: &'a DerivativeColumns<'b>,
        cd_over_cl: Option<&'a [f64]>,
        out: &'a mut ModeOutput<'c>,
    }
    impl Compiled for Pass<'_, '_, '_> {
        type Out = ();
        #[inline(always)]
        fn run(self) {
            roots_pass_inline(self.method, self.cols, self.cd_over_cl, self.out)
        }
    }
    simd::best(Pass {
        method,
        cols,
        cd_over_cl,
        out,
    })
}

#[inline(always)]
fn roots_pass_inline(
    method: Method,
    cols: &DerivativeColumns,
    cd_over_cl: Option<&[f64]>,
    out: &mut ModeOutput,
) {
    debug_assert!(approx::has_lane_form(method));
    let full = cols.is_full().then(|| FullChunk::new(cols));
    let full = full.as_ref();
    // Points the lane test of validity does not pass, decided again by `model_at`.
    for i in lane_loop(method, cols, full, cd_over_cl, out) {
        match model_at(cols, full.is_some(), cd_over_cl, i) {
            Ok(model) => write(out, i, approx::estimate_roots(method, &model)),
            Err(status) => out.write_nan(i, status.code()),
        }
    }
}

/// Point `i`'s roots, or NaN where the method does not apply.
fn write(out: &mut ModeOutput, i: usize, roots: Result<crate::Roots, approx::NotApplicable>) {
    match roots {
        Ok(r) => out.write_roots(i, &r),
        Err(_) => out.write_nan(i, Status::NotApplicable.code()),
    }
}
