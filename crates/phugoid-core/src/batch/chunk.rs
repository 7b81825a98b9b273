//! One chunk of an exact batch: the exact dispatch's rule ([`crate::exact::Tier`]) over columns.

use super::kernel_pass::kernel_pass;
use super::options::VectorWrite;
use super::source::{FullChunk, Source};
use super::vector_pass::vector_pass;
use super::{BatchStats, DerivativeColumns, ModeOutput};
use crate::exact::dispatch::{self, Answer, Need};
use crate::exact::point::Point;
use crate::exact::{Fallback, Path};
use crate::status::Status;

/// Write both modes of point `i` from a tier's answer (roots, and the vectors it holds: NaN where
/// [`Need`] asked for none), or NaN with the status code of its error.
fn write_answer(
    result: Result<Answer, crate::Error>,
    i: usize,
    ph: &mut ModeOutput,
    sp: Option<&mut ModeOutput>,
) {
    match result {
        Ok(a) => {
            ph.write_mode(i, &a.phugoid);
            if let Some(sp) = sp {
                sp.write_mode(i, &a.short_period);
            }
        }
        Err(e) => {
            let code = Status::of_error(&e).code();
            ph.write_nan(i, code);
            if let Some(sp) = sp {
                sp.write_nan(i, code);
            }
        }
    }
}

/// A point's state in [`exact_chunk`] once it is to be written after the vector pass (invalid input, or the
/// generic tier's answer).
const LATE: u8 = u8::MAX;

/// One chunk of [`exact_modes`], the exact dispatch's rule ([`crate::exact::Tier`]) over columns: (1) the
/// kernel tier, straight-line over lanes; (2) for the points it declines, the later tiers
/// ([`dispatch::after_kernel`]), of which the second tier's roots are written at once; (3) the closed-form
/// eigenvectors of every point in one vectorized pass; (4) where a kernel answer's eigenvector cancels, the
/// later tiers again, and the generic tier's answers (rare), NaN and [`Status::InvalidInput`] for invalid
/// inputs.
// Index loops over several parallel slices are the structure-of-arrays form the vectorizer wants.
#[allow(clippy::needless_range_loop)]
pub(super) fn exact_chunk(
    cols: &DerivativeColumns,
    ph: &mut ModeOutput,
    sp: Option<&mut ModeOutput>,
    how: VectorWrite,
) -> BatchStats {
    // Without the full model's columns the chunk is Eq. (1)'s, read as it is.
    if cols.is_full() {
        exact_chunk_of(&FullChunk::new(cols), ph, sp, how)
    } else {
        exact_chunk_of(cols, ph, sp, how)
    }
}

/// [`exact_chunk`] over the inputs `cols`.
#[allow(clippy::needless_range_loop)]
pub(super) fn exact_chunk_of<S: Source>(
    cols: &S,
    ph: &mut ModeOutput,
    mut sp: Option<&mut ModeOutput>,
    how: VectorWrite,
) -> BatchStats {
    let n = cols.len();
    let need = Need {
        vectors: [
            ph.vector.is_some(),
            sp.as_ref().is_some_and(|s| s.vector.is_some()),
        ],
        real_pairs: how.real_pairs,
    };
    // Per point: 0 (the kernel answered), the Fallback code that sent it to the second tier, or LATE.
    let mut state = vec![0u8; n];
    kernel_pass(cols, ph, sp.as_deref_mut(), &mut state, None);
    let mut stats = BatchStats {
        points: n,
        ..BatchStats::default()
    };
    // Points written after the vector pass: a tier's answer, or the error that makes the point NaN.
    let mut late: Vec<(usize, Result<Answer, crate::Error>)> = Vec::new();
    // (The blocks the kernel answered whole are skipped in one vectorized test each.)
    const BLOCK: usize = 64;
    let blocks: Vec<usize> = (0..n.div_ceil(BLOCK))
        .filter(|&k| {
            state[k * BLOCK..n.min(k * BLOCK + BLOCK)]
                .iter()
                .fold(0, |any, &s| any | s)
                != 0
        })
        .collect();
    for i in blocks
        .into_iter()
        .flat_map(|k| k * BLOCK..n.min(k * BLOCK + BLOCK))
    {
        let Some(why) = Fallback::from_code(state[i]) else {
            continue;
        };
        let d = cols.point(i);
        if let Err(e) = d.validate() {
            late.push((i, Err(e.into())));
            state[i] = LATE;
            continue;
        }
        let k = usize::from(why.code() - 1);
        match dispatch::after_kernel(&d, why, need) {
            Ok((answer, Path::Polished(_))) => {
                // The vectors follow in the vector pass (the same arithmetic, the same bits).
                stats.polished += 1;
                stats.polished_reasons[k] += 1;
                ph.write_roots(i, &answer.phugoid.roots);
                if let Some(sp) = sp.as_deref_mut() {
                    sp.write_roots(i, &answer.short_period.roots);
                }
            }
            result => {
                stats.fallbacks += 1;
                stats.fallback_reasons[k] += 1;
                late.push((i, result.map(|(a, _)| a)));
                state[i] = LATE;
            }
        }
    }
    // The vectors of every point (those written late are overwritten below).
    let mut redo = Vec::new();
    if let Some(v) = ph.vector.as_deref_mut() {
        vector_pass(cols, ph.re, ph.im, v, &mut redo, how);
    }
    if let Some(sp) = sp.as_deref_mut() {
        if let Some(v) = sp.vector.as_deref_mut() {
            vector_pass(cols, sp.re, sp.im, v, &mut redo, how);
        }
    }
    redo.sort_unstable();
    redo.dedup();
    for i in redo {
        if state[i] == LATE {
            continue;
        }
        let d = cols.point(i);
        let result = match Fallback::from_code(state[i]) {
            // A kernel answer whose eigenvector cancels: the later tiers, as for any point the kernel
            // declines, counted under DegenerateVector.
            None => {
                let why = Fallback::DegenerateVector;
                let k = usize::from(why.code() - 1);
                match dispatch::after_kernel(&d, why, need) {
                    Ok((answer, Path::Polished(_))) => {
                        stats.polished += 1;
                        stats.polished_reasons[k] += 1;
                        Ok(answer)
                    }
                    result => {
                        stats.fallbacks += 1;
                        stats.fallback_reasons[k] += 1;
                        result.map(|(a, _)| a)
                    }
                }
            }
            // The second tier checked its vectors with the same arithmetic as the vector pass, so this is
            // not reached; were it, the generic tier answers, under the kernel's reason.
            Some(why) => {
                let k = usize::from(why.code() - 1);
                stats.polished -= 1;
                stats.polished_reasons[k] -= 1;
                stats.fallbacks += 1;
                stats.fallback_reasons[k] += 1;
                d.generic_answer(need)
            }
        };
        late.push((i, result));
    }
    for (i, result) in late {
        write_answer(result, i, ph, sp.as_deref_mut());
    }
    stats.count_status(ph);
    stats
}
