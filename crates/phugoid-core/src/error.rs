//! Error types of the core.
//!
//! Every variant names the field (with the same dotted name as the CLI's case files, e.g.
//! `condition.airspeed`), the offending value and what was expected, so a shell can print it as is.

use thiserror::Error;

/// An input outside its domain.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{field} = {value}: expected {expected}")]
pub struct InputError {
    /// Dotted name of the input, as in case files (`aircraft.mass`, `derivatives.rm_q`).
    pub field: String,
    /// The value given.
    pub value: f64,
    /// What the value should have been.
    pub expected: &'static str,
}

/// Any failure of the core.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// An input outside its domain.
    #[error(transparent)]
    Input(#[from] InputError),
    /// The eigen-solver did not converge (only for pathological, though finite, matrices).
    #[error("eigen-solver did not converge for {what}")]
    NoConvergence {
        /// What was being solved.
        what: &'static str,
    },
    /// A computation that does not cover this kind of case.
    #[error("{what} not computed: {why}")]
    NotCovered {
        /// What was asked.
        what: &'static str,
        /// Why this case is outside it.
        why: &'static str,
    },
}

impl InputError {
    /// An error for `field` holding `value`, expected to be `expected`.
    pub fn new(field: impl Into<String>, value: f64, expected: &'static str) -> Self {
        Self {
            field: field.into(),
            value,
            expected,
        }
    }
}

/// The error of a rejected value, out of line: the checks below run for every point of a sweep and
/// every row of a batch, and inlined into their callers they keep only the test on the path taken.
#[cold]
#[inline(never)]
fn rejected(field: &str, value: f64, expected: &'static str) -> InputError {
    InputError::new(field, value, expected)
}

/// `value` must be finite.
#[inline]
pub fn finite(field: &str, value: f64) -> Result<f64, InputError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(rejected(field, value, "a finite number"))
    }
}

/// `value` must be finite and strictly positive.
#[inline]
pub fn positive(field: &str, value: f64) -> Result<f64, InputError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(rejected(field, value, "a finite number > 0"))
    }
}

/// `value` must be finite and not negative.
#[inline]
pub fn non_negative(field: &str, value: f64) -> Result<f64, InputError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(rejected(field, value, "a finite number >= 0"))
    }
}
