//! The array entry points: `eigenvalues`, `exact` (with `out=`), `derivatives` (Eq. 4 at every point) and
//! the output buffer pool's knob. Each reads its inputs with the GIL held, then broadcasts, converts and runs
//! the core with the GIL released, on a pool capped at `threads`.

use crate::convert::{output, read_inputs, views};
use crate::evaluate::{run_batch, run_batch_into, Batch, ExactMode};
use crate::form::Form;
use crate::inputs::Inputs;
use crate::out::{check_out_shapes, BorrowOut, BorrowedOut, OutArrays};
use crate::{parallel, pool};
use numpy::PyArrayDyn;
use phugoid_core::longitudinal::FullDerivatives;
use phugoid_core::{Complex64, Derivatives, Method};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

pub(crate) fn check_per_second(form: &Form, per_second: bool) -> PyResult<()> {
    if per_second && !form.has_scales() {
        return Err(PyValueError::new_err(
            "per_second=True needs the reference scales: give airspeed (m/s) and chord (m) with \
             the derivatives",
        ));
    }
    Ok(())
}

/// The array functions' common path: read the inputs (with the GIL), then broadcast, convert and run the
/// batch with the GIL released, on a pool capped at `threads`. Returns the broadcast shape and the results
/// (`None` when they went into `out`).
#[allow(clippy::too_many_arguments)]
fn detached_batch(
    py: Python<'_>,
    inputs: &Bound<'_, PyDict>,
    method: Method,
    mode: ExactMode,
    vectors: bool,
    per_second: bool,
    threads: Option<usize>,
    out: Option<OutArrays<'_>>,
) -> PyResult<(Vec<usize>, Option<Batch>)> {
    let pool = parallel::array_pool(threads).map_err(PyValueError::new_err)?;
    let (names, arrays) = read_inputs(inputs)?;
    let views = views(&arrays);
    let mut out = out.map(OutArrays::borrow).transpose()?;
    let mut slices = out.as_mut().map(BorrowedOut::slices).transpose()?;
    py.detach(move || -> PyResult<_> {
        let inputs = Inputs::new(names, views)?;
        let form = Form::of(&inputs)?;
        check_per_second(&form, per_second)?;
        let serial = threads == Some(1);
        let b = match slices.take() {
            Some((shapes, dest)) => {
                check_out_shapes(&shapes, &inputs.shape)?;
                parallel::install(&pool, || {
                    run_batch_into(&inputs, &form, method, mode, dest, per_second, serial)
                })?;
                None
            }
            None => Some(parallel::install(&pool, || {
                run_batch(&inputs, &form, method, mode, vectors, per_second, serial)
            })?),
        };
        Ok((inputs.shape, b))
    })
}

type Eigenvalues<'py> = (
    Bound<'py, PyArrayDyn<Complex64>>,
    Bound<'py, PyArrayDyn<u8>>,
);

/// The phugoid eigenvalue by `method` at every broadcast point, with a status code per point.
#[pyfunction]
#[pyo3(signature = (method, inputs, per_second=false, threads=None))]
pub(crate) fn eigenvalues<'py>(
    py: Python<'py>,
    method: &str,
    inputs: &Bound<'py, PyDict>,
    per_second: bool,
    threads: Option<usize>,
) -> PyResult<Eigenvalues<'py>> {
    let method: Method = method
        .parse()
        .map_err(|e: phugoid_core::approx::UnknownMethod| PyValueError::new_err(e.to_string()))?;
    let (shape, b) = detached_batch(
        py,
        inputs,
        method,
        ExactMode::Phugoid,
        false,
        per_second,
        threads,
        None,
    )?;
    let b = b.ok_or_else(|| PyValueError::new_err("internal: no results"))?;
    Ok((
        pool::array(py, b.ev, &shape)?,
        output(py, b.status, &shape)?,
    ))
}

type ExactArrays<'py> = (
    Bound<'py, PyArrayDyn<Complex64>>,
    Bound<'py, PyArrayDyn<Complex64>>,
    Bound<'py, PyArrayDyn<u8>>,
);

/// The exact eigenvalue and eigenvector of the phugoid (or short period) at every broadcast point; with
/// `out`, written into the caller's three arrays (which are returned).
#[pyfunction]
#[pyo3(name = "exact", signature = (inputs, mode="phugoid", per_second=false, threads=None, out=None))]
pub(crate) fn exact_arrays<'py>(
    py: Python<'py>,
    inputs: &Bound<'py, PyDict>,
    mode: &str,
    per_second: bool,
    threads: Option<usize>,
    out: Option<OutArrays<'py>>,
) -> PyResult<ExactArrays<'py>> {
    let which = match mode {
        "phugoid" => ExactMode::Phugoid,
        "short_period" => ExactMode::ShortPeriod,
        other => {
            return Err(PyValueError::new_err(format!(
                "mode = {other:?}: expected \"phugoid\" or \"short_period\""
            )))
        }
    };
    // With `out`, the caller's arrays hold the results and are returned as they are.
    let given = out
        .as_ref()
        .map(|o| (o.0.clone(), o.1.clone(), o.2.clone()));
    let (shape, b) = detached_batch(
        py,
        inputs,
        Method::Exact,
        which,
        true,
        per_second,
        threads,
        out,
    )?;
    if let Some(given) = given {
        return Ok(given);
    }
    let b = b.ok_or_else(|| PyValueError::new_err("internal: no results"))?;
    let mut vshape = shape.clone();
    vshape.push(6);
    Ok((
        pool::array(py, b.ev, &shape)?,
        pool::array(py, b.vectors.unwrap_or_default(), &vshape)?,
        output(py, b.status, &shape)?,
    ))
}

/// The output buffer pool ([`pool`]): with `limit`, set the bytes of freed outputs kept for reuse (0 frees
/// them and turns reuse off); returns `(limit, bytes held)`.
#[pyfunction]
#[pyo3(signature = (limit=None))]
pub(crate) fn buffer_pool(limit: Option<usize>) -> (usize, usize) {
    pool::configure(limit)
}

/// Eq. (4) and the full model's reduction at every broadcast point of dimensional inputs: an array of
/// shape `(..., 17)` holding the eight derivatives of [`Derivatives::NAMES`], the full model's terms of
/// [`FullDerivatives::EXTRA_NAMES`] (zero where no full-model coefficient is given) and `cd_over_cl`.
#[pyfunction]
#[pyo3(signature = (inputs, threads=None))]
pub(crate) fn derivatives<'py>(
    py: Python<'py>,
    inputs: &Bound<'py, PyDict>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let pool = parallel::array_pool(threads).map_err(PyValueError::new_err)?;
    let (names, arrays) = read_inputs(inputs)?;
    let views = views(&arrays);
    let (shape, out) = py.detach(move || -> PyResult<_> {
        let inputs = Inputs::new(names, views)?;
        let form = Form::of(&inputs)?;
        if matches!(form, Form::Derivatives(_)) {
            return Err(PyValueError::new_err(
                "derivatives() reduces dimensional inputs (Eq. 4); these already are derivatives",
            ));
        }
        const WIDTH: usize = Derivatives::NAMES.len() + FullDerivatives::EXTRA_NAMES.len() + 1;
        let n = inputs.len();
        let mut unit = vec![(); n];
        let mut out = vec![f64::NAN; WIDTH * n];
        let mut st = vec![0u8; n];
        let serial = threads == Some(1);
        parallel::install(&pool, || {
            parallel::for_chunks(
                &mut unit,
                &mut out,
                WIDTH,
                &mut st,
                serial,
                |start, _, out, _| {
                    for (j, row) in out.chunks_exact_mut(WIDTH).enumerate() {
                        let i = start + j;
                        let model = form.model(&inputs, i).map_err(|err| (i, err))?;
                        row[..8].copy_from_slice(&model.derivatives.to_array());
                        row[8..16].copy_from_slice(&model.extras);
                        row[16] = model.cd_over_cl.unwrap_or(f64::NAN);
                    }
                    Ok(())
                },
            )
        })
        .map_err(|(i, e)| inputs.locate(i, &e))?;
        let mut shape = inputs.shape;
        shape.push(WIDTH);
        Ok((shape, out))
    })?;
    output(py, out, &shape)
}
