//! The sweep's table: header lines (case, axes, units) and rows, as CSV, JSON lines or Parquet. Each
//! evaluated chunk is written as text to a stream ([`write_rows`]) or encoded as a Parquet row group
//! ([`parquet_cells`] for the table's encoder).

use crate::format::TableFormat as Format;
use crate::parquet::{self, Cells, Field, Kind, TableWriter};
use crate::table;
use crate::UserError;
use phugoid_core::sweep::{ColumnKind, Sweep, SweepTable};
use phugoid_core::Status;
use std::io::Write;
use std::path::Path;

/// A chunk's columns as its Parquet row group takes them: the core's columns, then the statuses.
pub(super) fn parquet_cells(table: &SweepTable) -> Vec<Cells<'_>> {
    table
        .columns
        .iter()
        .map(|c| Cells::of_core(c.kind, &c.values))
        .chain(table.statuses.iter().map(|s| Cells::Status(&s.values)))
        .collect()
}

/// Every column of the sweep's table, in output order: the core's columns (name, unit, description,
/// kind), then one status column per method.
fn fields(sweep: &Sweep) -> Vec<Field> {
    let status = status_description();
    sweep
        .column_info()
        .iter()
        .map(|c| Field::new(c.name.clone(), Kind::from(c.kind), c.unit, &c.description))
        .chain(
            sweep
                .methods()
                .iter()
                .map(|m| Field::new(format!("{}_status", m.name()), Kind::Status, "-", &status)),
        )
        .collect()
}

/// A Parquet table at `path` for the sweep's rows, its header lines and units in the metadata.
pub(super) fn parquet_sink(sweep: &Sweep, path: &Path) -> Result<TableWriter, UserError> {
    parquet::TableWriter::create(path, &fields(sweep), &sweep.header())
}

/// What a `<method>_status` column holds: the core's status names.
fn status_description() -> String {
    let names: Vec<&str> = Status::ALL.iter().map(|s| s.name()).collect();
    match names.split_last() {
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    }
}

/// Header lines, columns and units, before any row.
pub(super) fn write_header(
    w: &mut dyn Write,
    sweep: &Sweep,
    format: Format,
) -> Result<(), UserError> {
    let fields = fields(sweep);
    match format {
        Format::Csv => {
            for line in sweep.header() {
                writeln!(w, "# {line}")?;
            }
            // The status columns have no unit on this line.
            let units: Vec<String> = fields
                .iter()
                .filter(|f| f.kind != Kind::Status)
                .map(|f| format!("{} [{}]", f.name, f.unit))
                .collect();
            writeln!(w, "# units: {}", units.join(", "))?;
            table::write_record(w, fields.iter().map(|f| f.name.as_str()))?;
        }
        Format::Jsonl => {
            let columns: Vec<serde_json::Value> = fields
                .iter()
                .map(|f| {
                    serde_json::json!({"name": f.name, "unit": f.unit, "description": f.description})
                })
                .collect();
            let head = serde_json::json!({"header": sweep.header(), "columns": columns});
            writeln!(w, "{}", serde_json::to_string(&head)?)?;
        }
        Format::Parquet => return Err(not_text()),
    }
    Ok(())
}

/// A Parquet table asked of the text writers (the caller's mistake).
fn not_text() -> UserError {
    UserError("internal: a Parquet table is written by its sink, not as text".into())
}

/// The rows of one evaluated chunk.
pub(super) fn write_rows(
    w: &mut dyn Write,
    table: &SweepTable,
    format: Format,
) -> Result<(), UserError> {
    let mut buf = ryu::Buffer::new();
    match format {
        Format::Csv => {
            table::write_rows_bounded(w, table.rows, |record, i| {
                for c in &table.columns {
                    let v = c.values[i];
                    if v.is_nan() {
                        record.field("");
                    } else if c.kind == ColumnKind::Flag {
                        record.field(table::flag(v != 0.0));
                    } else {
                        record.number(v);
                    }
                }
                for s in &table.statuses {
                    record.field(s.values[i].name());
                }
            })?;
        }
        Format::Jsonl => {
            let mut line = String::with_capacity(4096);
            for i in 0..table.rows {
                line.clear();
                line.push('{');
                let mut first = true;
                for c in &table.columns {
                    let v = c.values[i];
                    let text = if v.is_nan() {
                        "null"
                    } else {
                        match c.kind {
                            ColumnKind::Flag => table::flag(v != 0.0),
                            ColumnKind::Real => table::number(&mut buf, v),
                        }
                    };
                    if !first {
                        line.push(',');
                    }
                    first = false;
                    line.push_str(&serde_json::to_string(&c.name)?);
                    line.push(':');
                    // ryu prints inf as "inf", not JSON; every real value here is finite or NaN by the core's
                    // convention, and a non-finite one would become null.
                    if text.contains("inf") {
                        line.push_str("null");
                    } else {
                        line.push_str(text);
                    }
                }
                for s in &table.statuses {
                    line.push(',');
                    line.push_str(&serde_json::to_string(&s.name)?);
                    line.push(':');
                    line.push_str(&serde_json::to_string(s.values[i].name())?);
                }
                line.push_str("}\n");
                w.write_all(line.as_bytes())?;
            }
        }
        Format::Parquet => return Err(not_text()),
    }
    Ok(())
}
