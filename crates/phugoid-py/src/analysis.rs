//! A core [`Analysis`] as plain Python data (dicts, lists, complex, float, None), which the pure-Python
//! result classes wrap. Values are copied from the core's results; none is computed here.

use phugoid_core::approx::phillips;
use phugoid_core::damping::natural_frequency_per_second;
use phugoid_core::{
    AmplitudeTime, Analysis, Complex64, DampingSplit, Derivatives, ModeCharacteristics,
    ModeSolution, Model, ReferenceScales,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;

fn amplitude_time<T: Copy>(t: Option<AmplitudeTime<T>>) -> (Option<T>, Option<T>) {
    match t {
        Some(AmplitudeTime::Half(t)) => (Some(t), None),
        Some(AmplitudeTime::Double(t)) => (None, Some(t)),
        None => (None, None),
    }
}

/// A mode: its roots per unit tau, what they mean, and the same in seconds when the scales are known.
fn mode<'py>(
    py: Python<'py>,
    m: &ModeSolution,
    scales: Option<&ReferenceScales>,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let r = &m.roots;
    d.set_item("oscillatory", r.is_oscillatory())?;
    d.set_item("divergent", r.is_divergent())?;
    d.set_item("eigenvalue", r.dominant())?;
    d.set_item("roots", r.both().to_vec())?;
    d.set_item(
        "eigenvector",
        m.eigenvector
            .map(|v| v.iter().copied().collect::<Vec<Complex64>>()),
    )?;
    d.set_item("undamped_frequency", r.undamped_frequency())?;
    d.set_item("damped_frequency", r.damped_frequency())?;
    d.set_item("damping_ratio", r.damping_ratio())?;
    let (half, double) = amplitude_time(r.amplitude_time());
    d.set_item("time_to_half", half)?;
    d.set_item("time_to_double", double)?;
    if let Some(s) = scales {
        let c = ModeCharacteristics::new(r, s);
        d.set_item("eigenvalue_per_s", c.eigenvalue.0)?;
        d.set_item("period_s", c.period.map(|p| p.0))?;
        d.set_item("damped_frequency_per_s", c.damped_frequency.0)?;
        d.set_item("undamped_frequency_per_s", c.undamped_frequency.0)?;
        let (half, double) = amplitude_time(c.amplitude_time);
        d.set_item("time_to_half_s", half.map(|t| t.0))?;
        d.set_item("time_to_double_s", double.map(|t| t.0))?;
    }
    Ok(d)
}

fn split<'py>(py: Python<'py>, s: [f64; 4]) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (k, v) in ["drag", "pitch", "phase", "total"].into_iter().zip(s) {
        d.set_item(k, v)?;
    }
    Ok(d)
}

/// A model as a dict: `derivatives` (the eight), `cd_over_cl` (or None), `scales` (`airspeed`, `chord`, or
/// None).
pub fn model_dict<'py>(py: Python<'py>, model: &Model) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    let dv = PyDict::new(py);
    for (k, v) in Derivatives::NAMES
        .into_iter()
        .zip(model.derivatives.to_array())
    {
        dv.set_item(k, v)?;
    }
    out.set_item("derivatives", dv)?;
    out.set_item("cd_over_cl", model.cd_over_cl)?;
    out.set_item(
        "scales",
        match &model.scales {
            Some(s) => {
                let d = PyDict::new(py);
                d.set_item("airspeed", s.airspeed.0)?;
                d.set_item("chord", s.chord.0)?;
                Some(d)
            }
            None => None,
        },
    )?;
    Ok(out)
}

/// Everything of one analysis as a dict (see `_phugoid.pyi` for the keys).
pub fn to_dict<'py>(py: Python<'py>, a: &Analysis) -> PyResult<Bound<'py, PyDict>> {
    let model = &a.model;
    let out = model_dict(py, model)?;
    let scales = model.scales.as_ref();

    let exact = PyDict::new(py);
    exact.set_item("eigenvalues", a.exact.eigenvalues.to_vec())?;
    exact.set_item("phugoid", mode(py, &a.exact.phugoid, scales)?)?;
    exact.set_item("short_period", mode(py, &a.exact.short_period, scales)?)?;
    out.set_item("exact", exact)?;

    let approx = PyDict::new(py);
    for ap in &a.approximations {
        match &ap.result {
            Ok(m) => approx.set_item(ap.method.name(), mode(py, m, scales)?)?,
            Err(why) => approx.set_item(ap.method.name(), why.to_string())?,
        }
    }
    out.set_item("approximations", approx)?;

    match &a.ratios {
        Ok(r) => {
            let d = PyDict::new(py);
            d.set_item("stability", r.stability)?;
            d.set_item("pitch_damping", r.pitch_damping)?;
            d.set_item("phase_divergence", r.phase_divergence)?;
            out.set_item("ratios", d)?;
        }
        Err(why) => out.set_item("ratios", why.to_string())?,
    }
    let d = &model.derivatives;
    out.set_item(
        "natural_frequency",
        phillips::natural_frequency(d)
            .map_err(|e| e.to_string())
            .ok(),
    )?;
    out.set_item(
        "natural_frequency_per_s",
        scales.and_then(|s| natural_frequency_per_second(d, s).ok().map(|w| w.0)),
    )?;
    match &a.damping {
        Ok(s) => {
            let DampingSplit { drag, pitch, phase } = *s;
            out.set_item("damping", split(py, [drag, pitch, phase, s.total()])?)?;
        }
        Err(why) => out.set_item("damping", why.to_string())?,
    }
    out.set_item(
        "damping_form",
        if model.cd_over_cl.is_some() {
            "Eq. (38)"
        } else {
            "Eq. (34)"
        },
    )?;
    out.set_item(
        "damping_per_s",
        match a.damping_per_second() {
            Some(s) => Some(split(py, [s.drag.0, s.pitch.0, s.phase.0, s.total().0])?),
            None => None,
        },
    )?;
    Ok(out)
}
