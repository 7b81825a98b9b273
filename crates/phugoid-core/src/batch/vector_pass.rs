//! Pass 3 of a chunk: the closed-form eigenvectors of every point's root, over lane groups.

use super::columns::write_vector;
use super::options::VectorWrite;
use super::source::{Fetch, GroupAt, One, Source};
use crate::exact::structured::{self, VectorInput};
use crate::simd::{self, BlockWriter, OverGroups, VectorGroup};
use num_complex::Complex64;

/// The eigenvectors of the roots in `re`, `im`, with the best lane group the processor has
/// ([`simd::best_group`]); the points whose formula cancels are pushed to `redo`.
pub(super) fn vector_pass<S: Source>(
    cols: &S,
    re: &[f64],
    im: &[f64],
    out: &mut [Complex64],
    redo: &mut Vec<usize>,
    how: VectorWrite,
) {
    struct Pass<'a, S> {
        cols: &'a S,
        re: &'a [f64],
        im: &'a [f64],
        out: &'a mut [Complex64],
        redo: &'a mut Vec<usize>,
        how: VectorWrite,
    }
    impl<S: Source> OverGroups for Pass<'_, S> {
        type Out = ();
        #[inline(always)]
        fn run<G: VectorGroup>(self) {
            vectors::<G, S>(self.cols, self.re, self.im, self.out, self.redo, self.how)
        }
    }
    simd::best_group(Pass {
        cols,
        re,
        im,
        out,
        redo,
        how,
    })
}

/// Closed-form normalized eigenvectors for the roots `re + i im` of a chunk, straight-line over lane groups
/// `G` and stored as they are (the arithmetic of [`structured::eigenvector`], bit for bit), with ordinary
/// stores or streamed ([`BlockWriter`]), and NaN for a real root unless `how.real_pairs`; the few points
/// where Δζ is (nearly) zero or the formula cancels are then done one by one by
/// [`structured::normalized`], and those where it cancels are pushed to `redo`.
#[inline(always)]
fn vectors<G: VectorGroup, S: Source>(
    cols: &S,
    re: &[f64],
    im: &[f64],
    out: &mut [Complex64],
    redo: &mut Vec<usize>,
    how: VectorWrite,
) {
    let n = re.len();
    let full = n - n % G::POINTS;
    let flat: &mut [f64] = bytemuck::cast_slice_mut(out);
    let mut written = BlockWriter::new(&mut flat[..12 * full], how.stream);
    let mut exceptions = Vec::new();
    // The groups' own copy of the columns, each sliced to `full`: one bounds check per group
    // ([`GroupAt`]).
    let (groups, group_re, group_im) = (cols.prefix(full), &re[..full], &im[..full]);
    for i0 in (0..full).step_by(G::POINTS) {
        let at = GroupAt(i0);
        let x: S::In<G> = groups.input(&at);
        let (lr, li): (G, G) = (at.fetch(group_re), at.fetch(group_im));
        let (w, sound) = x.raw_vector(lr, li);
        let (norm2, zeta2, pr, pi) = structured::normalization(&w);
        let mut z = structured::rotated(&w, pr, pi);
        let oscillatory = li.ne(G::splat(0.0));
        if !how.real_pairs && !G::all(oscillatory) {
            let nan = G::splat(f64::NAN);
            for c in &mut z {
                *c = G::select(oscillatory, *c, nan);
            }
        }
        G::write(&mut written, &z);
        let ok = structured::anchored(norm2, zeta2) & sound & norm2.finite();
        // (A real root whose vector is NaN anyway needs no second look.)
        let ok = if how.real_pairs {
            ok
        } else {
            ok | !oscillatory
        };
        if !G::all(ok) {
            exceptions.extend((0..G::POINTS).filter(|&l| !G::lane(ok, l)).map(|l| i0 + l));
        }
    }
    written.finish();
    exceptions.extend(full..n);
    for i in exceptions {
        if !how.real_pairs && im[i] == 0.0 {
            write_vector(&mut out[6 * i..6 * i + 6], None);
            continue;
        }
        let (w, sound) = cols.input(&One(i)).raw_vector(re[i], im[i]);
        match structured::normalized(&w, sound) {
            Some(v) => out[6 * i..6 * i + 6].copy_from_slice(v.as_slice()),
            None => redo.push(i),
        }
    }
}
