//! `sensitivities`: the exact `d lambda / d R` of one mode at every broadcast point, or what a closed form
//! predicts for the phugoid, by the core's batch ([`phugoid_core::batch::exact_sensitivities`],
//! [`phugoid_core::batch::approx_sensitivities`], parallel over chunks); this file reads the arrays, lays
//! them out as the core's columns, hands over the output buffers, converts to 1/s where asked (the core's
//! [`ReferenceScales::per_second`]) and names the first invalid point.

use crate::arrays::check_per_second;
use crate::convert::{output, read_inputs, views};
use crate::form::Form;
use crate::inputs::Inputs;
use crate::{huge_pages, parallel, pool};
use numpy::PyArrayDyn;
use phugoid_core::batch::{self, BatchOptions, ModeOutput, SensitivityOutput};
use phugoid_core::sensitivity::{self, GRADIENT_LEN};
use phugoid_core::units::{Meters, MetersPerSecond};
use phugoid_core::{Complex64, Method, PerTau, ReferenceScales, Status};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

type Gradients<'py> = (
    Bound<'py, PyArrayDyn<Complex64>>,
    Bound<'py, PyArrayDyn<u8>>,
);

/// The methods with sensitivities: `exact` and the core's closed forms.
pub(crate) fn methods() -> Vec<&'static str> {
    std::iter::once(Method::Exact)
        .chain(sensitivity::approx::METHODS)
        .map(Method::name)
        .collect()
}

/// `d lambda / d R` of the phugoid (or short period) by `method` at every broadcast point, shape
/// `(..., 16)`, per unit tau or in 1/s, and the status per point.
#[pyfunction]
#[pyo3(signature = (inputs, method="exact", mode="phugoid", per_second=false, threads=None))]
pub(crate) fn sensitivities<'py>(
    py: Python<'py>,
    inputs: &Bound<'py, PyDict>,
    method: &str,
    mode: &str,
    per_second: bool,
    threads: Option<usize>,
) -> PyResult<Gradients<'py>> {
    let method = match method.parse::<Method>() {
        Ok(m) if methods().contains(&m.name()) => m,
        _ => {
            return Err(PyValueError::new_err(format!(
                "method = {method:?}: expected one of {}",
                methods().join(", ")
            )))
        }
    };
    let phugoid = match mode {
        "phugoid" => true,
        "short_period" => false,
        other => {
            return Err(PyValueError::new_err(format!(
                "mode = {other:?}: expected \"phugoid\" or \"short_period\""
            )))
        }
    };
    if method != Method::Exact && !phugoid {
        return Err(PyValueError::new_err(format!(
            "mode = \"short_period\" with method = {:?}: the closed forms approximate the phugoid only",
            method.name()
        )));
    }
    let pool = parallel::array_pool(threads).map_err(PyValueError::new_err)?;
    let (names, arrays) = read_inputs(inputs)?;
    let views = views(&arrays);
    let (shape, gradient, status) = py.detach(move || -> PyResult<_> {
        let inputs = Inputs::new(names, views)?;
        let form = Form::of(&inputs)?;
        check_per_second(&form, per_second)?;
        let serial = threads == Some(1);
        let soa = form
            .soa(&inputs, serial)
            .map_err(|(i, e)| inputs.locate(i, &e))?;
        let cols = soa
            .columns()
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        let n = inputs.len();
        let (mut gradient, _) = pool::take(GRADIENT_LEN * n, huge_pages::advise);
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
        let ph = SensitivityOutput {
            mode: ModeOutput {
                re: &mut re,
                im: &mut im,
                status: &mut st,
                vector: None,
            },
            gradient: pg,
        };
        parallel::install(&pool, || match method {
            Method::Exact => batch::exact_sensitivities(&cols, ph, sp, &options),
            m => batch::approx_sensitivities(m, &cols, soa.cd_over_cl(), ph, &options),
        })
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
        let status = if phugoid { st } else { sst };
        // The first invalid point, with its argument, value and index: a point the core marked invalid,
        // C_D/C_L not finite, reference scales not positive (where they are used).
        let ratio_at = |i: usize| match soa.cd_over_cl().filter(|_| method != Method::Exact) {
            Some(r) => phugoid_core::error::finite("derivatives.cd_over_cl", r[i]).map(|_| ()),
            None => Ok(()),
        };
        let scales_at = |i: usize| {
            soa.scales()
                .filter(|_| per_second)
                .map(|(v, c)| ReferenceScales::new(MetersPerSecond(v[i]), Meters(c[i])))
                .transpose()
        };
        if let Some(i) = (0..n).find(|&i| {
            status[i] == Status::InvalidInput.code()
                || ratio_at(i).is_err()
                || scales_at(i).is_err()
        }) {
            return Err(
                match form
                    .model(&inputs, i)
                    .and_then(|_| ratio_at(i))
                    .and_then(|_| scales_at(i))
                {
                    Err(e) => inputs.locate(i, &e),
                    Ok(_) => PyValueError::new_err(format!("point {i}: invalid input")),
                },
            );
        }
        if per_second {
            // d (lambda 2 V0 / cbar) / d R: the scales do not depend on the derivatives.
            for (i, g) in gradient.chunks_exact_mut(GRADIENT_LEN).enumerate() {
                if let Ok(Some(sc)) = scales_at(i) {
                    for z in g {
                        *z = sc.per_second(PerTau(*z)).0;
                    }
                }
            }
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
