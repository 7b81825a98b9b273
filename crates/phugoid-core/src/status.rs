//! What a result at one point is: the one status vocabulary of the batch columns, the sweep tables, the
//! CLI's CSV/JSON and the Python package.

use crate::error::Error;
use crate::mode::Roots;
use std::str::FromStr;

crate::coded::coded_enum! {
    /// The status of one mode (or one method) at one point. The code (`status as u8`) is what the batch writes
    /// per point and Python reads; the [`Status::name`] is what CSV and JSON outputs print.
    ///
    /// | code | name | the mode's values |
    /// |---|---|---|
    /// | 0 | `oscillatory` | a complex pair: its upper root, its eigenvector |
    /// | 1 | `real` | two real roots: the larger, `im = 0` |
    /// | 2 | `not_applicable` | NaN: the approximation does not apply |
    /// | 3 | `invalid_input` | NaN: an input is out of its domain (a derivative not finite, `rg <= 0`, ...) |
    /// | 4 | `solver_failed` | NaN: the eigen-solver did not converge |
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
    #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
    #[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
    pub enum Status {
        /// An oscillatory pair: `re + i im` with `im > 0` and its conjugate.
        Oscillatory = 0 => "oscillatory",
        /// Two real roots (the pair is not oscillatory): `re` is the larger, `im = 0`.
        Real = 1 => "real",
        /// The approximation does not apply to this point.
        NotApplicable = 2 => "not_applicable",
        /// An input is out of its domain at this point.
        InvalidInput = 3 => "invalid_input",
        /// The eigen-solver did not converge.
        SolverFailed = 4 => "solver_failed",
    }
}

impl Status {
    /// [`Status::Oscillatory`] or [`Status::Real`], as the pair is.
    pub fn of_roots(roots: &Roots) -> Self {
        match roots {
            Roots::Oscillatory(_) => Status::Oscillatory,
            Roots::Real(_) => Status::Real,
        }
    }

    /// The status of a point whose evaluation failed with `error`.
    pub fn of_error(error: &Error) -> Self {
        match error {
            Error::Input(_) => Status::InvalidInput,
            Error::NoConvergence { .. } => Status::SolverFailed,
            Error::NotCovered { .. } => Status::InvalidInput,
        }
    }
}

/// A name that is not one of [`Status::name`]'s.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown status {0:?} (expected oscillatory, real, not_applicable, invalid_input or solver_failed)")]
pub struct UnknownStatus(pub String);

impl FromStr for Status {
    type Err = UnknownStatus;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|status| status.name() == s)
            .ok_or_else(|| UnknownStatus(s.to_owned()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_and_names_round_trip() {
        for (k, s) in Status::ALL.into_iter().enumerate() {
            assert_eq!(usize::from(s.code()), k);
            assert_eq!(Status::from_code(s.code()), Some(s));
            assert_eq!(s.name().parse::<Status>(), Ok(s));
            assert_eq!(s.to_string(), s.name());
        }
        assert_eq!(Status::from_code(5), None);
        assert!("ok".parse::<Status>().is_err());
        assert!("Oscillatory".parse::<Status>().is_err());
    }
}
