//! `phugoid._phugoid`: the compiled part of the Python package `phugoid`.
//!
//! A thin shell over `phugoid-core`, as the CLI is: numpy arrays in, the core's per-point results out, in
//! parallel and without the GIL. What it does and nothing more:
//! - broadcast the named float64 arrays the Python layer passes (numpy's rules, any strides, empty allowed);
//! - for each point, hand the values to the core's own types ([`phugoid_core::CaseSpec`]), which validate them
//!   and reduce dimensional data by Eq. (4);
//! - call the core ([`phugoid_core::estimate`], [`phugoid_core::exact::solve`], [`phugoid_core::Analysis`]) in
//!   rayon chunks inside `py.detach`, optionally in a pool of `threads` threads;
//! - map the core's [`phugoid_core::InputError`] to `ValueError` naming the argument, its value and its index,
//!   and the core's "not applicable"/"not oscillatory" results to NaN plus a status code.
//!
//! Python-facing documentation (units, equation numbers) lives in `python/phugoid/__init__.py` and
//! `_phugoid.pyi`; these functions are private to the package.

mod analysis;
mod form;
mod inputs;
mod parallel;

use form::Form;
use inputs::Inputs;
use numpy::ndarray::{ArrayViewD, IxDyn};
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn};
use phugoid_core::approx::NotApplicable;
use phugoid_core::{exact, Analysis, Complex64, Error, InputError, Method, Model, PerTau, Roots};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Status codes of the array functions, one byte per point. `OSCILLATORY` is the only one with a finite
/// eigenvalue; every other code comes with NaN+NaNj.
pub mod status {
    /// A complex pair: the eigenvalue is given.
    pub const OSCILLATORY: u8 = 0;
    /// The pair is two real roots (no phugoid oscillation).
    pub const NOT_OSCILLATORY: u8 = 1;
    /// The method needs C_D/C_L (Eqs. 11, 38) and none was given.
    pub const NEEDS_CD_OVER_CL: u8 = 2;
    /// A denominator of the closed form vanishes (e.g. R_M,alpha - R_z,alpha R_M,q = 0).
    pub const SINGULAR: u8 = 3;
    /// R_g R_za < 0 in Eq. (33): no natural frequency (statically unstable).
    pub const NO_NATURAL_FREQUENCY: u8 = 4;
    /// The exact eigen-solver did not converge or gave no eigenvector.
    pub const SOLVER_FAILED: u8 = 5;
    /// Names, indexed by code.
    pub const NAMES: [&str; 6] = [
        "oscillatory",
        "not_oscillatory",
        "needs_cd_over_cl",
        "singular",
        "no_natural_frequency",
        "solver_failed",
    ];
}

const NAN: Complex64 = Complex64::new(f64::NAN, f64::NAN);

fn not_applicable_status(why: &NotApplicable) -> u8 {
    match why {
        NotApplicable::NeedsDragToLift => status::NEEDS_CD_OVER_CL,
        NotApplicable::Singular(_) => status::SINGULAR,
        NotApplicable::NoNaturalFrequency => status::NO_NATURAL_FREQUENCY,
    }
}

/// The upper-half-plane eigenvalue of `roots`, or NaN and the status saying why not.
fn oscillatory(roots: &Roots) -> (Complex64, u8) {
    match roots.oscillatory() {
        Some(l) => (l.0, status::OSCILLATORY),
        None => (NAN, status::NOT_OSCILLATORY),
    }
}

/// Which exact mode `exact()` returns.
#[derive(Clone, Copy)]
enum ExactMode {
    Phugoid,
    ShortPeriod,
}

/// The exact solution at one point: the mode's eigenvalue and eigenvector, or NaN and why not. An input the
/// core rejects is an error; a solver failure is a status.
fn exact_point(
    model: &Model,
    which: ExactMode,
) -> Result<(Complex64, Option<[Complex64; 6]>, u8), InputError> {
    match exact::solve(&model.derivatives) {
        Ok(sol) => {
            let m = match which {
                ExactMode::Phugoid => sol.phugoid,
                ExactMode::ShortPeriod => sol.short_period,
            };
            let (ev, st) = oscillatory(&m.roots);
            if st != status::OSCILLATORY {
                return Ok((NAN, None, st));
            }
            match m.eigenvector {
                Some(v) => Ok((ev, Some([v[0], v[1], v[2], v[3], v[4], v[5]]), st)),
                None => Ok((NAN, None, status::SOLVER_FAILED)),
            }
        }
        Err(Error::Input(e)) => Err(e),
        Err(Error::NoConvergence { .. }) => Ok((NAN, None, status::SOLVER_FAILED)),
    }
}

/// The phugoid eigenvalue by `method` at one point, or NaN and why not.
fn phugoid_point(method: Method, model: &Model) -> Result<(Complex64, u8), InputError> {
    if method == Method::Exact {
        return exact_point(model, ExactMode::Phugoid).map(|(ev, _, st)| (ev, st));
    }
    Ok(match phugoid_core::estimate(method, model) {
        Ok(sol) => oscillatory(&sol.roots),
        Err(why) => (NAN, not_applicable_status(&why)),
    })
}

/// `lambda` per unit tau in 1/s through the point's reference scales (Eq. 3), when asked.
fn convert(lambda: Complex64, model: &Model, per_second: bool) -> Complex64 {
    match (per_second, model.scales) {
        (true, Some(s)) if lambda.re.is_finite() => s.per_second(PerTau(lambda)).0,
        _ => lambda,
    }
}

/// The dict of arrays from Python, as names and borrowed float64 arrays.
fn read_inputs<'py>(
    inputs: &Bound<'py, PyDict>,
) -> PyResult<(Vec<String>, Vec<PyReadonlyArrayDyn<'py, f64>>)> {
    let mut names = Vec::with_capacity(inputs.len());
    let mut arrays = Vec::with_capacity(inputs.len());
    for (k, v) in inputs.iter() {
        let name: String = k.extract()?;
        let arr: PyReadonlyArrayDyn<'py, f64> = v.extract().map_err(|_| {
            PyValueError::new_err(format!(
                "{name}: expected a float64 numpy array (the phugoid package converts arguments \
                 before calling _phugoid)"
            ))
        })?;
        names.push(name);
        arrays.push(arr);
    }
    Ok((names, arrays))
}

fn views<'a>(arrays: &'a [PyReadonlyArrayDyn<'_, f64>]) -> Vec<ArrayViewD<'a, f64>> {
    arrays.iter().map(|a| a.as_array()).collect()
}

fn check_per_second(form: &Form, per_second: bool) -> PyResult<()> {
    if per_second && !form.has_scales() {
        return Err(PyValueError::new_err(
            "per_second=True needs the reference scales: give airspeed (m/s) and chord (m) with \
             the derivatives",
        ));
    }
    Ok(())
}

fn output<'py, T: numpy::Element>(
    py: Python<'py>,
    v: Vec<T>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyArrayDyn<T>>> {
    PyArray1::from_vec(py, v).reshape(IxDyn(shape))
}

type Eigenvalues<'py> = (
    Bound<'py, PyArrayDyn<Complex64>>,
    Bound<'py, PyArrayDyn<u8>>,
);

/// The phugoid eigenvalue by `method` at every broadcast point, with a status code per point.
#[pyfunction]
#[pyo3(signature = (method, inputs, per_second=false, threads=None))]
fn eigenvalues<'py>(
    py: Python<'py>,
    method: &str,
    inputs: &Bound<'py, PyDict>,
    per_second: bool,
    threads: Option<usize>,
) -> PyResult<Eigenvalues<'py>> {
    let method: Method = method
        .parse()
        .map_err(|e: phugoid_core::approx::UnknownMethod| PyValueError::new_err(e.to_string()))?;
    let pool = parallel::pool(threads).map_err(PyValueError::new_err)?;
    let (names, arrays) = read_inputs(inputs)?;
    let views = views(&arrays);
    let (shape, ev, st) = py.detach(move || -> PyResult<_> {
        let inputs = Inputs::new(names, views)?;
        let form = Form::of(&inputs)?;
        check_per_second(&form, per_second)?;
        let n = inputs.len();
        let mut ev = vec![NAN; n];
        let mut st = vec![0u8; n];
        let mut unit = vec![(); n];
        let serial = threads == Some(1);
        parallel::install(&pool, || {
            parallel::for_chunks(
                &mut ev,
                &mut unit,
                1,
                &mut st,
                serial,
                |start, ev, _, st| {
                    for (j, (e, s)) in ev.iter_mut().zip(st.iter_mut()).enumerate() {
                        let i = start + j;
                        let model = form.model(&inputs, i).map_err(|err| (i, err))?;
                        let (l, code) = phugoid_point(method, &model).map_err(|err| (i, err))?;
                        *e = convert(l, &model, per_second);
                        *s = code;
                    }
                    Ok(())
                },
            )
        })
        .map_err(|(i, e)| inputs.locate(i, &e))?;
        Ok((inputs.shape, ev, st))
    })?;
    Ok((output(py, ev, &shape)?, output(py, st, &shape)?))
}

type ExactArrays<'py> = (
    Bound<'py, PyArrayDyn<Complex64>>,
    Bound<'py, PyArrayDyn<Complex64>>,
    Bound<'py, PyArrayDyn<u8>>,
);

/// The exact eigenvalue and eigenvector of the phugoid (or short period) at every broadcast point.
#[pyfunction]
#[pyo3(name = "exact", signature = (inputs, mode="phugoid", per_second=false, threads=None))]
fn exact_arrays<'py>(
    py: Python<'py>,
    inputs: &Bound<'py, PyDict>,
    mode: &str,
    per_second: bool,
    threads: Option<usize>,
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
    let pool = parallel::pool(threads).map_err(PyValueError::new_err)?;
    let (names, arrays) = read_inputs(inputs)?;
    let views = views(&arrays);
    let (shape, ev, vec, st) = py.detach(move || -> PyResult<_> {
        let inputs = Inputs::new(names, views)?;
        let form = Form::of(&inputs)?;
        check_per_second(&form, per_second)?;
        let n = inputs.len();
        let mut ev = vec![NAN; n];
        let mut vec = vec![NAN; 6 * n];
        let mut st = vec![0u8; n];
        let serial = threads == Some(1);
        parallel::install(&pool, || {
            parallel::for_chunks(
                &mut ev,
                &mut vec,
                6,
                &mut st,
                serial,
                |start, ev, vec, st| {
                    for (j, ((e, v), s)) in ev
                        .iter_mut()
                        .zip(vec.chunks_exact_mut(6))
                        .zip(st.iter_mut())
                        .enumerate()
                    {
                        let i = start + j;
                        let model = form.model(&inputs, i).map_err(|err| (i, err))?;
                        let (l, vector, code) =
                            exact_point(&model, which).map_err(|err| (i, err))?;
                        *e = convert(l, &model, per_second);
                        if let Some(x) = vector {
                            v.copy_from_slice(&x);
                        }
                        *s = code;
                    }
                    Ok(())
                },
            )
        })
        .map_err(|(i, e)| inputs.locate(i, &e))?;
        Ok((inputs.shape, ev, vec, st))
    })?;
    let mut vshape = shape.clone();
    vshape.push(6);
    Ok((
        output(py, ev, &shape)?,
        output(py, vec, &vshape)?,
        output(py, st, &shape)?,
    ))
}

/// Eq. (4) at every broadcast point of dimensional inputs: an array of shape `(..., 9)` holding
/// `rx, rz, rm, rg, rx_alpha, rz_alpha, rm_alpha, rm_q, cd_over_cl`.
#[pyfunction]
#[pyo3(signature = (inputs, threads=None))]
fn derivatives<'py>(
    py: Python<'py>,
    inputs: &Bound<'py, PyDict>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let pool = parallel::pool(threads).map_err(PyValueError::new_err)?;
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
        let n = inputs.len();
        let mut unit = vec![(); n];
        let mut out = vec![f64::NAN; 9 * n];
        let mut st = vec![0u8; n];
        let serial = threads == Some(1);
        parallel::install(&pool, || {
            parallel::for_chunks(
                &mut unit,
                &mut out,
                9,
                &mut st,
                serial,
                |start, _, out, _| {
                    for (j, row) in out.chunks_exact_mut(9).enumerate() {
                        let i = start + j;
                        let model = form.model(&inputs, i).map_err(|err| (i, err))?;
                        row[..8].copy_from_slice(&model.derivatives.to_array());
                        row[8] = model.cd_over_cl.unwrap_or(f64::NAN);
                    }
                    Ok(())
                },
            )
        })
        .map_err(|(i, e)| inputs.locate(i, &e))?;
        let mut shape = inputs.shape;
        shape.push(9);
        Ok((shape, out))
    })?;
    output(py, out, &shape)
}

/// Everything about one airplane (scalar inputs): the core's `Analysis` as a dict.
#[pyfunction]
fn analyze<'py>(py: Python<'py>, inputs: &Bound<'py, PyDict>) -> PyResult<Bound<'py, PyDict>> {
    let (names, arrays) = read_inputs(inputs)?;
    if let Some((n, a)) = names
        .iter()
        .zip(&arrays)
        .find(|(_, a)| a.as_array().len() != 1)
    {
        return Err(PyValueError::new_err(format!(
            "{n}: expected one number, got an array of shape {}",
            inputs::shape_str(a.as_array().shape())
        )));
    }
    let inputs = Inputs::new(names, views(&arrays))?;
    let form = Form::of(&inputs)?;
    let model = form.model(&inputs, 0).map_err(|e| inputs.locate(0, &e))?;
    let analysis = Analysis::new(&model).map_err(|e| match e {
        Error::Input(e) => inputs.locate(0, &e),
        other => PyValueError::new_err(other.to_string()),
    })?;
    analysis::to_dict(py, &analysis)
}

/// The model of one airplane (scalar inputs), validated: `{"derivatives": {...}, "cd_over_cl", "scales"}`.
#[pyfunction]
fn model<'py>(py: Python<'py>, inputs: &Bound<'py, PyDict>) -> PyResult<Bound<'py, PyDict>> {
    let (names, arrays) = read_inputs(inputs)?;
    let inputs = Inputs::new(names, views(&arrays))?;
    if inputs.len() != 1 {
        return Err(PyValueError::new_err(format!(
            "expected one airplane, got arrays broadcasting to shape {}",
            inputs::shape_str(&inputs.shape)
        )));
    }
    let form = Form::of(&inputs)?;
    let model = form.model(&inputs, 0).map_err(|e| inputs.locate(0, &e))?;
    analysis::model_dict(py, &model)
}

/// The inputs of a built-in example as keyword arguments: `"paper"` (the paper's printed derivatives with
/// C_D/C_L = 0.050/0.393, V0 and cbar) or `"mechanics_of_flight"` (the dimensional airplane behind them).
#[pyfunction]
fn example<'py>(py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    match name {
        "paper" => {
            let m = Model::paper();
            for (k, v) in phugoid_core::Derivatives::NAMES
                .into_iter()
                .zip(m.derivatives.to_array())
            {
                d.set_item(k, v)?;
            }
            d.set_item("cd_over_cl", m.cd_over_cl)?;
            if let Some(s) = m.scales {
                d.set_item("airspeed", s.airspeed.0)?;
                d.set_item("chord", s.chord.0)?;
            }
        }
        "mechanics_of_flight" => {
            let c = phugoid_core::Case::mechanics_of_flight();
            let a = &c.aero;
            let items = [
                ("mass", c.airplane.mass.0),
                ("wing_area", c.airplane.wing_area.0),
                ("chord", c.airplane.chord.0),
                ("iyy", c.airplane.iyy.0),
                ("airspeed", c.condition.airspeed.0),
                ("density", c.condition.density.0),
                ("gravity", c.condition.gravity.0),
                ("cl", a.cl),
                ("cd", a.cd),
                ("cl_alpha", a.cl_alpha),
                ("cd_alpha", a.cd_alpha),
                ("cm_alpha", a.cm_alpha),
                ("cm_q", a.cm_q),
            ];
            for (k, v) in items {
                d.set_item(k, v)?;
            }
        }
        other => {
            return Err(PyValueError::new_err(format!(
                "example = {other:?}: expected \"paper\" or \"mechanics_of_flight\""
            )))
        }
    }
    Ok(d)
}

/// The compiled module.
#[pymodule]
fn _phugoid(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(eigenvalues, m)?)?;
    m.add_function(wrap_pyfunction!(exact_arrays, m)?)?;
    m.add_function(wrap_pyfunction!(derivatives, m)?)?;
    m.add_function(wrap_pyfunction!(analyze, m)?)?;
    m.add_function(wrap_pyfunction!(model, m)?)?;
    m.add_function(wrap_pyfunction!(example, m)?)?;
    m.add(
        "METHODS",
        Method::ALL.iter().map(|m| m.name()).collect::<Vec<_>>(),
    )?;
    m.add(
        "EQUATIONS",
        Method::ALL
            .iter()
            .map(|m| (m.name(), m.equations()))
            .collect::<Vec<_>>(),
    )?;
    m.add("STATUS_NAMES", status::NAMES.to_vec())?;
    m.add(
        "DERIVATIVE_NAMES",
        phugoid_core::Derivatives::NAMES.to_vec(),
    )?;
    m.add("DIMENSIONAL_NAMES", form::DIMENSIONAL_NAMES[..23].to_vec())?;
    m.add("CHUNK", parallel::CHUNK)?;
    Ok(())
}
