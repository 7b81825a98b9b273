//! Writing a Parquet table chunk by chunk: one row group per chunk, into a temporary file beside the
//! target, flushed to disk behind the writing ([`PendingFile::sync_behind`]) and renamed over the target
//! by [`TableWriter::finish`]. Dropped before that (an error, a panic), the
//! temporary file is removed and the target is untouched; Ctrl-C removes it too ([`PendingFile`]).

use super::snappy::{snappy_metadata, SnappyPages};
use super::{arrow_schema, Cells, Field, Kind, COLUMNS_KEY, HEADER_KEY, UNITS_KEY};
use crate::output::PendingFile;
use crate::UserError;
use bytes::Bytes;
use parquet::basic::{Compression, ConvertedType, LogicalType, Repetition, Type as PhysicalType};
use parquet::column::writer::{get_column_writer, ColumnCloseResult, ColumnWriter};
use parquet::data_type::ByteArray;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::{WriterProperties, WriterPropertiesPtr};
use parquet::file::writer::{SerializedFileWriter, SerializedPageWriter, TrackedWrite};
use parquet::schema::types::{ColumnDescPtr, ColumnPath, SchemaDescPtr, SchemaDescriptor, Type};
use phugoid_core::Status;
use rayon::prelude::*;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Bytes buffered between the encoder and the file.
const BUFFER: usize = 1 << 20;

/// A Parquet table being written.
pub struct TableWriter {
    target: PathBuf,
    kinds: Vec<Kind>,
    names: Vec<String>,
    writer: SerializedFileWriter<BufWriter<File>>,
    /// The writer's schema, shared with the encoders.
    schema: SchemaDescPtr,
    /// The file's properties with the text columns' dictionaries off: a text column chunk whose cells
    /// hardly repeat is written with these ([`repeats`]).
    plain_text: WriterPropertiesPtr,
    /// Declared after `writer`: the temporary file outlives the handle writing into it.
    pending: PendingFile,
}

/// The schema node of one column.
fn schema_field(f: &Field) -> parquet::errors::Result<Type> {
    let builder = match f.kind {
        Kind::Real => Type::primitive_type_builder(&f.name, PhysicalType::DOUBLE),
        Kind::Flag => Type::primitive_type_builder(&f.name, PhysicalType::BOOLEAN),
        Kind::Integer => Type::primitive_type_builder(&f.name, PhysicalType::INT64),
        Kind::Status | Kind::Text => {
            Type::primitive_type_builder(&f.name, PhysicalType::BYTE_ARRAY)
                .with_logical_type(Some(LogicalType::String))
                .with_converted_type(ConvertedType::UTF8)
        }
    };
    builder.with_repetition(Repetition::OPTIONAL).build()
}

/// The key-value metadata: header lines, units, column descriptions, the Arrow schema.
fn key_values(fields: &[Field], header: &[String]) -> Result<Vec<KeyValue>, UserError> {
    let units: serde_json::Map<String, serde_json::Value> = fields
        .iter()
        .map(|f| (f.name.clone(), serde_json::Value::from(f.unit.as_str())))
        .collect();
    let columns: Vec<serde_json::Value> = fields
        .iter()
        .map(|f| serde_json::json!({"name": f.name, "unit": f.unit, "description": f.description}))
        .collect();
    let entries = [
        (HEADER_KEY, header.join("\n")),
        (UNITS_KEY, serde_json::to_string(&units)?),
        (COLUMNS_KEY, serde_json::to_string(&columns)?),
    ];
    let pairs: Vec<(&str, &str)> = entries.iter().map(|(k, v)| (*k, v.as_str())).collect();
    let arrow = arrow_schema::encoded(fields, &pairs);
    Ok(entries
        .iter()
        .map(|(k, v)| KeyValue::new(k.to_string(), v.clone()))
        .chain([KeyValue::new(
            arrow_schema::ARROW_SCHEMA_KEY.to_string(),
            arrow,
        )])
        .collect())
}

impl TableWriter {
    /// Start a table of `fields` at `target`, with `header` (the CSV's `#` lines, without `# `) and the
    /// fields' units and descriptions in the key-value metadata. Nothing appears at `target` before
    /// [`TableWriter::finish`].
    pub fn create(target: &Path, fields: &[Field], header: &[String]) -> Result<Self, UserError> {
        let fail = |e: &dyn std::fmt::Display| fail_at(target, e);
        if std::fs::metadata(target).is_ok_and(|m| m.is_dir()) {
            return Err(UserError(format!(
                "cannot write {}: it is a directory: expected a file name",
                target.display()
            )));
        }
        let schema = Type::group_type_builder("schema")
            .with_fields(
                fields
                    .iter()
                    .map(|f| schema_field(f).map(Arc::new))
                    .collect::<Result<Vec<_>, _>>()
                    .map_err(|e| fail(&e))?,
            )
            .build()
            .map_err(|e| fail(&e))?;
        let builder = |text_dictionary: bool| {
            // Every page is Snappy-compressed by the page writer (`snappy::SnappyPages`), which also
            // names the codec in each column chunk's metadata: the column writers compress nothing.
            let mut props = WriterProperties::builder()
                .set_compression(Compression::UNCOMPRESSED)
                .set_dictionary_enabled(false)
                .set_key_value_metadata(Some(key_values(fields, header)?));
            for f in fields {
                let dictionary = match f.kind {
                    Kind::Status => true,
                    Kind::Text => text_dictionary,
                    _ => false,
                };
                if dictionary {
                    props = props
                        .set_column_dictionary_enabled(ColumnPath::from(f.name.as_str()), true);
                }
            }
            Ok::<_, UserError>(props)
        };
        let props = builder(true)?;
        let plain_text = Arc::new(builder(false)?.build());
        let pending = PendingFile::beside(target, ".parquet")?;
        let file = pending.file.as_file().try_clone().map_err(|e| fail(&e))?;
        let schema = Arc::new(schema);
        let descriptor = Arc::new(SchemaDescriptor::new(schema.clone()));
        let writer = SerializedFileWriter::new(
            BufWriter::with_capacity(BUFFER, file),
            schema,
            Arc::new(props.build()),
        )
        .map_err(|e| fail(&e))?;
        Ok(Self {
            target: target.to_path_buf(),
            kinds: fields.iter().map(|f| f.kind).collect(),
            names: fields.iter().map(|f| f.name.clone()).collect(),
            writer,
            schema: descriptor,
            plain_text,
            pending,
        })
    }

    /// Write one chunk as a row group: `columns` in the fields' order and kinds, all of one length.
    /// An empty chunk writes nothing.
    pub fn write(&mut self, columns: &[Cells]) -> Result<(), UserError> {
        match self.encoder().encode(columns)? {
            Some(group) => self.append(group),
            None => Ok(()),
        }
    }

    /// What encodes this table's row groups ([`GroupEncoder::encode`]), apart from the file: a chunk
    /// can be encoded while the one before it is appended ([`TableWriter::append`]) on another thread.
    pub fn encoder(&self) -> GroupEncoder {
        GroupEncoder {
            target: self.target.clone(),
            kinds: self.kinds.clone(),
            names: self.names.clone(),
            schema: self.schema.clone(),
            props: self.writer.properties().clone(),
            plain_text: self.plain_text.clone(),
        }
    }

    /// Append an encoded row group ([`GroupEncoder::encode`] of this table's encoder) to the file, after
    /// the ones appended before it.
    pub fn append(&mut self, group: EncodedGroup) -> Result<(), UserError> {
        let target = &self.target;
        let mut row_group = self
            .writer
            .next_row_group()
            .map_err(|e| fail_at(target, &e))?;
        for (bytes, close) in group.columns {
            row_group
                .append_column(&bytes, close)
                .map_err(|e| fail_at(target, &e))?;
        }
        row_group.close().map_err(|e| fail_at(target, &e))?;
        // What the file has so far goes to disk while the next chunks are evaluated.
        self.pending.sync_behind();
        Ok(())
    }

    /// Write the footer, flush, and rename the file over the target.
    pub fn finish(self) -> Result<(), UserError> {
        let Self {
            target,
            writer,
            pending,
            ..
        } = self;
        let buffered = writer.into_inner().map_err(|e| fail_at(&target, &e))?;
        let file = buffered
            .into_inner()
            .map_err(|e| fail_at(&target, &e.into_error()))?;
        drop(file);
        pending.commit(&target)
    }
}

/// A table's row-group encoding: its schema and properties, without the file.
#[derive(Clone)]
pub struct GroupEncoder {
    target: PathBuf,
    kinds: Vec<Kind>,
    names: Vec<String>,
    schema: SchemaDescPtr,
    props: WriterPropertiesPtr,
    plain_text: WriterPropertiesPtr,
}

/// A row group encoded and compressed in memory, column by column, ready for [`TableWriter::append`].
pub struct EncodedGroup {
    columns: Vec<(Bytes, ColumnCloseResult)>,
}

impl GroupEncoder {
    /// Encode one chunk as a row group: `columns` in the fields' order and kinds, all of one length;
    /// `None` for an empty chunk (nothing to write).
    pub fn encode(&self, columns: &[Cells]) -> Result<Option<EncodedGroup>, UserError> {
        if columns.len() != self.kinds.len() {
            return Err(UserError(format!(
                "internal: {} columns given for the {} of {}",
                columns.len(),
                self.kinds.len(),
                self.target.display()
            )));
        }
        let rows = columns.first().map_or(0, Cells::len);
        for ((c, &kind), name) in columns.iter().zip(&self.kinds).zip(&self.names) {
            if c.kind() != kind || c.len() != rows {
                return Err(UserError(format!(
                    "internal: column {name:?} of {}: {} {:?} cells given, expected {rows} {kind:?}",
                    self.target.display(),
                    c.len(),
                    c.kind()
                )));
            }
        }
        if rows == 0 {
            return Ok(None);
        }
        // Each column is encoded and compressed into memory on its own thread, then the chunks are
        // appended in order: the file is the same whatever the thread count. The definition levels of
        // a column without nulls, made once for all of them.
        let all_given = vec![1; rows];
        let columns = columns
            .par_iter()
            .enumerate()
            .map(|(j, cells)| {
                let props = match repeats(cells) {
                    Some(false) => &self.plain_text,
                    _ => &self.props,
                };
                encode(cells, &all_given, self.schema.column(j), props.clone())
            })
            .collect::<parquet::errors::Result<Vec<_>>>()
            .map_err(|e| fail_at(&self.target, &e))?;
        Ok(Some(EncodedGroup { columns }))
    }
}

/// Cells sampled by [`repeats`].
const SAMPLE: usize = 1024;

/// Whether a text column's cells repeat enough for a dictionary to pay (`None` for other columns): a
/// dictionary of cells that are nearly all distinct (names, identifiers) stores every cell once in it
/// and once more as an index, and costs a hash of every cell. Decided per chunk from its first
/// [`SAMPLE`] cells: a dictionary where at most nine in ten of them are distinct.
fn repeats(cells: &Cells) -> Option<bool> {
    let sample: Vec<&[u8]> = match cells {
        Cells::Text(v) => v
            .iter()
            .filter(|s| !s.is_empty())
            .take(SAMPLE)
            .map(|s| s.as_bytes())
            .collect(),
        Cells::Utf8(v, _) => v.iter().take(SAMPLE).map(|s| s.data()).collect(),
        _ => return None,
    };
    let distinct = sample
        .iter()
        .collect::<std::collections::HashSet<_>>()
        .len();
    Some(10 * distinct <= 9 * sample.len())
}

/// The error of writing `target`.
fn fail_at(target: &Path, e: &dyn std::fmt::Display) -> UserError {
    UserError(format!("cannot write {}: {e}", target.display()))
}

/// One column chunk encoded and compressed into memory: its bytes and what the row group needs to
/// append them. `all_given` holds a definition level `1` (a value) per row.
fn encode(
    cells: &Cells,
    all_given: &[i16],
    descr: ColumnDescPtr,
    props: WriterPropertiesPtr,
) -> parquet::errors::Result<(Bytes, ColumnCloseResult)> {
    // Room for the chunk as encoded (compression does not grow these pages by more than the slack), so
    // that the buffer is not grown and copied page after page.
    let mut sink = TrackedWrite::new(Vec::with_capacity(encoded_size(cells) + (64 << 10)));
    let close = {
        let pages = Box::new(SnappyPages::new(SerializedPageWriter::new(&mut sink)));
        let mut writer = get_column_writer(descr, props, pages);
        let mut def: Vec<i16> = Vec::with_capacity(cells.len());
        match (cells, &mut writer) {
            (Cells::Real(v), ColumnWriter::DoubleColumnWriter(w))
                if !v.iter().any(|x| x.is_nan()) =>
            {
                // No null: the values as they are, without a copy.
                w.write_batch(v, Some(all_given), None)?;
            }
            (Cells::Real(v), ColumnWriter::DoubleColumnWriter(w)) => {
                let mut values = Vec::with_capacity(v.len());
                for &x in *v {
                    let given = !x.is_nan();
                    def.push(i16::from(given));
                    if given {
                        values.push(x);
                    }
                }
                w.write_batch(&values, Some(&def), None)?;
            }
            (Cells::RealLevels(v, levels), ColumnWriter::DoubleColumnWriter(w)) => {
                w.write_batch(v, Some(levels), None)?;
            }
            (Cells::FlagLevels(v, levels), ColumnWriter::BoolColumnWriter(w)) => {
                w.write_batch(v, Some(levels), None)?;
            }
            (Cells::Reals(r), ColumnWriter::DoubleColumnWriter(w)) => match &r.given {
                // Every row given: the values as they are, without a copy.
                None => {
                    w.write_batch(&r.values, Some(all_given), None)?;
                }
                Some(given) => {
                    let values: Vec<f64> = r
                        .values
                        .iter()
                        .zip(given)
                        .filter_map(|(&x, &g)| g.then_some(x))
                        .collect();
                    def.extend(given.iter().map(|&g| i16::from(g)));
                    w.write_batch(&values, Some(&def), None)?;
                }
            },
            (Cells::Flag(v), ColumnWriter::BoolColumnWriter(w)) => {
                let mut values = Vec::with_capacity(v.len());
                for &x in *v {
                    let given = !x.is_nan();
                    def.push(i16::from(given));
                    if given {
                        values.push(x != 0.0);
                    }
                }
                w.write_batch(&values, Some(&def), None)?;
            }
            (Cells::Integer(v), ColumnWriter::Int64ColumnWriter(w)) => {
                let values: Vec<i64> = v.iter().flatten().copied().collect();
                def.extend(v.iter().map(|x| i16::from(x.is_some())));
                w.write_batch(&values, Some(&def), None)?;
            }
            (Cells::Status(v), ColumnWriter::ByteArrayColumnWriter(w)) => {
                // The names' static bytes: a cell's copy is a pointer, without the reference
                // counting of a shared buffer.
                let names: Vec<ByteArray> = Status::ALL
                    .iter()
                    .map(|s| ByteArray::from(Bytes::from_static(s.name().as_bytes())))
                    .collect();
                let values: Vec<ByteArray> = v
                    .iter()
                    .map(|s| names[usize::from(s.code())].clone())
                    .collect();
                w.write_batch(&values, Some(all_given), None)?;
            }
            (Cells::Text(v), ColumnWriter::ByteArrayColumnWriter(w)) => {
                let mut values = Vec::with_capacity(v.len());
                for s in *v {
                    def.push(i16::from(!s.is_empty()));
                    if !s.is_empty() {
                        values.push(ByteArray::from(*s));
                    }
                }
                w.write_batch(&values, Some(&def), None)?;
            }
            (Cells::Utf8(v, levels), ColumnWriter::ByteArrayColumnWriter(w))
                if v.iter().all(|s| !s.data().is_empty()) =>
            {
                // No empty cell: the cells and levels as they are, without a copy.
                w.write_batch(v, Some(levels), None)?;
            }
            (Cells::Utf8(v, levels), ColumnWriter::ByteArrayColumnWriter(w)) => {
                // An empty cell is null.
                let mut values = Vec::with_capacity(v.len());
                let mut cells = v.iter();
                for &level in *levels {
                    let cell = (level > 0)
                        .then(|| cells.next())
                        .flatten()
                        .filter(|s| !s.data().is_empty());
                    def.push(i16::from(cell.is_some()));
                    if let Some(s) = cell {
                        values.push(s.clone());
                    }
                }
                w.write_batch(&values, Some(&def), None)?;
            }
            _ => {
                return Err(parquet::errors::ParquetError::General(format!(
                    "internal: {:?} cells for a {} column",
                    cells.kind(),
                    writer_type(&writer)
                )))
            }
        }
        let mut close = writer.close()?;
        close.metadata = snappy_metadata(close.metadata)?;
        close
    };
    Ok((Bytes::from(sink.into_inner()?), close))
}

/// The PLAIN size of `cells`' values in bytes (a text cell with its 4-byte length), an upper bound of a
/// chunk's encoded size but for the pages' headers and levels.
fn encoded_size(cells: &Cells) -> usize {
    let n = cells.len();
    match cells {
        Cells::Real(_) | Cells::Reals(_) | Cells::RealLevels(..) | Cells::Integer(_) => 8 * n,
        Cells::Flag(_) | Cells::FlagLevels(..) => n.div_ceil(8),
        Cells::Status(_) => n,
        Cells::Text(v) => v.iter().map(|s| s.len() + 4).sum(),
        Cells::Utf8(v, _) => v.iter().map(|s| s.len() + 4).sum(),
    }
}

/// The physical type a column writer writes, for messages.
fn writer_type(w: &ColumnWriter) -> &'static str {
    match w {
        ColumnWriter::BoolColumnWriter(_) => "BOOLEAN",
        ColumnWriter::DoubleColumnWriter(_) => "DOUBLE",
        ColumnWriter::Int64ColumnWriter(_) => "INT64",
        ColumnWriter::ByteArrayColumnWriter(_) => "BYTE_ARRAY",
        _ => "other",
    }
}
