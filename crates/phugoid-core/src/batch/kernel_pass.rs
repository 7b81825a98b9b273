//! Pass 1 of a chunk: the kernel tier over lane groups of points, its later stages over the points the
//! first declines (gathered into full lane groups), the roots into the outputs and each point's
//! [`Fallback`] code into a state column.

// Lane loops index several arrays in step: the plain form the vectorizer turns into SIMD.
#![allow(clippy::needless_range_loop)]

use super::source::{At, Gather, One, Source};
use super::ModeOutput;
use crate::exact::structured::{self, KernelInput, KernelRoots, Stage};
use crate::simd::{self, Compiled, Lanes, Real};
use crate::status::Status;

/// Airplanes solved side by side in the straight-line kernel (independent work for the processor's
/// pipelines, and SIMD where the compiler finds it).
const LANES: usize = 16;

/// The kernel pass, compiled for the best instruction set the processor has: the roots, branch-free,
/// [`LANES`] airplanes at a time, the remainder one by one; the kernel's [`Fallback`] code per point in
/// `state`. (Portable [`Lanes`]: the compiler vectorizes the kernel's long chains of arithmetic well.)
/// With `raw`, each point's kernel result `[ph_re, ph_im, ph_re2, sp_re, sp_im, sp_re2]` too (both real
/// roots of a real pair, which the mode outputs do not hold), where its roots are written.
pub(super) fn kernel_pass<S: Source>(
    cols: &S,
    ph: &mut ModeOutput,
    sp: Option<&mut ModeOutput>,
    state: &mut [u8],
    raw: Option<&mut [[f64; 6]]>,
) {
    struct Pass<'a, 'c, 'd, S> {
        cols: &'a S,
        ph: &'a mut ModeOutput<'c>,
        sp: Option<&'a mut ModeOutput<'d>>,
        state: &'a mut [u8],
        raw: Option<&'a mut [[f64; 6]]>,
    }
    impl<S: Source> Compiled for Pass<'_, '_, '_, S> {
        type Out = ();
        #[inline(always)]
        fn run(self) {
            kernel_pass_inline(self.cols, self.ph, self.sp, self.state, self.raw)
        }
    }
    simd::best(Pass {
        cols,
        ph,
        sp,
        state,
        raw,
    })
}

/// One kernel stage over a lane group (`resume`: see [`structured::kernel_stage`]).
#[inline(always)]
fn lane_stage<I: KernelInput<Lanes<LANES>>>(
    polish_sp: bool,
    stage: Stage,
    x: &I,
    resume: &[Lanes<LANES>; 2],
) -> KernelRoots<Lanes<LANES>> {
    if polish_sp {
        structured::kernel_stage::<Lanes<LANES>, I, true>(stage, x, resume)
    } else {
        structured::kernel_stage::<Lanes<LANES>, I, false>(stage, x, resume)
    }
}

/// Lane `l` of a lane group's result.
#[inline(always)]
fn lane(k: &KernelRoots<Lanes<LANES>>, l: usize) -> KernelRoots<f64> {
    KernelRoots {
        ph_re: k.ph_re.0[l],
        ph_im: k.ph_im.0[l],
        ph_re2: k.ph_re2.0[l],
        sp_re: k.sp_re.0[l],
        sp_im: k.sp_im.0[l],
        sp_re2: k.sp_re2.0[l],
        reason: k.reason.0[l],
        resume: [k.resume[0].0[l], k.resume[1].0[l]],
    }
}

/// The status code of a dominant root's imaginary part. Why a bitwise select of the two codes, not a
/// branch: in a lane group's loop the compiler then forms the codes of all lanes with vector compares,
/// where the branch is compiled lane by lane.
#[inline(always)]
fn root_status(im: f64) -> u8 {
    let (real, oscillatory) = (Status::Real.code(), Status::Oscillatory.code());
    let is_real = 0u8.wrapping_sub(u8::from(im == 0.0));
    oscillatory ^ ((real ^ oscillatory) & is_real)
}

/// The state byte of a kernel reason: its [`Fallback`] code (`reason as u8`). The reason is always one of
/// the codes, a small non-negative integer, so adding 2^52 puts it, exactly, in the low bits of the sum's
/// significand. Why not `as u8`: that conversion saturates, which the compiler does lane by lane; the sum
/// and the truncation vectorize.
#[inline(always)]
fn fallback_byte(reason: f64) -> u8 {
    let byte = (reason + 4_503_599_627_370_496.0).to_bits() as u8;
    debug_assert_eq!(byte, reason as u8, "a kernel reason is a fallback code");
    byte
}

/// The kernel's roots of point `i` into the outputs, its [`Fallback`] code into `state`.
#[inline(always)]
fn write_kernel(
    i: usize,
    k: &KernelRoots<f64>,
    ph: &mut ModeOutput,
    sp: Option<&mut ModeOutput>,
    state: &mut [u8],
    raw: Option<&mut [[f64; 6]]>,
) {
    if let Some(raw) = raw {
        raw[i] = [k.ph_re, k.ph_im, k.ph_re2, k.sp_re, k.sp_im, k.sp_re2];
    }
    ph.re[i] = k.ph_re;
    ph.im[i] = k.ph_im;
    ph.status[i] = root_status(k.ph_im);
    state[i] = fallback_byte(k.reason);
    if let Some(sp) = sp {
        // The dominant real root is the larger one.
        sp.re[i] = if k.sp_im == 0.0 {
            k.sp_re.max(k.sp_re2)
        } else {
            k.sp_re
        };
        sp.im[i] = k.sp_im;
        sp.status[i] = root_status(k.sp_im);
    }
}

/// The first stage's results for the lane group at `i0`, as [`write_kernel`] writes each lane but, for the
/// phugoid alone, in whole-group stores (stored lane by lane, the writes would be a large share of the
/// pass), and the lanes to retry, with their iterates, onto `retry`.
#[inline(always)]
fn write_group(
    i0: usize,
    k: &KernelRoots<Lanes<LANES>>,
    ph: &mut ModeOutput,
    sp: Option<&mut ModeOutput>,
    state: &mut [u8],
    mut raw: Option<&mut [[f64; 6]]>,
    retry: &mut Vec<(usize, [f64; 2])>,
) {
    if let Some(sp) = sp {
        // Both modes (the rarer call): lane by lane, as the later stages write.
        for l in 0..LANES {
            write_kernel(
                i0 + l,
                &lane(k, l),
                ph,
                Some(&mut *sp),
                state,
                raw.as_deref_mut(),
            );
        }
    } else if let Some(raw) = raw {
        for l in 0..LANES {
            write_kernel(i0 + l, &lane(k, l), ph, None, state, Some(&mut *raw));
        }
    } else {
        let range = i0..i0 + LANES;
        ph.re[range.clone()].copy_from_slice(&k.ph_re.0);
        ph.im[range.clone()].copy_from_slice(&k.ph_im.0);
        // Formed in local arrays, then stored: written lane by lane into the columns, the codes are
        // computed lane by lane too (the compiler does not vectorize them across the stores).
        let status: [u8; LANES] = std::array::from_fn(|l| root_status(k.ph_im.0[l]));
        ph.status[range.clone()].copy_from_slice(&status);
        let codes: [u8; LANES] = std::array::from_fn(|l| fallback_byte(k.reason.0[l]));
        state[range].copy_from_slice(&codes);
    }
    if !Lanes::all(k.reason.le(Lanes::splat(0.0))) {
        for l in 0..LANES {
            if Stage::Fast.retry(k.reason.0[l]).is_some() {
                retry.push((i0 + l, [k.resume[0].0[l], k.resume[1].0[l]]));
            }
        }
    }
}

// Index loops over several parallel slices are the structure-of-arrays form the vectorizer wants.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn kernel_pass_inline<S: Source>(
    cols: &S,
    ph: &mut ModeOutput,
    mut sp: Option<&mut ModeOutput>,
    state: &mut [u8],
    mut raw: Option<&mut [[f64; 6]]>,
) {
    let n = cols.len();
    let full = n - n % LANES;
    let polish_sp = sp.is_some();
    // Stage 1 for every point; the points it declines with a reason a later stage retries are gathered
    // (per stage, each with the iterate it reached: [`KernelRoots::resume`]) and run again in full lane
    // groups; what is left over runs one by one. (The kernel is called here, not in a closure: a closure
    // would not be compiled with this function's target features.)
    let mut retry: Vec<(usize, [f64; 2])> = Vec::new();
    let no_resume = [Lanes([0.0; LANES]); 2];
    for i0 in (0..full).step_by(LANES) {
        let x = cols.kernel_input::<LANES, _>(&At(i0));
        let k = lane_stage(polish_sp, Stage::Fast, &x, &no_resume);
        write_group(
            i0,
            &k,
            ph,
            sp.as_deref_mut(),
            state,
            raw.as_deref_mut(),
            &mut retry,
        );
    }
    let mut single: Vec<(usize, Stage, [f64; 2])> =
        (full..n).map(|i| (i, Stage::Fast, [0.0; 2])).collect();
    for stage in [Stage::Thorough, Stage::Dominant] {
        let points = std::mem::take(&mut retry);
        let gathered = points.len() - points.len() % LANES;
        for g in points[..gathered].chunks_exact(LANES) {
            let x = cols.kernel_input::<LANES, _>(&Gather(g));
            let resume = std::array::from_fn(|j| Lanes(std::array::from_fn(|l| g[l].1[j])));
            let k = lane_stage(polish_sp, stage, &x, &resume);
            for (l, &(i, _)) in g.iter().enumerate() {
                let r = lane(&k, l);
                if stage.retry(r.reason).is_some() {
                    retry.push((i, r.resume));
                }
                if stage.keeps(r.reason) {
                    write_kernel(i, &r, ph, sp.as_deref_mut(), state, raw.as_deref_mut());
                }
            }
        }
        single.extend(points[gathered..].iter().map(|&(i, r)| (i, stage, r)));
    }
    // The rest one by one, each from the stage it has reached, through the stages after it.
    for (i, from, resume) in single {
        let k = if polish_sp {
            structured::kernel_from::<_, true>(&cols.input(&One(i)), from, resume)
        } else {
            structured::kernel_from::<_, false>(&cols.input(&One(i)), from, resume)
        };
        if let Some(k) = k {
            write_kernel(i, &k, ph, sp.as_deref_mut(), state, raw.as_deref_mut());
        }
    }
}
