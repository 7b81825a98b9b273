//! `sensitivities`: the exact `d lambda / d R` of one mode at every broadcast point, by the core's batch
//! ([`phugoid_core::batch::exact_sensitivities`], parallel over chunks); this file reads the arrays, lays
//! them out as the core's columns, hands over the output buffers and names the first invalid point.

use crate::convert::{output, read_inputs, views};
use crate::form::Form;
use crate::inputs::Inputs;
use crate::{huge_pages, parallel, pool};
use numpy::PyArrayDyn;
use phugoid_core::batch::{self, BatchOptions, ModeOutput, SensitivityOutput};
use phugoid_core::sensitivity::GRADIENT_LEN;
use phugoid_core::{Complex64, Status};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

type Gradients<'py> = (
    Bound<'py, PyArrayDyn<Complex64>>,
    Bound<'py, PyArrayDyn<u8>>,
);

/// `d lambda / d R` of the phugoid (or short period) at every broadcast point, shape `(..., 16)`, and the
/// status per point.
#[pyfunction]
#[pyo3(signature = (inputs, mode="phugoid", threads=None))]
pub(crate) fn sensitivities<'py>(
    py: Python<'py>,
    inputs: &Bound<'py, PyDict>,
    mode: &str,
    threads: Option<usize>,
) -> PyResult<Gradients<'py>> {
    let phugoid = match mode {
        "phugoid" => true,
        "short_period" => false,
        other => {
            return Err(PyValueError::new_err(format!(
                "mode = {other:?}: expected \"phugoid\" or \"short_period\""
            )))
        }
    };
    let pool = parallel::array_pool(threads).map_err(PyValueError::new_err)?;
    let (names, arrays) = read_inputs(inputs)?;
    let views = views(&arrays);
    let (shape, gradient, status) = py.detach(move || -> PyResult<_> {
        let inputs = Inputs::new(names, views)?;
        let form = Form::of(&inputs)?;
        let serial = threads == Some(1);
        let soa = form
            .soa(&inputs, serial)
            .map_err(|(i, e)| inputs.locate(i, &e))?;
        let cols = soa
            .columns()
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        let n = inputs.len();
        let mut gradient = pool::take(GRADIENT_LEN * n, huge_pages::advise);
        // The phugoid's roots are always solved for (the short period's are found with them); the short
        // period's only when its gradient is asked for.
        let (mut re, mut im, mut st) = (vec![0.0; n], vec![0.0; n], vec![0u8; n]);
        let (mut sre, mut sim, mut sst) = if phugoid {
            (Vec::new(), Vec::new(), Vec::new())
        } else {
            (vec![0.0; n], vec![0.0; n], vec![0u8; n])
        };
        let options = BatchOptions {
            threads: serial.then_some(1),
            chunk_size: parallel::CHUNK,
            ..BatchOptions::default()
        };
        let (pg, sp) = if phugoid {
            (Some(&mut gradient[..]), None)
        } else {
            (
                None,
                Some(SensitivityOutput {
                    mode: ModeOutput {
                        re: &mut sre,
                        im: &mut sim,
                        status: &mut sst,
                        vector: None,
                    },
                    gradient: Some(&mut gradient[..]),
                }),
            )
        };
        parallel::install(&pool, || {
            batch::exact_sensitivities(
                &cols,
                SensitivityOutput {
                    mode: ModeOutput {
                        re: &mut re,
                        im: &mut im,
                        status: &mut st,
                        vector: None,
                    },
                    gradient: pg,
                },
                sp,
                &options,
            )
        })
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
        let status = if phugoid { st } else { sst };
        if let Some(i) = status
            .iter()
            .position(|&s| s == Status::InvalidInput.code())
        {
            return Err(match form.model(&inputs, i) {
                Err(e) => inputs.locate(i, &e),
                Ok(_) => PyValueError::new_err(format!("point {i}: invalid input")),
            });
        }
        Ok((inputs.shape, gradient, status))
    })?;
    let mut gshape = shape.clone();
    gshape.push(GRADIENT_LEN);
    Ok((
        pool::array(py, gradient, &gshape)?,
        output(py, status, &shape)?,
    ))
}
