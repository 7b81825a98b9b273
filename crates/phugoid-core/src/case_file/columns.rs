//! A table whose case columns are `[derivatives]` keys, read a chunk at a time straight from its columns
//! into the batch's columns ([`ModelColumns`]): each row through the rule a `[derivatives]` case is read
//! by ([`derivatives_model`], the one [`RawCase::to_spec`] uses), with no [`RawCase`] per row; a row that
//! fails is read again as a [`RawCase`], so that its error is the one that case gives.

use super::keys::{Table, KEYS};
use super::raw::derivatives_model;
use super::{CaseError, RawCase};
use crate::batch::ModelColumns;

/// One case column of a chunk: its values, and which rows give one (`None`: every row).
#[derive(Debug, Clone, Copy)]
pub struct CaseColumn<'a> {
    /// The values; where a row does not give one, any value (not read).
    pub values: &'a [f64],
    /// Whether each row gives a value (an empty CSV cell, a Parquet null does not).
    pub given: Option<&'a [bool]>,
}

impl CaseColumn<'_> {
    /// Row `i`'s value, if given.
    #[inline(always)]
    fn get(&self, i: usize) -> Option<f64> {
        match self.given {
            Some(g) if !g[i] => None,
            _ => Some(self.values[i]),
        }
    }
}

/// The case columns of a table in the `[derivatives]` form.
#[derive(Debug, Clone)]
pub struct DerivativeTable {
    /// The key of each case column (index in [`KEYS`]).
    keys: Vec<usize>,
    /// For each key of [`KEYS`], its case column.
    column_of: Vec<Option<usize>>,
}

/// A chunk read: its columns, and the rows that are no case (row, why).
#[derive(Debug, Clone)]
pub struct DerivativeChunk {
    /// The rows' models as the batch's columns (NaN for a bad or skipped row).
    pub columns: ModelColumns,
    /// The bad rows, in row order.
    pub errors: Vec<(usize, CaseError)>,
}

impl DerivativeTable {
    /// The table whose case columns hold keys `keys` (indices in [`KEYS`], each once), if every one is a
    /// key of `[derivatives]`; `None` for another form (read row by row as a [`RawCase`]).
    pub fn new(keys: Vec<usize>) -> Option<Self> {
        let mut column_of = vec![None; KEYS.len()];
        for (c, &k) in keys.iter().enumerate() {
            let key = KEYS.get(k)?;
            if key.table != Table::Derivatives || column_of[k].is_some() {
                return None;
            }
            column_of[k] = Some(c);
        }
        Some(Self { keys, column_of })
    }

    /// Read a chunk: `columns` in the order of the keys given to [`DerivativeTable::new`], all of the same
    /// length; a row with `skip[i]` (one the caller already knows is bad) is a placeholder without error.
    pub fn read(&self, columns: &[CaseColumn], skip: &[bool]) -> DerivativeChunk {
        let n = skip.len();
        let mut out = ModelColumns::with_capacity(n);
        let mut errors = Vec::new();
        for (i, &skip) in skip.iter().enumerate() {
            if skip {
                out.push(None);
                continue;
            }
            let value = |k: usize| self.column_of[k].and_then(|c| columns[c].get(i));
            match derivatives_model(value).or_else(|_| self.as_raw_case(columns, i)) {
                Ok(m) => out.push(Some(&m)),
                Err(e) => {
                    out.push(None);
                    errors.push((i, e));
                }
            }
        }
        DerivativeChunk {
            columns: out,
            errors,
        }
    }

    /// Row `i` read as a case is from a file or a keyword call: its model or its error.
    fn as_raw_case(&self, columns: &[CaseColumn], i: usize) -> Result<crate::Model, CaseError> {
        let mut raw = RawCase::default();
        for (column, &k) in columns.iter().zip(&self.keys) {
            if let Some(v) = column.get(i) {
                raw.set(k, v);
            }
        }
        Ok(raw.to_spec()?.model()?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case_file::Form;
    use crate::{Derivatives, Model};

    /// Every kind of row through the columns and as a [`RawCase`]: the same model or the same error.
    #[test]
    fn rows_read_from_columns_are_the_cases_raw_rows_make() {
        let names = [
            "rx",
            "rz",
            "rm",
            "rg",
            "rx_alpha",
            "rz_alpha",
            "rm_alpha",
            "rm_q",
            "cd_over_cl",
            "airspeed",
            "chord",
            "rz_alpha_dot",
            "climb_angle",
        ];
        let keys: Vec<usize> = names
            .iter()
            .map(|n| Form::Derivatives.slot(n).unwrap())
            .collect();
        let table = DerivativeTable::new(keys.clone()).unwrap();
        let p = Derivatives::PAPER.to_array();
        let good: Vec<Option<f64>> = p
            .iter()
            .map(|&x| Some(x))
            .chain([Some(0.12), Some(50.0), Some(1.5), Some(0.0), Some(0.05)])
            .collect();
        let with = |j: usize, v: Option<f64>| {
            let mut r = good.clone();
            r[j] = v;
            r
        };
        let rows = vec![
            good.clone(),
            with(0, None),           // a missing derivative
            with(3, Some(-1.0)),     // rg <= 0
            with(5, Some(f64::NAN)), // NaN
            with(8, None),           // no C_D/C_L: fine
            with(8, Some(f64::INFINITY)),
            with(9, None),           // airspeed without chord
            with(10, Some(0.0)),     // chord <= 0
            with(11, Some(1.0)),     // singular mass matrix
            vec![None; names.len()], // no case at all
            with(12, Some(f64::NAN)),
        ];
        let columns: Vec<(Vec<f64>, Vec<bool>)> = (0..names.len())
            .map(|j| {
                let values = rows.iter().map(|r| r[j].unwrap_or(7.0)).collect();
                let given = rows.iter().map(|r| r[j].is_some()).collect();
                (values, given)
            })
            .collect();
        let cols: Vec<CaseColumn> = columns
            .iter()
            .map(|(v, g)| CaseColumn {
                values: v,
                given: Some(g),
            })
            .collect();
        let mut skip = vec![false; rows.len()];
        skip[4] = true;
        let chunk = table.read(&cols, &skip);
        let mut errors = chunk.errors.iter();
        let built = chunk.columns.columns().unwrap();
        for (i, row) in rows.iter().enumerate() {
            if skip[i] {
                assert!(built.rx[i].is_nan());
                continue;
            }
            let mut raw = RawCase::default();
            for (&k, v) in keys.iter().zip(row) {
                if let Some(v) = v {
                    raw.set(k, *v);
                }
            }
            let expected: Result<Model, CaseError> = raw
                .to_spec()
                .and_then(|s| s.model().map_err(CaseError::from));
            match expected {
                Ok(m) => {
                    assert_eq!(built.get(i), m.derivatives, "row {i}");
                    assert_eq!(built.get_full(i).extras(), m.extras, "row {i}");
                }
                Err(e) => {
                    let (at, got) = errors.next().expect("an error");
                    assert_eq!((*at, got.to_string()), (i, e.to_string()));
                    assert!(built.rx[i].is_nan());
                }
            }
        }
        assert!(errors.next().is_none());
        assert_eq!(chunk.errors.len(), 9);
        // The good rows give C_D/C_L; the skipped one is NaN.
        let r = chunk.columns.cd_over_cl().unwrap();
        assert_eq!(r[0], 0.12);
        assert!(r[4].is_nan());
    }

    #[test]
    fn only_derivative_keys_make_a_derivative_table() {
        let rx = Form::Derivatives.slot("rx").unwrap();
        let mass = Form::Dimensional.slot("mass").unwrap();
        assert!(DerivativeTable::new(vec![rx]).is_some());
        assert!(DerivativeTable::new(vec![rx, mass]).is_none());
        assert!(DerivativeTable::new(vec![rx, rx]).is_none());
        assert!(DerivativeTable::new(vec![KEYS.len()]).is_none());
    }
}
