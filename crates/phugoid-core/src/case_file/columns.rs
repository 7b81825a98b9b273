//! A table whose case columns are `[derivatives]` keys, read a chunk at a time straight from its columns
//! into the batch's columns ([`ModelColumns`]): each row through the rule a `[derivatives]` case is read
//! by ([`derivatives_model`], the one [`RawCase::to_spec`] uses), with no [`RawCase`] per row; a row that
//! fails is read again as a [`RawCase`], so that its error is the one that case gives.

use super::keys::{Need, Table, KEYS};
use super::raw::{derivatives_model, DerivativeKeys};
use super::{CaseError, RawCase};
use crate::batch::ModelColumns;
use crate::longitudinal::FullDerivatives;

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
    ///
    /// The chunk is tested and laid out column by column ([`DerivativeTable::accept`]); a row that test
    /// does not pass is read by the rule itself ([`derivatives_model`], then as a [`RawCase`] for its
    /// error), so every row has the model or the error that rule gives.
    pub fn read(&self, columns: &[CaseColumn], skip: &[bool]) -> DerivativeChunk {
        let n = skip.len();
        let mut ok: Vec<bool> = skip.iter().map(|&s| !s).collect();
        let (mut base, mut extras, mut cd_over_cl) = self.accept(columns, &mut ok);
        let mut errors = Vec::new();
        for i in 0..n {
            if ok[i] || skip[i] {
                continue;
            }
            let value = |k: usize| self.column_of[k].and_then(|c| columns[c].get(i));
            match derivatives_model(value).or_else(|_| self.as_raw_case(columns, i)) {
                Ok(m) => {
                    ok[i] = true;
                    for (c, v) in base.iter_mut().zip(m.derivatives.to_array()) {
                        c[i] = v;
                    }
                    for (c, v) in extras.iter_mut().zip(m.extras) {
                        c[i] = v;
                    }
                    cd_over_cl[i] = m.cd_over_cl.unwrap_or(f64::NAN);
                }
                Err(e) => errors.push((i, e)),
            }
        }
        DerivativeChunk {
            columns: ModelColumns::from_columns(base, extras, cd_over_cl, &ok),
            errors,
        }
    }

    /// The chunk's columns as [`ModelColumns`] lays them out (the eight derivatives, the full model's
    /// terms with their defaults where absent, C_D/C_L with NaN where absent), each column read once,
    /// and `ok[i]` cleared for every row that is not certainly valid: a key its rule requires not given, a
    /// value [`crate::Model::validate`] rejects (not finite, `R_g <= 0`, `1 - R_z,alphadot = 0`, a reference
    /// scale not positive), one reference scale without the other. A row is left `ok` exactly where
    /// [`derivatives_model`] accepts it, with these values (the tests check both).
    fn accept(
        &self,
        columns: &[CaseColumn],
        ok: &mut [bool],
    ) -> ([Vec<f64>; 8], [Vec<f64>; 8], Vec<f64>) {
        let k = DerivativeKeys::get();
        let column = |key: usize| self.column_of[key].map(|c| columns[c]);
        let finite: fn(f64) -> bool = f64::is_finite;
        // `crate::error::positive`'s test, as `Derivatives::validate` and `ReferenceScales::new` apply it.
        let positive: fn(f64) -> bool = |v| v.is_finite() && v > 0.0;
        let base = std::array::from_fn(|j| {
            let rg = j == 3;
            read_key(
                k.base[j],
                column(k.base[j]),
                ok,
                if rg { positive } else { finite },
            )
        });
        let extras = std::array::from_fn(|j| {
            let key = k.extras[j];
            let values = read_key(key, column(key), ok, finite);
            if key == k.rz_alpha_dot {
                for (ok, &v) in ok.iter_mut().zip(&values) {
                    *ok &= FullDerivatives::mass_factor_of(v) != 0.0;
                }
            }
            values
        });
        let cd_over_cl = read_key(k.cd_over_cl, column(k.cd_over_cl), ok, finite);
        let airspeed = read_key(k.airspeed, column(k.airspeed), ok, positive);
        let chord = read_key(k.chord, column(k.chord), ok, positive);
        // Both reference scales or neither (NaN: not given).
        for ((ok, a), c) in ok.iter_mut().zip(airspeed).zip(chord) {
            *ok &= a.is_nan() == c.is_nan();
        }
        (base, extras, cd_over_cl)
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

/// Key `key`'s values over a chunk as its rule of absence ([`KEYS`]' [`Need`]) makes them: the given
/// value, else its default, else NaN (optional, or in a group: a reference scale), and `ok[i]` cleared
/// where a required value is not given or a given one fails `accept`.
fn read_key(
    key: usize,
    column: Option<CaseColumn>,
    ok: &mut [bool],
    accept: impl Fn(f64) -> bool,
) -> Vec<f64> {
    let n = ok.len();
    let absent = match KEYS[key].need {
        Need::Default(d) => Some(d),
        // A reference scale may be absent with the other one (the caller pairs them).
        Need::Optional | Need::InGroup(_) => Some(f64::NAN),
        _ => None,
    };
    let Some(column) = column else {
        if absent.is_none() {
            ok.fill(false);
        }
        return vec![absent.unwrap_or(f64::NAN); n];
    };
    let values = &column.values[..n];
    match column.given {
        None => {
            for (ok, &v) in ok.iter_mut().zip(values) {
                *ok &= accept(v);
            }
            values.to_vec()
        }
        Some(given) => values
            .iter()
            .zip(&given[..n])
            .zip(ok.iter_mut())
            .map(|((&v, &g), ok)| {
                if g {
                    *ok &= accept(v);
                    v
                } else {
                    *ok &= absent.is_some();
                    absent.unwrap_or(f64::NAN)
                }
            })
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case_file::Form;
    use crate::{Derivatives, Model};

    /// `rows` (a value or not given, per name of `names`) through [`DerivativeTable::read`] (`given`: with
    /// the columns' `given` flags, else all given) against each row read as a [`RawCase`]: the same columns
    /// ([`ModelColumns::from_models`] of the cases' models) bit for bit, the same errors; returns the count
    /// of errors.
    fn read_as_raw_cases(
        names: &[&str],
        rows: &[Vec<Option<f64>>],
        skip: &[bool],
        given: bool,
    ) -> usize {
        let keys: Vec<usize> = names
            .iter()
            .map(|n| Form::Derivatives.slot(n).unwrap())
            .collect();
        let table = DerivativeTable::new(keys.clone()).unwrap();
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
                given: given.then_some(&g[..]),
            })
            .collect();
        let chunk = table.read(&cols, skip);
        // The column test is the rule itself: it passes exactly the rows that have a model.
        let mut ok: Vec<bool> = skip.iter().map(|&s| !s).collect();
        table.accept(&cols, &mut ok);
        let expected: Vec<Option<Result<Model, CaseError>>> = rows
            .iter()
            .zip(skip)
            .map(|(row, &skip)| {
                let mut raw = RawCase::default();
                for (&k, v) in keys.iter().zip(row) {
                    if let Some(v) = v {
                        raw.set(k, *v);
                    }
                }
                (!skip).then(|| {
                    raw.to_spec()
                        .and_then(|s| s.model().map_err(CaseError::from))
                })
            })
            .collect();
        let models = expected
            .iter()
            .map(|e| e.as_ref().and_then(|r| r.as_ref().ok()));
        assert!(chunk.columns.same_bits(&ModelColumns::from_models(models)));
        let errors: Vec<(usize, String)> = expected
            .iter()
            .enumerate()
            .filter_map(|(i, e)| Some((i, e.as_ref()?.as_ref().err()?.to_string())))
            .collect();
        let got: Vec<(usize, String)> = chunk
            .errors
            .iter()
            .map(|(i, e)| (*i, e.to_string()))
            .collect();
        assert_eq!(got, errors);
        errors.len()
    }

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
            with(8, None),           // no C_D/C_L (skipped)
            with(8, Some(f64::INFINITY)),
            with(9, None),           // airspeed without chord
            with(10, Some(0.0)),     // chord <= 0
            with(11, Some(1.0)),     // singular mass matrix
            vec![None; names.len()], // no case at all
            with(12, Some(f64::NAN)),
            with(3, Some(0.0)),  // rg = 0
            with(3, Some(-0.0)), // rg = -0
            with(3, Some(5e-324)),
            with(3, Some(f64::INFINITY)),
            with(8, None),  // no C_D/C_L: fine
            with(10, None), // chord without airspeed
            with(9, Some(f64::NAN)),
            with(9, Some(-50.0)),
            with(11, None), // R_z,alphadot absent: zero
            with(11, Some(f64::NEG_INFINITY)),
            with(11, Some(1.0 - f64::EPSILON / 2.0)),
            with(12, None),
            with(7, Some(-0.0)),
            {
                let mut r = with(9, None);
                r[10] = None; // neither reference scale: fine
                r
            },
        ];
        let mut skip = vec![false; rows.len()];
        skip[4] = true;
        assert_eq!(read_as_raw_cases(&names, &rows, &skip, true), 16);

        // Every value given, columns without `given` flags; the full model's terms all zero or absent.
        let all: Vec<Vec<Option<f64>>> = rows
            .iter()
            .filter(|r| r.iter().all(|v| v.is_some()))
            .map(|r| {
                let mut r = r.clone();
                r[12] = Some(0.0);
                r
            })
            .collect();
        let skip = vec![false; all.len()];
        assert_eq!(read_as_raw_cases(&names, &all, &skip, false), 11);
        let first: Vec<Vec<Option<f64>>> = all.iter().map(|r| r[..11].to_vec()).collect();
        assert_eq!(read_as_raw_cases(&names[..11], &first, &skip, false), 9);
        // No reference scales, no full model's terms.
        let nine: Vec<Vec<Option<f64>>> = all.iter().map(|r| r[..9].to_vec()).collect();
        assert_eq!(read_as_raw_cases(&names[..9], &nine, &skip, false), 6);
        // A derivative no column gives: every row is missing it.
        let no_rm_q: Vec<Vec<Option<f64>>> = all
            .iter()
            .map(|r| {
                r.iter()
                    .enumerate()
                    .filter(|&(j, _)| j != 7)
                    .map(|(_, v)| *v)
                    .collect()
            })
            .collect();
        let names_no_rm_q: Vec<&str> = names.iter().copied().filter(|&n| n != "rm_q").collect();
        assert_eq!(
            read_as_raw_cases(&names_no_rm_q, &no_rm_q, &skip, false),
            all.len()
        );
        // Nothing at all: no rows.
        assert_eq!(read_as_raw_cases(&names, &[], &[], true), 0);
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
