//! Apache Parquet tables: the CLI's typed output (`sweep`, `response`, `batch -o FILE.parquet`) and input
//! (`batch TABLE.parquet`).
//!
//! A table is a flat list of columns, each of one [`Kind`]: `Real` (DOUBLE, OPTIONAL: null where the CSV
//! has an empty cell, the core's NaN), `Flag` (BOOLEAN, OPTIONAL; the core's `1.0`/`0.0`/NaN flags of
//! [`phugoid_core::sweep::ColumnKind::Flag`]), `Status` (the core's [`Status`] names as a UTF-8 string
//! column, dictionary-encoded) and `Text` (carried-through input cells, UTF-8 strings, null where empty).
//! The kinds are those the core's tables already carry ([`Kind::from`] a
//! [`phugoid_core::sweep::ColumnKind`]); nothing here describes a column a second time.
//!
//! The file's key-value metadata holds what a CSV table's `#` lines say: [`HEADER_KEY`] (the header
//! lines, one per line of text), [`UNITS_KEY`] (a JSON object, column name to unit) and [`COLUMNS_KEY`]
//! (a JSON array of `{name, unit, description}`, the JSON-lines header's `columns`), and the columns'
//! Arrow types under [`arrow_schema::ARROW_SCHEMA_KEY`] ([`arrow_schema`]), so that Arrow readers read a
//! status column as a dictionary-encoded string.
//!
//! [`write::TableWriter`] writes one row group per chunk as the chunks arrive (memory bounded by a chunk),
//! into a temporary file renamed over the target at the end; [`read::TableReader`] reads the column names
//! and then one row group at a time.
//!
//! Why this dependency and these settings: the `parquet` crate's own file API (schema, column writers
//! and readers) is enough for flat typed columns, so its `arrow` feature is not enabled: it would add the
//! Arrow array, cast and IPC crates to every build (CI's included) for nothing the CLI uses. Snappy is the
//! one codec compiled in (a small pure-Rust crate) and every column is Snappy-compressed, as pyarrow does
//! by default (page by page by [`snappy`]'s page writer, its encoder and buffer kept per thread): it halves a sweep's file. Numeric columns are written PLAIN (a dictionary of distinct
//! doubles only grows the file), status columns dictionary-encoded (a handful of distinct names), text
//! columns dictionary-encoded in a row group whose cells repeat and PLAIN where they are nearly all
//! distinct (a name per row: the dictionary would hold every cell and cost a hash of each).
//! Why parquet-rs 59 and not 60: 60 puts float columns in the IEEE_754_TOTAL_ORDER column order, whose
//! statistics pyarrow 26 ignores (no row group skipped by a number's range) and whose footer polars 1.x
//! cannot read; 59 writes the type-defined order, as pyarrow does.
//! A row group's columns are encoded in parallel into memory, then appended in order. The measured build
//! time and file sizes are in `benches/README.md`.

pub mod arrow_schema;
mod guard;
pub mod read;
mod snappy;
pub mod write;

pub use read::{Chunks, Reals, TableReader, Utf8, Values};
pub use write::{EncodedGroup, GroupEncoder, TableWriter};

use parquet::data_type::ByteArray;
use phugoid_core::sweep::ColumnKind;
use phugoid_core::Status;

/// Key of the header lines (the CSV's `#` lines without `# `, joined by newlines) in the key-value metadata.
pub const HEADER_KEY: &str = "phugoid.header";
/// Key of the units: a JSON object from column name to unit.
pub const UNITS_KEY: &str = "phugoid.units";
/// Key of the column descriptions: a JSON array of `{"name", "unit", "description"}`.
pub const COLUMNS_KEY: &str = "phugoid.columns";

/// How a column is stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// DOUBLE, nullable.
    Real,
    /// INT64, nullable (carried-through integer columns of a Parquet input).
    Integer,
    /// BOOLEAN, nullable.
    Flag,
    /// The core's status names: STRING, dictionary-encoded.
    Status,
    /// Carried-through text: STRING, nullable; dictionary-encoded where its cells repeat.
    Text,
}

impl From<ColumnKind> for Kind {
    fn from(k: ColumnKind) -> Self {
        match k {
            ColumnKind::Real => Kind::Real,
            ColumnKind::Flag => Kind::Flag,
        }
    }
}

/// One column of a table: its name, kind, unit and description (the last two go to the metadata).
#[derive(Debug, Clone, PartialEq)]
pub struct Field {
    /// The column name.
    pub name: String,
    /// How it is stored.
    pub kind: Kind,
    /// Its unit (`-` for none).
    pub unit: String,
    /// What it holds (may be empty).
    pub description: String,
}

impl Field {
    /// A field.
    pub fn new(name: impl Into<String>, kind: Kind, unit: &str, description: &str) -> Self {
        Self {
            name: name.into(),
            kind,
            unit: unit.to_string(),
            description: description.to_string(),
        }
    }
}

/// The cells of one column in one chunk, in the column's [`Kind`].
#[derive(Debug, Clone, Copy)]
pub enum Cells<'a> {
    /// Real values; NaN is null (the core's "no value").
    Real(&'a [f64]),
    /// Real values as read from a Parquet table: null where not given, a NaN stays NaN.
    Reals(&'a Reals),
    /// Flags as the core stores them: NaN null, `0.0` false, anything else true.
    Flag(&'a [f64]),
    /// Real values of the given cells only, with each row's definition level (`1` given, `0` null):
    /// what the column writer takes, built without a pass over NaN placeholders.
    RealLevels(&'a [f64], &'a [i16]),
    /// Flags of the given cells only, with each row's definition level (`1` given, `0` null).
    FlagLevels(&'a [bool], &'a [i16]),
    /// Integers; `None` is null.
    Integer(&'a [Option<i64>]),
    /// Statuses, written by name.
    Status(&'a [Status]),
    /// Text; an empty cell is null.
    Text(&'a [&'a str]),
    /// Text as read from a Parquet table: its cells that are not null (checked UTF-8) with each row's
    /// definition level (`1` a cell, `0` null); an empty cell is null too.
    Utf8(&'a [ByteArray], &'a [i16]),
}

impl<'a> Cells<'a> {
    /// The cells of a core table's column of `kind` (a sweep column: reals or flags, NaN not available).
    pub fn of_core(kind: ColumnKind, values: &'a [f64]) -> Self {
        match kind {
            ColumnKind::Real => Cells::Real(values),
            ColumnKind::Flag => Cells::Flag(values),
        }
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        match self {
            Cells::Real(v) | Cells::Flag(v) => v.len(),
            Cells::RealLevels(_, levels) | Cells::FlagLevels(_, levels) => levels.len(),
            Cells::Reals(v) => v.len(),
            Cells::Integer(v) => v.len(),
            Cells::Status(v) => v.len(),
            Cells::Text(v) => v.len(),
            Cells::Utf8(_, levels) => levels.len(),
        }
    }

    /// True when there are no rows.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The kind of column these cells fill.
    pub fn kind(&self) -> Kind {
        match self {
            Cells::Real(_) | Cells::Reals(_) | Cells::RealLevels(..) => Kind::Real,
            Cells::Flag(_) | Cells::FlagLevels(..) => Kind::Flag,
            Cells::Integer(_) => Kind::Integer,
            Cells::Status(_) => Kind::Status,
            Cells::Text(_) | Cells::Utf8(..) => Kind::Text,
        }
    }
}

#[cfg(test)]
mod tests;
