//! One batch call over every broadcast point: the inputs validated and laid out as the core's columns, the
//! core's structure-of-arrays entry point run chunk by chunk, the first invalid point reported with its
//! argument, value and index, and the upper-half-plane eigenvalue written into the output.

use crate::form::Form;
use crate::inputs::Inputs;
use crate::populate::{self, Pages};
use crate::scratch::Scratch;
use crate::{huge_pages, parallel, pool};
use phugoid_core::batch::{self, BatchOptions, ModeOutput, VectorStores};
use phugoid_core::units::{Meters, MetersPerSecond};
use phugoid_core::{Complex64, Method, PerTau, ReferenceScales, Status};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// Which exact mode `exact()` returns.
#[derive(Clone, Copy, PartialEq)]
pub(crate) enum ExactMode {
    Phugoid,
    ShortPeriod,
}

/// The results of one batch call, per point.
pub(crate) struct Batch {
    pub ev: pool::Buffer,
    pub vectors: Option<pool::Buffer>,
    pub status: Vec<u8>,
}

/// Validate and evaluate every point: the columns of the core's structure-of-arrays entry point
/// ([`form::Soa`]), [`batch::exact_modes`] or [`batch::approx_phugoid`], then the upper-half-plane eigenvalue
/// (NaN unless oscillatory), in 1/s when asked.
///
/// Chunk by chunk ([`parallel::CHUNK`] points): the core writes its roots into small buffers that stay in
/// cache and its eigenvectors straight into the array handed to numpy, and the outputs are allocated zeroed
/// (mapped as they are first written), so that each output byte is written once.
pub(crate) fn run_batch(
    inputs: &Inputs<'_>,
    form: &Form,
    method: Method,
    mode: ExactMode,
    vectors: bool,
    per_second: bool,
    serial: bool,
) -> PyResult<Batch> {
    let n = inputs.len();
    // Buffers freed by earlier results ([`pool`]), or zeroed allocations: the operating system maps zero
    // pages lazily, so nothing is written twice.
    let (mut ev, ev_pages) = pool::take(n, huge_pages::advise);
    let mut st = vec![0u8; n];
    let (mut vec, vec_pages) = match vectors.then(|| pool::take(6 * n, huge_pages::advise)) {
        Some((v, pages)) => (Some(v), pages),
        None => (None, Pages::Mapped),
    };
    let dest = Dest {
        ev: &mut ev,
        vectors: vec.as_deref_mut(),
        status: &mut st,
        pages: [ev_pages, vec_pages],
    };
    run_batch_into(inputs, form, method, mode, dest, per_second, serial)?;
    Ok(Batch {
        ev,
        vectors: vec,
        status: st,
    })
}

/// Where a batch's results go: the arrays returned to numpy, allocated here, or the caller's `out=`.
pub(crate) struct Dest<'a> {
    pub ev: &'a mut [Complex64],
    pub vectors: Option<&'a mut [Complex64]>,
    pub status: &'a mut [u8],
    /// Whether `ev` and `vectors` are fresh memory, mapped a chunk at a time ahead of its writes.
    pub pages: [Pages; 2],
}

/// [`run_batch`] into `dest` (every element is written).
pub(crate) fn run_batch_into(
    inputs: &Inputs<'_>,
    form: &Form,
    method: Method,
    mode: ExactMode,
    dest: Dest<'_>,
    per_second: bool,
    serial: bool,
) -> PyResult<()> {
    let n = inputs.len();
    let soa = form
        .soa(inputs, serial)
        .map_err(|(i, e)| inputs.locate(i, &e))?;
    let cols = soa
        .columns()
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let scales = soa.scales();
    let cd_over_cl = soa.cd_over_cl();
    // The core sees one chunk at a time: whether to stream (the vectors and the eigenvalues) is decided on
    // the whole output, by the core's rule (its size, and whether streaming pays on this processor). Not
    // into fresh pages: a chunk's fresh pages were just zeroed through the cache (by `populate` or by
    // their faults), and a streaming store would evict the lines it could have written.
    // (Chunks a helper thread mapped were zeroed on its processor; streaming into those was no faster.)
    let fresh = dest.pages.contains(&Pages::Fresh);
    let vector_stores = if VectorStores::Auto.streams(n) && !fresh {
        VectorStores::Streaming
    } else {
        VectorStores::Cached
    };
    let pages = populate::ChunkPages::new(
        &[
            (dest.pages[0], Some(&*dest.ev), 1),
            (dest.pages[1], dest.vectors.as_deref(), 6),
        ],
        parallel::CHUNK,
        n,
    );
    let chunk = |start: usize,
                 ev: &mut [Complex64],
                 vector: Option<&mut [Complex64]>,
                 st: &mut [u8]|
     -> Result<(), (usize, PyErr)> {
        let m = ev.len();
        let end = start + m;
        pages.before_chunk(start / parallel::CHUNK);
        let sub = cols.range(start, end);
        // Kept by the thread from chunk to chunk, not zeroed: the core writes every point's root.
        let mut roots = Scratch::<2>::take(m);
        let [re, im] = roots.slices();
        let out = ModeOutput {
            re: &mut *re,
            im: &mut *im,
            status: st,
            vector,
        };
        let options = BatchOptions {
            threads: Some(1),
            chunk_size: m.max(1),
            vector_stores,
            // The array convention: a vector only for an oscillatory mode.
            vectors_of_real_pairs: false,
        };
        let done = match (method, mode) {
            (Method::Exact, ExactMode::ShortPeriod) => {
                let mut phugoid = Scratch::<2>::take(m);
                let [pr, pi] = phugoid.slices();
                let mut ps = vec![0u8; m];
                let ph = ModeOutput {
                    re: pr,
                    im: pi,
                    status: &mut ps,
                    vector: None,
                };
                batch::exact_modes(&sub, ph, Some(out), &options)
            }
            (Method::Exact, ExactMode::Phugoid) => batch::exact_phugoid(&sub, out, &options),
            (approximation, _) => {
                let r = cd_over_cl.map(|r| &r[start..end]);
                batch::approx_phugoid(approximation, &sub, r, out, &options)
            }
        };
        done.map_err(|e| (start, PyValueError::new_err(e.to_string())))?;
        // The first error of the chunk, with its argument, value and index. At one point the checks come in
        // this order: a point the core marked invalid, C_D/C_L not finite (checked even where the method
        // does not use it: a NaN input is an error), reference scales not positive.
        let ratio_at = |i: usize| match cd_over_cl {
            Some(r) => phugoid_core::error::finite("derivatives.cd_over_cl", r[i]).map(|_| ()),
            None => Ok(()),
        };
        let scales_at = |i: usize| {
            scales
                .map(|(v, c)| ReferenceScales::new(MetersPerSecond(v[i]), Meters(c[i])))
                .transpose()
        };
        let invalid = st.iter().position(|&s| s == Status::InvalidInput.code());
        let bad_ratio = cd_over_cl.and_then(|_| (start..end).position(|i| ratio_at(i).is_err()));
        let bad_scale = scales.and_then(|_| (start..end).position(|i| scales_at(i).is_err()));
        if let Some(j) = [invalid, bad_ratio, bad_scale].into_iter().flatten().min() {
            let i = start + j;
            let error = if st[j] == Status::InvalidInput.code() {
                match form.model(inputs, i) {
                    Err(e) => inputs.locate(i, &e),
                    Ok(_) => PyValueError::new_err(format!("point {i}: invalid input")),
                }
            } else {
                match ratio_at(i).and_then(|_| scales_at(i)) {
                    Err(e) => inputs.locate(i, &e),
                    Ok(_) => PyValueError::new_err(format!("point {i}: invalid input")),
                }
            };
            return Err((i, error));
        }
        if per_second {
            for (j, i) in (start..end).enumerate() {
                if let Ok(Some(sc)) = scales_at(i) {
                    let l = sc.per_second(PerTau(Complex64::new(re[j], im[j]))).0;
                    (re[j], im[j]) = (l.re, l.im);
                }
            }
        }
        batch::oscillatory_roots(re, im, st, ev, vector_stores)
            .map_err(|e| (start, PyValueError::new_err(e.to_string())))?;
        Ok(())
    };
    let Dest {
        ev,
        vectors,
        status: st,
        pages: _,
    } = dest;
    let result = pages.alongside(serial, || match vectors {
        Some(v) => parallel::for_chunks(ev, v, 6, st, serial, |start, ev, v, st| {
            chunk(start, ev, Some(v), st)
        }),
        None => {
            let mut unit = vec![(); n];
            parallel::for_chunks(ev, &mut unit, 1, st, serial, |start, ev, _, st| {
                chunk(start, ev, None, st)
            })
        }
    });
    result.map_err(|(_, e)| e)
}
