//! The CSV side of `phugoid batch`: a source reading a table chunk by chunk through the `csv` crate's
//! buffered reader (the file is never held whole), and a sink writing each chunk's rows (the input fields
//! as read, then the results), formatted in parallel blocks and written in order.

use super::evaluate::{result_columns, CaseValues, Evaluated, Rows, ValueColumn};
use super::header::Header;
use super::parquet_io::ParquetRows;
use super::{Append, Sink, Source};
use crate::table;
use crate::UserError;
use csv::StringRecord;
use phugoid_core::{Method, Model};
use rayon::prelude::*;
use std::io::{Chain, Cursor, Read, Write};

/// A UTF-8 byte-order mark (spreadsheet exports): not part of the first column's name.
const BOM: &[u8] = b"\xef\xbb\xbf";

/// Whether `input` holds nothing but white space (after a byte-order mark): an empty table. Reads only up to
/// the first other byte.
pub fn is_blank(mut input: impl Read) -> std::io::Result<bool> {
    let mut buf = vec![0u8; 1 << 16];
    let mut start = true;
    loop {
        let n = input.read(&mut buf)?;
        if n == 0 {
            return Ok(true);
        }
        let mut block = &buf[..n];
        // A read shorter than the mark is rare enough (a pipe) to be checked as text, not as a mark.
        if std::mem::take(&mut start) {
            block = block.strip_prefix(BOM).unwrap_or(block);
        }
        if !block.iter().all(u8::is_ascii_whitespace) {
            return Ok(false);
        }
    }
}

/// A CSV table read chunk by chunk: CRLF line ends and a UTF-8 byte-order mark are accepted.
pub struct CsvSource<R: Read> {
    reader: csv::Reader<Chain<Cursor<Vec<u8>>, R>>,
    header: Header,
    file: String,
}

impl<R: Read> CsvSource<R> {
    /// Read the header row of `input` (`file` names it in messages) and check it.
    pub fn new(mut input: R, file: &str) -> Result<Self, UserError> {
        let mut prefix = Vec::with_capacity(BOM.len());
        (&mut input)
            .take(BOM.len() as u64)
            .read_to_end(&mut prefix)
            .map_err(|e| UserError(format!("cannot read {file}: {e}")))?;
        if prefix == BOM {
            prefix.clear();
        }
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .flexible(true)
            .buffer_capacity(1 << 16)
            .from_reader(Cursor::new(prefix).chain(input));
        let head = reader
            .headers()
            .map_err(|e| UserError(format!("{file}: {e}")))?
            .clone();
        let header = Header::new(head.iter(), &format!("{file}: line 1"))?;
        Ok(Self {
            reader,
            header,
            file: file.to_owned(),
        })
    }

    /// How the columns are used.
    pub fn header(&self) -> &Header {
        &self.header
    }
}

impl<R: Read + Send> Source for CsvSource<R> {
    type Rows = CsvRows;

    fn next_chunk(&mut self, max_rows: usize) -> Result<Option<CsvRows>, UserError> {
        let mut records = Vec::with_capacity(max_rows.min(1 << 16));
        let mut lines = Vec::with_capacity(max_rows.min(1 << 16));
        while records.len() < max_rows {
            let mut record = StringRecord::new();
            let more = self.reader.read_record(&mut record).map_err(|e| {
                let at = e
                    .position()
                    .map_or(String::new(), |p| format!(" line {}:", p.line()));
                UserError(format!("{}:{at} {e}", self.file))
            })?;
            if !more {
                break;
            }
            lines.push(record.position().map_or(0, |p| p.line()));
            records.push(record);
        }
        Ok((!records.is_empty()).then_some(CsvRows { records, lines }))
    }

    fn position(&self) -> u64 {
        self.reader.position().byte()
    }
}

/// A chunk of CSV records and the line each starts on.
pub struct CsvRows {
    /// The records as read (carried through to the output).
    pub records: Vec<StringRecord>,
    /// The line of each record in the file (1-based; the header is line 1).
    pub lines: Vec<u64>,
}

impl Rows for CsvRows {
    fn len(&self) -> usize {
        self.records.len()
    }

    fn line(&self, i: usize) -> u64 {
        self.lines[i]
    }

    fn models(&self, header: &Header) -> Vec<Result<Model, String>> {
        self.records
            .par_iter()
            .map(|r| header.model_of_text(r.len(), |i| r.get(i).unwrap_or("")))
            .collect()
    }

    /// The cells parsed column by column; a record of the wrong length is bad for its length alone.
    fn case_values(&self, header: &Header) -> CaseValues<'_> {
        let errors = self
            .records
            .iter()
            .map(|r| header.length_error(r.len()))
            .collect();
        let cases = header.case_columns();
        let width = header.names.len();
        CaseValues::by_column(cases.len(), errors, |j| {
            let c = cases[j];
            ValueColumn::collect(self.records.iter().map(|r| match r.get(c) {
                Some(text) if r.len() == width => header.number_of_text(c, text),
                _ => Ok(None),
            }))
        })
    }
}

/// The output table as CSV: the input columns, then `<method>_re`, `<method>_im` per method and the two
/// flags of the exact solution. A chunk's rows are formatted here, in blocks ([`table::format_rows`]), and
/// written by a [`CsvOut`].
pub struct CsvSink {
    /// The number of input columns.
    inputs: usize,
}

/// Where a CSV output's text goes, in order.
pub struct CsvOut<'w>(&'w mut (dyn Write + Send));

impl CsvSink {
    /// Write the header row of the output into `w`; the rows follow through the [`CsvOut`].
    pub fn new<'w>(
        w: &'w mut (dyn Write + Send),
        header: &Header,
        methods: &[Method],
    ) -> Result<(Self, CsvOut<'w>), UserError> {
        let mut head: Vec<String> = header.names.clone();
        head.extend(result_columns(methods).into_iter().map(|c| c.name));
        table::write_record(w, &head)?;
        let sink = Self {
            inputs: header.names.len(),
        };
        Ok((sink, CsvOut(w)))
    }

    /// Format a chunk's rows: `input(out, i)` writes row `i`'s input fields, then the results follow.
    fn format_evaluated<R: Sync>(
        &self,
        chunk: &Evaluated<R>,
        input: impl Fn(&mut csv::Writer<Vec<u8>>, usize) -> Result<(), UserError> + Sync,
    ) -> Result<Vec<Vec<u8>>, UserError> {
        let exact = chunk.exact()?;
        table::format_rows(chunk.good.len(), |out, buf, i| {
            input(out, i)?;
            for k in 0..chunk.results.len() {
                match chunk.eigenvalue(k, i) {
                    Some((re, im)) => {
                        out.write_field(table::number(buf, re))?;
                        out.write_field(table::number(buf, im))?;
                    }
                    None => {
                        out.write_field("")?;
                        out.write_field("")?;
                    }
                }
            }
            match chunk.exact_flags(exact, i) {
                Some((oscillatory, divergent)) => {
                    out.write_field(table::flag(oscillatory))?;
                    out.write_field(table::flag(divergent))?;
                }
                None => {
                    out.write_field("")?;
                    out.write_field("")?;
                }
            }
            Ok(())
        })
    }
}

impl Append<Vec<Vec<u8>>> for CsvOut<'_> {
    fn append(&mut self, blocks: Vec<Vec<u8>>) -> Result<(), UserError> {
        for block in blocks {
            self.0.write_all(&block)?;
        }
        Ok(())
    }
}

impl Sink<CsvRows> for CsvSink {
    type Encoded = Vec<Vec<u8>>;

    fn encode(&self, chunk: Evaluated<CsvRows>) -> Result<Vec<Vec<u8>>, UserError> {
        let records = &chunk.rows.records;
        let inputs = self.inputs;
        // A record of another length (a bad row kept by --skip-bad) is written with the header's columns,
        // as the Parquet sink does: empty cells past its end, its extra fields left out.
        self.format_evaluated(&chunk, |out, i| {
            for j in 0..inputs {
                out.write_field(records[i].get(j).unwrap_or(""))?;
            }
            Ok(())
        })
    }
}

impl Sink<ParquetRows> for CsvSink {
    type Encoded = Vec<Vec<u8>>;

    fn encode(&self, chunk: Evaluated<ParquetRows>) -> Result<Vec<Vec<u8>>, UserError> {
        let columns = &chunk.rows.columns;
        self.format_evaluated(&chunk, |out, i| {
            for c in columns {
                out.write_field(c.text(i).as_bytes())?;
            }
            Ok(())
        })
    }
}
