//! `phugoid._phugoid`: the compiled part of the Python package `phugoid`.
//!
//! A thin shell over `phugoid-core`, as the CLI is: numpy arrays in, the core's per-point results out, in
//! parallel and without the GIL. What it does and nothing more:
//! - broadcast the named float64 arrays the Python layer passes (numpy's rules, any strides, empty allowed);
//! - for each point, hand the values to the core's own types ([`phugoid_core::CaseSpec`]), which validate them
//!   and reduce dimensional data by Eq. (4);
//! - call the core's structure-of-arrays entry point ([`phugoid_core::batch`]: the structured exact solver
//!   with its generic fallback, every approximation) inside `py.detach`, optionally in a pool of `threads`
//!   threads, and [`phugoid_core::Analysis`] for one airplane;
//! - map the core's [`phugoid_core::InputError`] to `ValueError` naming the argument, its value and its index,
//!   and the core's "not applicable"/"not oscillatory" statuses to NaN plus the status code.
//!
//! The files: [`convert`] (numpy in and out), [`inputs`] (broadcasting), [`form`] (which inputs make a case,
//! by the core's key list), [`evaluate`] (one batch call, chunk by chunk), [`out`] (the caller's `out=`
//! arrays), [`arrays`] (the array entry points), [`scalar`] (one airplane), [`sensitivity`] (exact sensitivities over arrays), [`response`] (its time response), [`sweep`], [`analysis`] (core
//! results as Python data), [`parallel`], [`pool`] and [`scratch`] (threads, output buffers, a chunk's
//! roots buffers); this file registers them.
//!
//! Python-facing documentation (units, equation numbers) lives in `python/phugoid/__init__.py` and
//! `_phugoid.pyi`; these functions are private to the package.

mod analysis;
mod arrays;
mod convert;
mod evaluate;
mod form;
mod handling;
mod huge_pages;
mod inputs;
mod out;
mod parallel;
mod pool;
mod populate;
mod report;
mod response;
mod scalar;
mod scratch;
mod sensitivity;
mod sweep;

pub(crate) use convert::{output, read_inputs};

use phugoid_core::{Method, Status};
use pyo3::prelude::*;

/// The compiled module.
#[pymodule]
fn _phugoid(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(arrays::eigenvalues, m)?)?;
    m.add_function(wrap_pyfunction!(arrays::exact_arrays, m)?)?;
    m.add_function(wrap_pyfunction!(arrays::buffer_pool, m)?)?;
    m.add_function(wrap_pyfunction!(arrays::derivatives, m)?)?;
    m.add_function(wrap_pyfunction!(scalar::analyze, m)?)?;
    m.add_function(wrap_pyfunction!(scalar::model, m)?)?;
    m.add_function(wrap_pyfunction!(scalar::read_case, m)?)?;
    m.add_function(wrap_pyfunction!(scalar::load_case, m)?)?;
    m.add_function(wrap_pyfunction!(scalar::example, m)?)?;
    m.add_function(wrap_pyfunction!(response::response, m)?)?;
    m.add_function(wrap_pyfunction!(report::report_html, m)?)?;
    m.add_function(wrap_pyfunction!(scalar::aircraft_list, m)?)?;
    m.add_function(wrap_pyfunction!(scalar::closest_name, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::run, m)?)?;
    m.add_function(wrap_pyfunction!(handling::levels, m)?)?;
    m.add_function(wrap_pyfunction!(sensitivity::sensitivities, m)?)?;
    m.add_function(wrap_pyfunction!(handling::case_criteria, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_parameters, m)?)?;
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
    m.add(
        "STATUS_NAMES",
        Status::ALL.iter().map(|s| s.name()).collect::<Vec<_>>(),
    )?;
    m.add("DERIVATIVE_NAMES", form::derivative_names())?;
    m.add("DIMENSIONAL_NAMES", form::dimensional_names())?;
    m.add("CONTROL_NAMES", form::control_names())?;
    m.add("EXTRA_NAMES", form::extra_names())?;
    m.add("DIMENSIONAL_DERIVATIVE_NAMES", form::textbook_names())?;
    m.add("CASE_KEYS", form::case_keys())?;
    m.add(
        "SENSITIVITY_NAMES",
        phugoid_core::sensitivity::gradient_names().to_vec(),
    )?;
    m.add("SENSITIVITY_METHODS", sensitivity::methods())?;
    m.add("CHUNK", parallel::CHUNK)?;
    Ok(())
}
