//! Reading a flat Parquet table: its column names, then one row group at a time, each column as numbers,
//! flags or text with its nulls (a CSV's empty cells). Any file with flat columns of the common types is
//! read, not only the ones [`super::TableWriter`] writes.

use crate::UserError;
use parquet::basic::{ConvertedType, LogicalType, Type as PhysicalType};
use parquet::column::reader::ColumnReader;
use parquet::data_type::{ByteArray, DataType};
use parquet::file::reader::FileReader;
use parquet::file::serialized_reader::SerializedFileReader;
use parquet::schema::types::ColumnDescriptor;
use std::borrow::Cow;
use std::fs::File;
use std::path::Path;

/// Values read per call of the column reader.
pub(crate) const BATCH: usize = 8192;

/// What a column holds, by its physical and logical types.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ReadKind {
    Real,
    Integer,
    Flag,
    Text,
}

/// The cells of one column in one row group; `None` is null (an empty cell).
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    /// FLOAT or DOUBLE columns, as doubles.
    Real(Reals),
    /// INT32 or INT64 columns.
    Integer(Vec<Option<i64>>),
    /// BOOLEAN columns.
    Flag(Vec<Option<bool>>),
    /// UTF-8 string columns.
    Text(Vec<Option<Utf8>>),
}

/// A real column's cells as the batch's columns and the column writer take them: every row's value and
/// which rows are given (no `Option` per cell).
#[derive(Debug, Clone, PartialEq)]
pub struct Reals {
    /// Per row its value, `0.0` where null.
    pub values: Vec<f64>,
    /// Per row whether it is given (not null); `None` where every row is.
    pub given: Option<Vec<bool>>,
}

impl Reals {
    /// Cells as options, `None` null.
    pub fn from_options(cells: &[Option<f64>]) -> Self {
        Self {
            values: cells.iter().map(|x| x.unwrap_or(0.0)).collect(),
            given: cells
                .contains(&None)
                .then(|| cells.iter().map(Option::is_some).collect()),
        }
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// True when there are no rows.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Row `i`, `None` where null.
    pub fn get(&self, i: usize) -> Option<f64> {
        let given = self.given.as_ref().is_none_or(|g| g[i]);
        given.then(|| self.values[i])
    }

    /// The cells as options, `None` null.
    pub fn to_options(&self) -> Vec<Option<f64>> {
        (0..self.len()).map(|i| self.get(i)).collect()
    }
}

/// A text cell as read: bytes checked to be UTF-8, shared with the buffer they were decoded from (a
/// carried-through column is written back without a copy of its cells).
#[derive(Debug, Clone, PartialEq)]
pub struct Utf8(ByteArray);

impl Utf8 {
    /// Bytes known to be UTF-8, or `None`.
    fn new(bytes: ByteArray) -> Option<Self> {
        std::str::from_utf8(bytes.data())
            .is_ok()
            .then_some(Self(bytes))
    }

    /// The text.
    pub fn as_str(&self) -> &str {
        // Checked when made: the fallback is never taken.
        std::str::from_utf8(self.0.data()).unwrap_or("")
    }

    /// The bytes, as the column writer takes them (a shared reference, not a copy).
    pub fn bytes(&self) -> &ByteArray {
        &self.0
    }

    /// The bytes, as the column writer takes them, moved out (no new reference to the shared buffer).
    pub fn into_bytes(self) -> ByteArray {
        self.0
    }
}

impl From<&str> for Utf8 {
    fn from(s: &str) -> Self {
        Self(ByteArray::from(s))
    }
}

impl Values {
    /// Number of rows.
    pub fn len(&self) -> usize {
        match self {
            Values::Real(v) => v.len(),
            Values::Integer(v) => v.len(),
            Values::Flag(v) => v.len(),
            Values::Text(v) => v.len(),
        }
    }

    /// True when there are no rows.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Row `i` as a number: a real or integer cell; `None` where null (and for a flag or text column).
    pub fn number(&self, i: usize) -> Option<f64> {
        match self {
            Values::Real(v) => v.get(i),
            // Integers beyond 2^53 round as a CSV cell with the same digits would.
            Values::Integer(v) => v[i].map(|x| x as f64),
            Values::Flag(_) | Values::Text(_) => None,
        }
    }

    /// Row `i` as a CSV cell: empty where null, the shortest text that reads back to the same double,
    /// the integer's digits, `true`/`false`, or the text.
    pub fn text(&self, i: usize) -> Cow<'_, str> {
        match self {
            Values::Real(v) => v.get(i).map_or(Cow::Borrowed(""), |x| {
                Cow::Owned(crate::table::number(&mut ryu::Buffer::new(), x).to_owned())
            }),
            Values::Integer(v) => v[i].map_or(Cow::Borrowed(""), |x| Cow::Owned(x.to_string())),
            Values::Flag(v) => Cow::Borrowed(v[i].map_or("", crate::table::flag)),
            Values::Text(v) => Cow::Borrowed(v[i].as_ref().map_or("", Utf8::as_str)),
        }
    }
}

/// An open Parquet table.
pub struct TableReader {
    file: String,
    reader: SerializedFileReader<File>,
    names: Vec<String>,
    kinds: Vec<ReadKind>,
    /// Per column: whether it may hold nulls (definition levels to read).
    optional: Vec<bool>,
}

/// How a column is read, or why it cannot be.
fn read_kind(c: &ColumnDescriptor) -> Result<ReadKind, String> {
    let logical = c.logical_type_ref();
    if matches!(logical, Some(LogicalType::Decimal { .. }))
        || c.converted_type() == ConvertedType::DECIMAL
    {
        return Err("a decimal column".into());
    }
    match c.physical_type() {
        PhysicalType::DOUBLE | PhysicalType::FLOAT => Ok(ReadKind::Real),
        PhysicalType::INT32 | PhysicalType::INT64 => Ok(ReadKind::Integer),
        PhysicalType::BOOLEAN => Ok(ReadKind::Flag),
        PhysicalType::BYTE_ARRAY => Ok(ReadKind::Text),
        other => Err(format!("type {other}")),
    }
}

impl TableReader {
    /// Open `path` and read its schema. A file that is not Parquet, a nested or repeated column, or a
    /// column of another type than numbers, booleans and strings is an error naming the file and column.
    pub fn open(path: &Path) -> Result<Self, UserError> {
        super::guard::guarded(&path.display().to_string(), || Self::read_schema(path))
    }

    /// [`TableReader::open`]'s body.
    fn read_schema(path: &Path) -> Result<Self, UserError> {
        let file_name = path.display().to_string();
        let file =
            File::open(path).map_err(|e| UserError(format!("cannot read {file_name}: {e}")))?;
        let reader = SerializedFileReader::new(file).map_err(|e| {
            UserError(format!(
                "{file_name}: not a readable Parquet file ({e}): expected a Parquet table"
            ))
        })?;
        let schema = reader.metadata().file_metadata().schema_descr_ptr();
        let top = schema.root_schema().get_fields();
        if let Some(nested) = top.iter().find(|f| f.is_group()) {
            return Err(UserError(format!(
                "{file_name}: column {:?} is nested: expected a flat table of numbers, booleans and strings",
                nested.name()
            )));
        }
        let mut names = Vec::with_capacity(schema.num_columns());
        let mut kinds = Vec::with_capacity(schema.num_columns());
        let mut optional = Vec::with_capacity(schema.num_columns());
        for c in schema.columns() {
            let name = c.name().to_string();
            if c.max_rep_level() > 0 {
                return Err(UserError(format!(
                    "{file_name}: column {name:?} is repeated (a list): expected one value per row"
                )));
            }
            let kind = read_kind(c).map_err(|why| {
                UserError(format!(
                    "{file_name}: column {name:?} is {why}: expected numbers (float, double, int32, int64), booleans or strings"
                ))
            })?;
            names.push(name);
            kinds.push(kind);
            optional.push(c.max_def_level() > 0);
        }
        Ok(Self {
            file: file_name,
            reader,
            names,
            kinds,
            optional,
        })
    }

    /// The column names, in file order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// How each column is written back by [`super::TableWriter`] (numbers as float64 or int64, booleans,
    /// strings as text).
    pub fn kinds(&self) -> Vec<super::Kind> {
        self.kinds
            .iter()
            .map(|k| match k {
                ReadKind::Real => super::Kind::Real,
                ReadKind::Integer => super::Kind::Integer,
                ReadKind::Flag => super::Kind::Flag,
                ReadKind::Text => super::Kind::Text,
            })
            .collect()
    }

    /// Number of row groups (each read whole by [`TableReader::row_group`], or in chunks by [`Chunks`]).
    pub fn row_groups(&self) -> usize {
        self.reader.num_row_groups()
    }

    /// Number of rows in the file.
    pub fn rows(&self) -> usize {
        usize::try_from(self.reader.metadata().file_metadata().num_rows()).unwrap_or(0)
    }

    /// The value of key-value metadata `key`, if present.
    pub fn metadata(&self, key: &str) -> Option<&str> {
        self.reader
            .metadata()
            .file_metadata()
            .key_value_metadata()?
            .iter()
            .find(|kv| kv.key == key)?
            .value
            .as_deref()
    }

    /// The cells of row group `index`, one [`Values`] per column in [`TableReader::names`]' order.
    pub fn row_group(&self, index: usize) -> Result<Vec<Values>, UserError> {
        super::guard::guarded(&self.file, || self.read_group(index))
    }

    /// [`TableReader::row_group`]'s body.
    fn read_group(&self, index: usize) -> Result<Vec<Values>, UserError> {
        let (mut readers, rows) = self.open_group(index)?;
        let first_row = (0..index)
            .map(|g| self.reader.metadata().row_group(g).num_rows())
            .sum::<i64>();
        self.read_rows(&mut readers, rows, usize::try_from(first_row).unwrap_or(0))
    }

    /// Read the table a chunk at a time ([`Chunks::next_chunk`]), whatever its row groups' sizes.
    pub fn into_chunks(self) -> Chunks {
        Chunks {
            table: self,
            group: 0,
            readers: Vec::new(),
            left: 0,
            rows_read: 0,
        }
    }

    /// The column readers of row group `index` and its number of rows.
    fn open_group(&self, index: usize) -> Result<(Vec<ColumnReader>, usize), UserError> {
        let fail = |e: &dyn std::fmt::Display| {
            UserError(format!(
                "{}: row group {index}: {e}: expected a readable Parquet file",
                self.file
            ))
        };
        let group = self.reader.get_row_group(index).map_err(|e| fail(&e))?;
        let rows = usize::try_from(group.metadata().num_rows()).map_err(|e| fail(&e))?;
        let readers = (0..self.kinds.len())
            .map(|j| group.get_column_reader(j).map_err(|e| fail(&e)))
            .collect::<Result<Vec<_>, _>>()?;
        Ok((readers, rows))
    }

    /// The next `rows` rows of every column from `readers` (positioned at row `first_row` of the file).
    fn read_rows(
        &self,
        readers: &mut [ColumnReader],
        rows: usize,
        first_row: usize,
    ) -> Result<Vec<Values>, UserError> {
        let mut out = Vec::with_capacity(self.kinds.len());
        for (j, reader) in readers.iter_mut().enumerate() {
            let values = read_values(self.kinds[j], reader, rows, self.optional[j], first_row)
                .map_err(|e| {
                    UserError(format!("{}: column {:?}: {e}", self.file, self.names[j]))
                })?;
            if values.len() != rows {
                return Err(UserError(format!(
                    "{}: column {:?}: {} values for {rows} rows from row {}: expected one per row",
                    self.file,
                    self.names[j],
                    values.len(),
                    first_row + 1
                )));
            }
            out.push(values);
        }
        Ok(out)
    }
}

/// A table read chunk by chunk: memory bounded by a chunk, not by a row group.
pub struct Chunks {
    table: TableReader,
    /// The next row group to open.
    group: usize,
    /// The open row group's column readers, and its rows not yet read.
    readers: Vec<ColumnReader>,
    left: usize,
    rows_read: usize,
}

impl Chunks {
    /// The table being read.
    pub fn table(&self) -> &TableReader {
        &self.table
    }

    /// Rows read so far.
    pub fn rows_read(&self) -> usize {
        self.rows_read
    }

    /// The next rows, at most `max_rows` (and never across a row group), one [`Values`] per column;
    /// `None` at the end of the table.
    pub fn next_chunk(&mut self, max_rows: usize) -> Result<Option<Vec<Values>>, UserError> {
        let file = self.table.file.clone();
        super::guard::guarded(&file, || self.read_chunk(max_rows))
    }

    /// [`Chunks::next_chunk`]'s body.
    fn read_chunk(&mut self, max_rows: usize) -> Result<Option<Vec<Values>>, UserError> {
        while self.left == 0 {
            if self.group >= self.table.row_groups() {
                return Ok(None);
            }
            let (readers, rows) = self.table.open_group(self.group)?;
            self.readers = readers;
            self.left = rows;
            self.group += 1;
        }
        let take = self.left.min(max_rows.max(1));
        let values = self
            .table
            .read_rows(&mut self.readers, take, self.rows_read)?;
        self.left -= take;
        self.rows_read += take;
        Ok(Some(values))
    }
}

/// The next `rows` cells of one column as `kind` (rows numbered from `first_row` in messages).
fn read_values(
    kind: ReadKind,
    reader: &mut ColumnReader,
    rows: usize,
    optional: bool,
    first_row: usize,
) -> Result<Values, String> {
    let err = |e: parquet::errors::ParquetError| e.to_string();
    Ok(match (kind, reader) {
        (ReadKind::Real, ColumnReader::DoubleColumnReader(r)) => {
            let (values, given) = read_dense(r, rows, optional).map_err(err)?;
            Values::Real(Reals { values, given })
        }
        (ReadKind::Real, ColumnReader::FloatColumnReader(r)) => {
            let (values, given) = read_dense(r, rows, optional).map_err(err)?;
            Values::Real(Reals {
                values: values.into_iter().map(f64::from).collect(),
                given,
            })
        }
        (ReadKind::Integer, ColumnReader::Int32ColumnReader(r)) => Values::Integer(
            read_column(r, rows, optional)
                .map_err(err)?
                .into_iter()
                .map(|x| x.map(i64::from))
                .collect(),
        ),
        (ReadKind::Integer, ColumnReader::Int64ColumnReader(r)) => {
            Values::Integer(read_column(r, rows, optional).map_err(err)?)
        }
        (ReadKind::Flag, ColumnReader::BoolColumnReader(r)) => {
            Values::Flag(read_column(r, rows, optional).map_err(err)?)
        }
        (ReadKind::Text, ColumnReader::ByteArrayColumnReader(r)) => {
            let cells = read_column(r, rows, optional).map_err(err)?;
            let mut text = Vec::with_capacity(cells.len());
            for (i, cell) in cells.into_iter().enumerate() {
                text.push(match cell {
                    None => None,
                    Some(b) => Some(Utf8::new(b).ok_or_else(|| {
                        format!(
                            "row {} is not UTF-8 text: expected strings",
                            first_row + i + 1
                        )
                    })?),
                });
            }
            Values::Text(text)
        }
        _ => return Err("the column's type changed: expected one type".into()),
    })
}

/// A column's values, one per row, and which rows are given (`None`: every row).
type Dense<T> = (Vec<T>, Option<Vec<bool>>);

/// The next `rows` rows of one column: every row's value (the default where null) and, where some row
/// is null, which rows are given.
fn read_dense<T: DataType>(
    reader: &mut parquet::column::reader::ColumnReaderImpl<T>,
    rows: usize,
    optional: bool,
) -> parquet::errors::Result<Dense<T::T>>
where
    T::T: Default,
{
    let mut out = Vec::with_capacity(rows);
    let mut given: Option<Vec<bool>> = None;
    let mut def = Vec::with_capacity(BATCH);
    let mut values = Vec::with_capacity(BATCH);
    while out.len() < rows {
        def.clear();
        values.clear();
        let want = BATCH.min(rows - out.len());
        let (records, _, _) = reader.read_records(want, Some(&mut def), None, &mut values)?;
        if records == 0 {
            break;
        }
        let levels = &def[..records.min(def.len())];
        if !optional || (given.is_none() && levels.iter().all(|&d| d > 0)) {
            // Every row given (the common case): the values are the rows.
            out.extend(values.drain(..records.min(values.len())));
            continue;
        }
        let g = given.get_or_insert_with(|| vec![true; out.len()]);
        let mut next = values.drain(..);
        for &d in levels {
            let cell = if d > 0 { next.next() } else { None };
            g.push(cell.is_some());
            out.push(cell.unwrap_or_default());
        }
    }
    Ok((out, given))
}

/// The next `rows` rows of one column, nulls as `None`.
fn read_column<T: DataType>(
    reader: &mut parquet::column::reader::ColumnReaderImpl<T>,
    rows: usize,
    optional: bool,
) -> parquet::errors::Result<Vec<Option<T::T>>>
where
    T::T: Default,
{
    let (values, given) = read_dense(reader, rows, optional)?;
    Ok(match given {
        None => values.into_iter().map(Some).collect(),
        Some(given) => values
            .into_iter()
            .zip(given)
            .map(|(v, g)| g.then_some(v))
            .collect(),
    })
}
