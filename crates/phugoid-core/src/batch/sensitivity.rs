//! The exact eigenvalue sensitivities over columns: for every point, `d lambda / d R` of the dominant root
//! of the phugoid and, when asked for, of the short period with respect to each of the sixteen derivatives
//! (Eq. 1's eight, then the full model's terms: [`crate::sensitivity::gradient_names`]), per unit tau.
//!
//! A chunk's roots come from the exact batch ([`super::chunk::exact_chunk_of`], no eigenvectors; the
//! short period's only where its sensitivities are asked for), then the gradients over lane groups of
//! points by [`crate::sensitivity::eigenvalue_gradient`]'s arithmetic ([`gradient_lanes`], the same
//! straight-line code the scalar sensitivities run on one point, so the same bits). The lanes whose root
//! is real, not simple, or not clearly away from a double root are done one by one by the scalar rule.
//! Where a pair is at or near a double root ([`crate::sensitivity::DOUBLE_ROOT_TOLERANCE`]) the eigenvalue
//! has no derivative: its sixteen values are NaN and its status is [`Status::NotApplicable`] (the root
//! stays written); any other NaN has the status of the exact batch.

use super::chunk::exact_chunk_of;
use super::options::VectorWrite;
use super::source::{At, FullChunk, Source};
use super::{parallel, BatchOptions, BatchStats, DerivativeColumns, ModeOutput};
use crate::error::InputError;
use crate::exact::ExactRoots;
use crate::longitudinal::{self, FullDerivatives};
use crate::mode::Roots;
use crate::sensitivity::eigen::{gradient_lanes, C};
use crate::sensitivity::{
    eigenvalue_gradient, is_double_root, pair, DOUBLE_ROOT_TOLERANCE, GRADIENT_LEN,
};
use crate::simd::{self, Compiled, Lanes, Real};
use crate::status::Status;
use crate::PerTau;
use num_complex::Complex64;

/// Points side by side in the gradient pass (one AVX-512 register per value).
const LANES: usize = 8;

/// Where one mode's sensitivities go: its dominant root and status ([`ModeOutput`] without a vector) and,
/// when asked for, [`GRADIENT_LEN`] complex values per point, point after point.
#[derive(Debug)]
pub struct SensitivityOutput<'a> {
    /// The root and status.
    pub mode: ModeOutput<'a>,
    /// `d lambda / d R`, per unit tau, in the order of [`crate::sensitivity::gradient_names`].
    pub gradient: Option<&'a mut [Complex64]>,
}

impl<'a> SensitivityOutput<'a> {
    pub(super) fn check(&self, n: usize, what: &str) -> Result<(), InputError> {
        self.mode.check(n, what)?;
        let len = self.gradient.as_ref().map_or(GRADIENT_LEN * n, |g| g.len());
        if self.mode.vector.is_some() || len != GRADIENT_LEN * n {
            return Err(InputError::new(
                format!("{what}.gradient (length)"),
                len as f64,
                "sixteen values per point (and no vector)",
            ));
        }
        Ok(())
    }

    pub(super) fn split(self, chunk: usize) -> Vec<SensitivityOutput<'a>> {
        let mut rest = self.gradient;
        self.mode
            .split(chunk)
            .into_iter()
            .map(|mode| {
                let k = GRADIENT_LEN * mode.re.len();
                let gradient = rest.take().map(|g| {
                    let (head, tail) = g.split_at_mut(k);
                    rest = Some(tail);
                    head
                });
                SensitivityOutput { mode, gradient }
            })
            .collect()
    }
}

/// The exact sensitivities of the phugoid and, given its outputs, the short period at every point (see the
/// module documentation), chunk by chunk on the pool `options` asks for; the statistics are those of the
/// exact batch plus the points marked at a double root (counted on the phugoid). Without
/// `short_period` its roots are not computed (the phugoid's alone are cheaper); a mode whose gradient is
/// `None` has only its roots and statuses written.
///
/// Errors only for slices of unequal lengths (naming the slice); per-point problems are statuses.
pub fn exact_sensitivities(
    cols: &DerivativeColumns,
    phugoid: SensitivityOutput,
    short_period: Option<SensitivityOutput>,
    options: &BatchOptions,
) -> Result<BatchStats, InputError> {
    cols.check_uniform()?;
    let n = cols.len();
    phugoid.check(n, "phugoid")?;
    if let Some(sp) = &short_period {
        sp.check(n, "short_period")?;
    }
    let chunk = options.chunk_size.max(1);
    let sp_chunks: Vec<Option<SensitivityOutput>> = match short_period {
        Some(sp) => sp.split(chunk).into_iter().map(Some).collect(),
        None => std::iter::repeat_with(|| None)
            .take(n.div_ceil(chunk))
            .collect(),
    };
    let jobs: Vec<(usize, SensitivityOutput, Option<SensitivityOutput>)> = phugoid
        .split(chunk)
        .into_iter()
        .zip(sp_chunks)
        .enumerate()
        .map(|(k, (p, s))| (k * chunk, p, s))
        .collect();
    let work = |(start, mut ph, mut sp): (usize, SensitivityOutput, Option<SensitivityOutput>)| {
        let end = start + ph.mode.re.len();
        let sub = cols.range(start, end);
        // Without the full model's columns the chunk is Eq. (1)'s, read as it is (as the exact batch).
        let mut stats = if sub.is_full() {
            chunk_of(&FullChunk::new(&sub), &sub, &mut ph, sp.as_mut())
        } else {
            chunk_of(&sub, &sub, &mut ph, sp.as_mut())
        };
        stats.by_status = [0; 5];
        for st in ph.mode.status.iter() {
            stats.by_status[usize::from(*st)] += 1;
        }
        stats
    };
    Ok(parallel(jobs, options, work))
}

/// One chunk: the roots, then each mode's gradients.
fn chunk_of<S: Source>(
    src: &S,
    cols: &DerivativeColumns,
    ph: &mut SensitivityOutput,
    mut sp: Option<&mut SensitivityOutput>,
) -> BatchStats {
    let how = VectorWrite {
        stream: false,
        real_pairs: false,
    };
    let stats = exact_chunk_of(
        src,
        &mut ph.mode,
        sp.as_deref_mut().map(|s| &mut s.mode),
        how,
    );
    gradient_pass(src, cols, ph, |r| r.phugoid);
    if let Some(sp) = sp {
        gradient_pass(src, cols, sp, |r| r.short_period);
    }
    stats
}

/// The gradients of one mode over lane groups, compiled for the best instruction set the processor has
/// ([`simd::best`]); the lanes the group cannot answer, and the remainder, by [`point`].
fn gradient_pass<S: Source>(
    src: &S,
    cols: &DerivativeColumns,
    out: &mut SensitivityOutput,
    pick: fn(ExactRoots) -> Roots,
) {
    struct Pass<'a, 'b, 'c, S> {
        src: &'a S,
        cols: &'a DerivativeColumns<'b>,
        out: &'a mut SensitivityOutput<'c>,
        pick: fn(ExactRoots) -> Roots,
    }
    impl<S: Source> Compiled for Pass<'_, '_, '_, S> {
        type Out = ();
        #[inline(always)]
        fn run(self) {
            gradient_pass_inline(self.src, self.cols, self.out, self.pick)
        }
    }
    if out.gradient.is_some() {
        simd::best(Pass {
            src,
            cols,
            out,
            pick,
        })
    }
}

// Lane loops index several arrays in step: the plain form the vectorizer turns into SIMD.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn gradient_pass_inline<S: Source>(
    src: &S,
    cols: &DerivativeColumns,
    out: &mut SensitivityOutput,
    pick: fn(ExactRoots) -> Roots,
) {
    let n = out.mode.re.len();
    let full = n - n % LANES;
    let oscillatory = Status::Oscillatory.code();
    // Clearly away from a double root: |l1 - l2|^2 / |l1|^2 = 4 im^2 / (re^2 + im^2) above twice the
    // tolerance squared (closer pairs, and NaN, take the scalar rule's exact test).
    let far = Lanes::<LANES>::splat((2.0 * DOUBLE_ROOT_TOLERANCE).powi(2));
    let mut rest = Vec::new();
    if let Some(g) = out.gradient.as_deref_mut() {
        let flat: &mut [f64] = bytemuck::cast_slice_mut(g);
        for i0 in (0..full).step_by(LANES) {
            let x: S::In<Lanes<LANES>> = src.input(&At(i0));
            let re = Lanes::<LANES>::load(&out.mode.re[i0..]);
            let im = Lanes::<LANES>::load(&out.mode.im[i0..]).abs();
            let (grad, simple) = gradient_lanes(&x, C { re, im });
            let away = (far * (re * re + im * im)).lt(Lanes::splat(4.0) * im * im);
            let ok = Lanes::select(simple & away, Lanes::splat(1.0), Lanes::splat(0.0));
            for l in 0..LANES {
                let i = i0 + l;
                if ok.0[l] == 1.0 && out.mode.status[i] == oscillatory {
                    let dst = &mut flat[2 * GRADIENT_LEN * i..2 * GRADIENT_LEN * (i + 1)];
                    for k in 0..GRADIENT_LEN {
                        dst[2 * k] = grad[k].re.0[l];
                        dst[2 * k + 1] = grad[k].im.0[l];
                    }
                } else {
                    rest.push(i);
                }
            }
        }
    }
    rest.extend(full..n);
    for i in rest {
        point(&cols.get_full(i), out, i, pick);
    }
}

/// Point `i` of one mode by the scalar rule: its gradient, or NaN (and [`Status::NotApplicable`] at a
/// double root). `pick` chooses the mode's pair from the point's own roots where the batch wrote a real
/// pair's larger root only.
fn point(
    d: &FullDerivatives,
    out: &mut SensitivityOutput,
    i: usize,
    pick: fn(ExactRoots) -> Roots,
) {
    let lambda = Complex64::new(out.mode.re[i], out.mode.im[i]);
    let status = out.mode.status[i];
    let roots = if status == Status::Oscillatory.code() {
        Some(Roots::Oscillatory(PerTau(lambda)))
    } else if status == Status::Real.code() {
        // Rare: the partner of a real pair from the point's own solve.
        longitudinal::exact::roots(d).ok().map(pick)
    } else {
        None
    };
    let gradient = roots.and_then(|r| {
        let (l1, _, distance) = pair(&r);
        if is_double_root(distance) {
            None
        } else {
            eigenvalue_gradient(d, l1)
        }
    });
    if gradient.is_none() && roots.is_some() {
        out.mode.status[i] = Status::NotApplicable.code();
    }
    if let Some(g) = out.gradient.as_deref_mut() {
        let g = &mut g[GRADIENT_LEN * i..GRADIENT_LEN * (i + 1)];
        match gradient {
            Some((grad, _)) => g.copy_from_slice(&grad),
            None => g.fill(Complex64::new(f64::NAN, f64::NAN)),
        }
    }
}
