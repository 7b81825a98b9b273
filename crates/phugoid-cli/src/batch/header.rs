//! How a table's columns are used: each column's slot in the case form, or carried through; the checks of
//! the header (each column once, the columns a case needs) and the model of one row from its values.

use crate::UserError;
use phugoid_core::case_file::{CaseError, DerivativeTable, Form, RawCase};
use phugoid_core::Model;

/// How each input column is used.
#[derive(Clone)]
pub struct Header {
    /// For each input column, its slot in the form, or `None` when carried through.
    slots: Vec<Option<usize>>,
    /// The column names, trimmed.
    pub names: Vec<String>,
    /// The case columns (those with a slot), in order.
    case_columns: Vec<usize>,
    /// The case columns read column by column, when they are `[derivatives]` keys.
    derivative_table: Option<DerivativeTable>,
}

impl Header {
    /// The header of a table whose columns are named `names`; `place` says where they are named in
    /// messages (`FILE: line 1` for a CSV file's first row, `FILE: schema` for a Parquet table's).
    pub fn new<I, S>(names: I, place: &str) -> Result<Self, UserError>
    where
        I: IntoIterator<Item = S>,
        S: AsRef<str>,
    {
        let names: Vec<String> = names
            .into_iter()
            .map(|s| s.as_ref().trim().to_owned())
            .collect();
        for (i, n) in names.iter().enumerate() {
            if names[..i].contains(n) {
                return Err(UserError(format!(
                    "{place}: column {n:?} appears twice: expected each column once"
                )));
            }
        }
        let form = Form::of_names(names.iter().map(String::as_str));
        let slots: Vec<Option<usize>> = names.iter().map(|n| form.slot(n)).collect();
        // The columns a case needs must exist: fill every known column with a placeholder and ask for the
        // case's structure (missing fields), ignoring the placeholder values themselves.
        let mut probe = RawCase::default();
        for s in slots.iter().flatten() {
            probe.set(*s, 1.0);
        }
        if slots.iter().all(Option::is_none) {
            return Err(UserError(format!(
                "{place}: no case columns among {names:?}: expected the derivative names (rx, rz, rm, rg, rx_alpha, rz_alpha, rm_alpha, rm_q) or the dimensional names of a case file (mass, wing_area, chord, iyy, airspeed, density, cl, cd, ...)"
            )));
        }
        match probe.to_spec() {
            Err(e @ CaseError::Missing(_)) => {
                if let Some(key) = e.missing_key() {
                    return Err(UserError(format!(
                        "{place}: column {:?} ({}) is missing: expected {}",
                        key.name,
                        key.field(),
                        key.expected
                    )));
                }
            }
            Err(CaseError::MissingTable(table)) => {
                return Err(UserError(format!(
                    "{place}: no column of [{table}] ({}): expected the columns a dimensional case needs",
                    table.key_names().join(", ")
                )));
            }
            _ => {}
        }
        let case_columns = (0..names.len()).filter(|&c| slots[c].is_some()).collect();
        let derivative_table = (form == Form::Derivatives)
            .then(|| DerivativeTable::new(slots.iter().flatten().copied().collect()))
            .flatten();
        Ok(Self {
            slots,
            names,
            case_columns,
            derivative_table,
        })
    }

    /// The input columns that are case columns, in order.
    pub fn case_columns(&self) -> &[usize] {
        &self.case_columns
    }

    /// How the case columns are read column by column, when the table is in the `[derivatives]` form
    /// (`None`: row by row, [`Header::model_of`]).
    pub fn derivative_table(&self) -> Option<&DerivativeTable> {
        self.derivative_table.as_ref()
    }

    /// This header, its rows read row by row whatever the form (a test hook: both ways give the same
    /// output).
    pub fn row_by_row(mut self) -> Self {
        self.derivative_table = None;
        self
    }

    /// The message of a record of `len` fields, when the header has another number.
    pub fn length_error(&self, len: usize) -> Option<String> {
        (len != self.names.len()).then(|| {
            format!(
                "{len} fields: expected {} as in the header",
                self.names.len()
            )
        })
    }

    /// The message of a boolean cell `value` in case column `column`.
    pub fn boolean_error(&self, column: usize, value: bool) -> String {
        format!(
            "column {:?}: value {value} is a boolean: expected a number",
            self.names[column]
        )
    }

    /// The model of one row of `len` text cells (a CSV record; `cell(column)` is a cell's text): an empty
    /// cell is a value not given.
    pub fn model_of_text<'a>(
        &self,
        len: usize,
        cell: impl Fn(usize) -> &'a str,
    ) -> Result<Model, String> {
        if let Some(e) = self.length_error(len) {
            return Err(e);
        }
        self.model_of(|column| self.number_of_text(column, cell(column)))
    }

    /// The value of a text cell of a case column: `None` when empty (not given), else the number it reads
    /// as, or a message naming the column and the value.
    pub fn number_of_text(&self, column: usize, text: &str) -> Result<Option<f64>, String> {
        let text = text.trim();
        if text.is_empty() {
            return Ok(None);
        }
        text.parse().map(Some).map_err(|_| {
            format!(
                "column {:?}: value {text:?} is not a number: expected a number",
                self.names[column]
            )
        })
    }

    /// The model of one row: `value(column)` gives the value of a case column (`None`: not given) or the
    /// message of a cell that is not a number. Typed sources (columns of numbers) call this directly.
    pub fn model_of(
        &self,
        mut value: impl FnMut(usize) -> Result<Option<f64>, String>,
    ) -> Result<Model, String> {
        let mut raw = RawCase::default();
        for (column, slot) in self.slots.iter().enumerate() {
            let Some(slot) = slot else { continue };
            if let Some(v) = value(column)? {
                raw.set(*slot, v);
            }
        }
        let spec = raw.to_spec().map_err(|e| self.with_column(e.to_string()))?;
        spec.model().map_err(|e| self.with_column(e.to_string()))
    }

    /// Prefix a case message (`aero.cm_q = NaN: ...`) with the column it came from.
    pub fn with_column(&self, message: String) -> String {
        let field = message.split([' ', ':']).next().unwrap_or("");
        let column = field.rsplit('.').next().unwrap_or("");
        if self.names.iter().any(|n| n == column) {
            format!("column {column:?}: {message}")
        } else {
            message
        }
    }
}
