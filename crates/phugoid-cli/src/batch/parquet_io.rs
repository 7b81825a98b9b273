//! The Parquet side of `phugoid batch`: a source reading a Parquet table chunk by chunk ([`Chunks`]:
//! numbers as numbers, string columns as text, nulls as empty cells) and a sink encoding each chunk as a
//! row group of a Parquet table (appended by the table's writer) (the input columns in their types, CSV input columns as text, then the
//! results as float64 and booleans).

use super::csv_io::CsvRows;
use super::evaluate::{
    reports_eigenvalue, result_columns, CaseValues, Evaluated, Rows, ValueColumn,
};
use super::header::Header;
use super::{Append, Sink, Source};
use crate::parquet::{
    Cells, Chunks, EncodedGroup, Field, GroupEncoder, Kind, Reals, TableReader, TableWriter, Utf8,
    Values,
};
use crate::UserError;
use parquet::data_type::ByteArray;
use phugoid_core::{Method, Model};
use rayon::prelude::*;
use std::borrow::Cow;
use std::path::Path;

/// A Parquet table read chunk by chunk.
pub struct ParquetSource {
    chunks: Chunks,
    header: Header,
    /// The file's size and rows, to tell the progress in bytes.
    bytes: u64,
    rows: usize,
}

impl ParquetSource {
    /// Open `path` (`file` names it in messages) and check its columns as a CSV header is checked.
    pub fn open(path: &Path, file: &str) -> Result<Self, UserError> {
        let table = TableReader::open(path)?;
        let header = Header::new(table.names(), &format!("{file}: schema"))?;
        let bytes = std::fs::metadata(path).map_or(0, |m| m.len());
        let rows = table.rows();
        Ok(Self {
            chunks: table.into_chunks(),
            header,
            bytes,
            rows,
        })
    }

    /// How the columns are used.
    pub fn header(&self) -> &Header {
        &self.header
    }

    /// The kind each input column keeps in a Parquet output.
    pub fn kinds(&self) -> Vec<Kind> {
        self.chunks.table().kinds()
    }
}

impl Source for ParquetSource {
    type Rows = ParquetRows;

    fn next_chunk(&mut self, max_rows: usize) -> Result<Option<ParquetRows>, UserError> {
        let first_row = self.chunks.rows_read();
        Ok(self
            .chunks
            .next_chunk(max_rows)?
            .map(|columns| ParquetRows { columns, first_row }))
    }

    fn position(&self) -> u64 {
        if self.rows == 0 {
            return self.bytes;
        }
        (self.bytes as f64 * self.chunks.rows_read() as f64 / self.rows as f64) as u64
    }
}

/// A chunk of a Parquet table: one [`Values`] per column.
pub struct ParquetRows {
    /// The cells, by column.
    pub columns: Vec<Values>,
    /// The row of the file the chunk starts at (0-based).
    first_row: usize,
}

impl ParquetRows {
    /// The value of case column `column` at row `i`: numbers as they are, text read as a CSV cell is,
    /// null not given; a boolean column is no number.
    fn value(&self, header: &Header, column: usize, i: usize) -> Result<Option<f64>, String> {
        match &self.columns[column] {
            Values::Text(v) => {
                header.number_of_text(column, v[i].as_ref().map_or("", Utf8::as_str))
            }
            Values::Flag(v) => match v[i] {
                None => Ok(None),
                Some(b) => Err(header.boolean_error(column, b)),
            },
            numbers => Ok(numbers.number(i)),
        }
    }
}

impl Rows for ParquetRows {
    fn len(&self) -> usize {
        self.columns.first().map_or(0, Values::len)
    }

    /// The row's number in the file, 1-based (messages say `row N`).
    fn line(&self, i: usize) -> u64 {
        (self.first_row + i + 1) as u64
    }

    fn models(&self, header: &Header) -> Vec<Result<Model, String>> {
        (0..self.len())
            .into_par_iter()
            .map(|i| header.model_of(|column| self.value(header, column, i)))
            .collect()
    }

    /// Number columns as they are (no text, no cell by cell reading); other columns cell by cell as
    /// [`Rows::models`] reads them.
    fn case_values(&self, header: &Header) -> CaseValues<'_> {
        let cases = header.case_columns();
        CaseValues::by_column(cases.len(), vec![None; self.len()], |j| {
            let c = cases[j];
            match &self.columns[c] {
                Values::Real(v) => (
                    ValueColumn {
                        values: Cow::Borrowed(&v.values),
                        given: v.given.as_deref().map(Cow::Borrowed),
                    },
                    Vec::new(),
                ),
                other => ValueColumn::collect((0..other.len()).map(|i| self.value(header, c, i))),
            }
        })
    }
}

/// The output table as Parquet: the input columns, then `<method>_re`, `<method>_im` (float64) per method
/// and the exact solution's two flags (booleans), one row group per chunk, encoded here and appended to
/// the file by its [`TableWriter`].
pub struct ParquetSink {
    encoder: GroupEncoder,
    /// The number of input columns.
    inputs: usize,
}

impl ParquetSink {
    /// Start the table at `path`: input columns `header.names` stored as `kinds` (text for a CSV input),
    /// then the results of `methods`; the metadata names the input `file`. The writer appends the
    /// encoded chunks and finishes the file ([`TableWriter::finish`]).
    pub fn create(
        path: &Path,
        header: &Header,
        kinds: &[Kind],
        methods: &[Method],
        file: &str,
    ) -> Result<(Self, TableWriter), UserError> {
        let mut fields: Vec<Field> = header
            .names
            .iter()
            .zip(kinds)
            .map(|(n, &k)| Field::new(n.clone(), k, "", "input column, carried through"))
            .collect();
        fields.extend(result_columns(methods).into_iter().map(|c| {
            let kind = if c.flag { Kind::Flag } else { Kind::Real };
            Field::new(c.name, kind, c.unit, &c.description)
        }));
        let header_lines = vec![
            format!("phugoid batch of {file}"),
            "eigenvalues per unit dimensionless time tau = 2 V0 t / cbar (Eq. 3)".to_string(),
        ];
        let writer = TableWriter::create(path, &fields, &header_lines)?;
        let sink = Self {
            encoder: writer.encoder(),
            inputs: header.names.len(),
        };
        Ok((sink, writer))
    }

    /// Encode a chunk: `input` holds its input columns, then the results follow: each method's
    /// eigenvalue where [`Evaluated::eigenvalue`] reports one (null elsewhere), the flags where
    /// [`Evaluated::exact_flags`] does, built as the column writer takes them (the given values and
    /// each row's definition level), the columns in parallel.
    fn encode_evaluated<R: Sync>(
        &self,
        chunk: &Evaluated<R>,
        input: Vec<Cells>,
    ) -> Result<Option<EncodedGroup>, UserError> {
        let n = chunk.good.len();
        let exact = chunk.exact()?;
        // Row by row by the rule of [`Evaluated::eigenvalue`] ([`reports_eigenvalue`]), over the columns'
        // slices; a NaN is null as in the CSV output's empty cell (a reported eigenvalue is finite: this
        // keeps the rule of [`Cells::Real`] without relying on it).
        let part = |c: usize| {
            let mc = &chunk.results[c / 2];
            let source = if c.is_multiple_of(2) { &mc.re } else { &mc.im };
            let mut levels = Vec::with_capacity(n);
            // Every value stored, the next one over it unless given: no branch on a row's status.
            let mut values = vec![0.0; n];
            let mut given_count = 0;
            for ((&good, &status), &x) in chunk.good.iter().zip(&mc.status).zip(source) {
                let given = reports_eigenvalue(good, status) & !x.is_nan();
                levels.push(i16::from(given));
                values[given_count] = x;
                given_count += usize::from(given);
            }
            values.truncate(given_count);
            (values, levels)
        };
        let results: Vec<(Vec<f64>, Vec<i16>)> = (0..2 * chunk.results.len())
            .into_par_iter()
            .map(part)
            .collect();
        let mut flag_levels = Vec::with_capacity(n);
        let (mut oscillatory, mut divergent) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for i in 0..n {
            let flags = chunk.exact_flags(exact, i);
            flag_levels.push(i16::from(flags.is_some()));
            if let Some((o, d)) = flags {
                oscillatory.push(o);
                divergent.push(d);
            }
        }
        let mut cells = input;
        cells.extend(
            results
                .iter()
                .map(|(v, levels)| Cells::RealLevels(v, levels)),
        );
        cells.push(Cells::FlagLevels(&oscillatory, &flag_levels));
        cells.push(Cells::FlagLevels(&divergent, &flag_levels));
        self.encoder.encode(&cells)
    }
}

impl Append<Option<EncodedGroup>> for TableWriter {
    fn append(&mut self, group: Option<EncodedGroup>) -> Result<(), UserError> {
        group.map_or(Ok(()), |g| TableWriter::append(self, g))
    }
}

impl Sink<CsvRows> for ParquetSink {
    type Encoded = Option<EncodedGroup>;

    fn encode(&self, chunk: Evaluated<CsvRows>) -> Result<Option<EncodedGroup>, UserError> {
        let records = &chunk.rows.records;
        // A short record (a bad row kept by --skip-bad) has empty cells past its end.
        let text: Vec<Vec<&str>> = (0..self.inputs)
            .map(|j| records.iter().map(|r| r.get(j).unwrap_or("")).collect())
            .collect();
        let input = text.iter().map(|c| Cells::Text(c)).collect();
        self.encode_evaluated(&chunk, input)
    }
}

/// An input column of a Parquet table as the writer takes it.
enum Input {
    /// Reals with their nulls (a NaN cell stays NaN).
    Real(Reals),
    /// Flags (1, 0, NaN for null).
    Flag(Vec<f64>),
    Integer(Vec<Option<i64>>),
    /// The cells that are not null, moved out of the chunk, and each row's definition level.
    Text(Vec<ByteArray>, Vec<i16>),
}

impl Input {
    fn of(values: Values) -> Self {
        match values {
            Values::Real(v) => Input::Real(v),
            Values::Flag(v) => Input::Flag(
                v.iter()
                    .map(|x| x.map_or(f64::NAN, |b| if b { 1.0 } else { 0.0 }))
                    .collect(),
            ),
            Values::Integer(v) => Input::Integer(v),
            Values::Text(v) => {
                let mut levels = Vec::with_capacity(v.len());
                let mut cells = Vec::with_capacity(v.len());
                for cell in v {
                    levels.push(i16::from(cell.is_some()));
                    cells.extend(cell.map(Utf8::into_bytes));
                }
                Input::Text(cells, levels)
            }
        }
    }

    fn cells(&self) -> Cells<'_> {
        match self {
            Input::Real(v) => Cells::Reals(v),
            Input::Flag(v) => Cells::Flag(v),
            Input::Integer(v) => Cells::Integer(v),
            Input::Text(v, levels) => Cells::Utf8(v, levels),
        }
    }
}

impl Sink<ParquetRows> for ParquetSink {
    type Encoded = Option<EncodedGroup>;

    /// The chunk's input columns are moved into the writer's cells (a text cell without a new
    /// reference to its shared buffer).
    fn encode(&self, mut chunk: Evaluated<ParquetRows>) -> Result<Option<EncodedGroup>, UserError> {
        let columns = std::mem::take(&mut chunk.rows.columns);
        let inputs: Vec<Input> = columns.into_par_iter().map(Input::of).collect();
        let cells = inputs.iter().map(Input::cells).collect();
        self.encode_evaluated(&chunk, cells)
    }
}
