//! A chunk of models (or rows without one) as owned columns for the batch functions: the one rule of which
//! columns a table's chunk passes to them.

use super::DerivativeColumns;
use crate::error::InputError;
use crate::Model;

/// Models pushed one after another as the batch's columns. A row without a model (a bad row) holds NaN
/// everywhere, which the batch marks invalid input; its results are the caller's to ignore.
///
/// The full model's terms are passed as columns only where some model has one, and C_D/C_L only where
/// some model gives it ([`ModelColumns::columns`], [`ModelColumns::cd_over_cl`]): the answers of the rows
/// do not depend on it (zero terms are the paper's model, and a row without C_D/C_L is not oscillatory for
/// the methods that need it either way), so a table's output does not depend on how its rows are grouped
/// into chunks.
#[derive(Debug, Clone, Default)]
pub struct ModelColumns {
    /// In the order of [`crate::Derivatives::NAMES`].
    base: [Vec<f64>; 8],
    /// In the order of [`crate::longitudinal::FullDerivatives::EXTRA_NAMES`].
    extras: [Vec<f64>; 8],
    /// NaN where not given.
    cd_over_cl: Vec<f64>,
    /// Some model has a nonzero full-model term.
    full: bool,
    /// Some model gives C_D/C_L.
    any_cd_over_cl: bool,
}

impl ModelColumns {
    /// Empty columns with room for `n` rows.
    pub fn with_capacity(n: usize) -> Self {
        Self {
            base: std::array::from_fn(|_| Vec::with_capacity(n)),
            extras: std::array::from_fn(|_| Vec::with_capacity(n)),
            cd_over_cl: Vec::with_capacity(n),
            full: false,
            any_cd_over_cl: false,
        }
    }

    /// The columns of `models` in order (`None`: a row without a model).
    pub fn from_models<'a>(models: impl ExactSizeIterator<Item = Option<&'a Model>>) -> Self {
        let mut out = Self::with_capacity(models.len());
        for m in models {
            out.push(m);
        }
        out
    }

    /// Append a row: its model, or `None` for a row without one.
    #[inline]
    pub fn push(&mut self, model: Option<&Model>) {
        let (base, extras, r) = match model {
            Some(m) => (m.derivatives.to_array(), m.extras, m.cd_over_cl),
            None => ([f64::NAN; 8], [f64::NAN; 8], None),
        };
        for (c, v) in self.base.iter_mut().zip(base) {
            c.push(v);
        }
        self.full |= model.is_some() && extras.iter().any(|&x| x != 0.0);
        for (c, v) in self.extras.iter_mut().zip(extras) {
            c.push(v);
        }
        self.any_cd_over_cl |= r.is_some();
        self.cd_over_cl.push(r.unwrap_or(f64::NAN));
    }

    /// Columns laid out by a reader column by column: row `i` holds a model where `has_model[i]`, its
    /// values as [`ModelColumns::push`] writes them (the full model's terms zero where absent, C_D/C_L NaN
    /// where not given); every other row is made the placeholder of a row without one here. All of the
    /// same length. (Only the case-file reader lays columns out so.)
    #[cfg(feature = "files")]
    pub(crate) fn from_columns(
        mut base: [Vec<f64>; 8],
        mut extras: [Vec<f64>; 8],
        mut cd_over_cl: Vec<f64>,
        has_model: &[bool],
    ) -> Self {
        let n = has_model.len();
        debug_assert!(base.iter().chain(&extras).all(|c| c.len() == n) && cd_over_cl.len() == n);
        for c in base.iter_mut().chain(&mut extras).chain([&mut cd_over_cl]) {
            for (v, &m) in c.iter_mut().zip(has_model) {
                if !m {
                    *v = f64::NAN;
                }
            }
        }
        let full = extras
            .iter()
            .any(|c| c.iter().any(|&x| x != 0.0 && !x.is_nan()));
        let any_cd_over_cl = cd_over_cl.iter().any(|x| !x.is_nan());
        Self {
            base,
            extras,
            cd_over_cl,
            full,
            any_cd_over_cl,
        }
    }

    /// The same columns and flags, bit for bit (NaN placeholders included).
    #[cfg(all(test, feature = "files"))]
    pub(crate) fn same_bits(&self, other: &Self) -> bool {
        let bits = |c: &Vec<f64>| c.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        let all = |s: &Self| {
            s.base
                .iter()
                .chain(&s.extras)
                .chain([&s.cd_over_cl])
                .map(bits)
                .collect::<Vec<_>>()
        };
        all(self) == all(other)
            && (self.full, self.any_cd_over_cl) == (other.full, other.any_cd_over_cl)
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.cd_over_cl.len()
    }

    /// True when there are no rows.
    pub fn is_empty(&self) -> bool {
        self.cd_over_cl.is_empty()
    }

    /// The derivatives as the batch takes them: with the full model's eight columns where some row has a
    /// nonzero term, Eq. (1)'s alone otherwise.
    pub fn columns(&self) -> Result<DerivativeColumns<'_>, InputError> {
        let columns = DerivativeColumns::new(std::array::from_fn(|i| self.base[i].as_slice()))?;
        if !self.full {
            return Ok(columns);
        }
        columns.with_extras(std::array::from_fn(|i| Some(self.extras[i].as_slice())))
    }

    /// C_D/C_L (NaN where a row does not give it) where some row gives it. Only the methods that use it
    /// should get it: the batch treats a NaN there as invalid input.
    pub fn cd_over_cl(&self) -> Option<&[f64]> {
        self.any_cd_over_cl.then_some(self.cd_over_cl.as_slice())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn terms_and_drag_to_lift_are_passed_only_where_a_row_has_them() {
        let paper = Model::paper();
        let mut full = Model::from_derivatives(crate::Derivatives::PAPER);
        full.extras[3] = 0.01;
        let cols = ModelColumns::from_models([Some(&paper), None].into_iter());
        assert!(!cols.columns().unwrap().is_full());
        let r = cols.cd_over_cl().unwrap();
        assert_eq!(r[0], paper.cd_over_cl.unwrap());
        assert!(r[1].is_nan());
        assert!(cols.columns().unwrap().rx[1].is_nan());

        let cols = ModelColumns::from_models([Some(&full), None].into_iter());
        let c = cols.columns().unwrap();
        assert!(c.is_full());
        assert_eq!(c.extras[3].unwrap()[0], 0.01);
        assert_eq!(c.extras[0].unwrap()[0], 0.0);
        assert!(cols.cd_over_cl().is_none());

        // A bad row's placeholders (NaN) do not make the chunk a full-model one.
        let mut bad = ModelColumns::with_capacity(1);
        bad.push(None);
        assert!(!bad.columns().unwrap().is_full());
        assert_eq!(bad.len(), 1);
    }
}
