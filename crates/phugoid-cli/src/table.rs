//! Result tables as text, shared by `phugoid sweep` and `phugoid batch`: the CSV dialect (the `csv` crate's
//! quoting), the text of a number and of a flag, and rows formatted in parallel blocks then written in
//! order, so that the text never depends on the thread count.

use crate::UserError;
use rayon::prelude::*;
use std::io::Write;

/// Rows per block formatted in parallel before the blocks are written in order.
const BLOCK: usize = 4096;

/// A real value as the shortest text that reads back to the same double.
pub fn number(buf: &mut ryu::Buffer, v: f64) -> &str {
    buf.format(v)
}

/// A flag as `true` or `false`.
pub fn flag(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

/// One CSV record (a header row), fields quoted where the CSV rules need it.
pub fn write_record<I, T>(w: &mut dyn Write, fields: I) -> Result<(), UserError>
where
    I: IntoIterator<Item = T>,
    T: AsRef<[u8]>,
{
    let mut csv = csv::Writer::from_writer(Vec::new());
    csv.write_record(fields)?;
    w.write_all(&csv.into_inner().map_err(|e| UserError(e.to_string()))?)?;
    Ok(())
}

/// CSV rows `0..rows`: `row(out, buf, i)` writes the fields of row `i` (`buf` formats its numbers), the record
/// is ended here. Blocks of rows are formatted in parallel into memory ([`format_rows`]), then written to `w`
/// in order.
pub fn write_rows<F>(w: &mut dyn Write, rows: usize, row: F) -> Result<(), UserError>
where
    F: Fn(&mut csv::Writer<Vec<u8>>, &mut ryu::Buffer, usize) -> Result<(), UserError> + Sync,
{
    for block in format_rows(rows, row)? {
        w.write_all(&block)?;
    }
    Ok(())
}

/// The text of [`write_rows`], in blocks of rows formatted in parallel, in order.
pub fn format_rows<F>(rows: usize, row: F) -> Result<Vec<Vec<u8>>, UserError>
where
    F: Fn(&mut csv::Writer<Vec<u8>>, &mut ryu::Buffer, usize) -> Result<(), UserError> + Sync,
{
    let starts: Vec<usize> = (0..rows).step_by(BLOCK).collect();
    starts
        .par_iter()
        .map(|&start| {
            let end = (start + BLOCK).min(rows);
            let mut buf = ryu::Buffer::new();
            let mut out = csv::Writer::from_writer(Vec::with_capacity(256 * (end - start)));
            for i in start..end {
                row(&mut out, &mut buf, i)?;
                out.write_record(None::<&[u8]>)?;
            }
            out.into_inner().map_err(|e| UserError(e.to_string()))
        })
        .collect()
}

/// Blocks of rows [`write_rows_bounded`] formats at once (on every thread of the pool).
const WINDOW_BLOCKS: usize = 4;

/// One CSV record being appended to a block's text by [`write_rows_bounded`], field by field, with the
/// `csv` crate's dialect: fields separated by commas, a field quoted (its quotes doubled) where it holds a
/// comma, a quote, `\r` or `\n`, a record of one empty field written `""`, records ended by `\n`. The
/// same bytes as [`write_rows`]'s `csv::Writer`, without its per-byte state machine for every number.
pub struct Record<'a> {
    out: &'a mut Vec<u8>,
    buf: &'a mut ryu::Buffer,
    fields: usize,
    start: usize,
}

impl Record<'_> {
    /// A field as it is: text with no byte that needs quoting (a number, a flag, a name).
    fn plain(&mut self, text: &[u8]) {
        if self.fields > 0 {
            self.out.push(b',');
        }
        self.fields += 1;
        self.out.extend_from_slice(text);
    }

    /// A real value as the shortest text that reads back to the same double ([`number`]).
    pub fn number(&mut self, v: f64) {
        let text = self.buf.format(v).as_bytes();
        if self.fields > 0 {
            self.out.push(b',');
        }
        self.fields += 1;
        self.out.extend_from_slice(text);
    }

    /// Any text, quoted where the CSV rules need it.
    pub fn field(&mut self, text: &str) {
        let bytes = text.as_bytes();
        if !bytes
            .iter()
            .any(|b| matches!(b, b',' | b'"' | b'\r' | b'\n'))
        {
            return self.plain(bytes);
        }
        if self.fields > 0 {
            self.out.push(b',');
        }
        self.fields += 1;
        self.out.push(b'"');
        for &b in bytes {
            if b == b'"' {
                self.out.push(b'"');
            }
            self.out.push(b);
        }
        self.out.push(b'"');
    }

    fn end(self) {
        if self.fields == 1 && self.out.len() == self.start {
            self.out.extend_from_slice(b"\"\"");
        }
        self.out.push(b'\n');
    }
}

/// CSV rows `0..rows` as [`write_rows`] writes them (the same bytes), in bounded memory and with the
/// writing hidden behind the formatting: `row(record, i)` appends the fields of row `i`; windows of
/// [`WINDOW_BLOCKS`] blocks are formatted in parallel on rayon's pool while the calling thread writes the
/// window before, so at most two windows' text is held at once, whatever `rows` is.
pub fn write_rows_bounded<F>(w: &mut dyn Write, rows: usize, row: F) -> Result<(), UserError>
where
    F: Fn(&mut Record, usize) + Sync,
{
    let window = BLOCK * WINDOW_BLOCKS;
    let format_block = |start: usize| -> Vec<u8> {
        let end = (start + BLOCK).min(rows);
        let mut buf = ryu::Buffer::new();
        let mut out = Vec::with_capacity(256 * (end - start));
        for i in start..end {
            let begin = out.len();
            let mut record = Record {
                out: &mut out,
                buf: &mut buf,
                fields: 0,
                start: begin,
            };
            row(&mut record, i);
            record.end();
        }
        out
    };
    let format_window = |first: usize| -> Vec<Vec<u8>> {
        (first..(first + window).min(rows))
            .step_by(BLOCK)
            .collect::<Vec<_>>()
            .par_iter()
            .map(|&start| format_block(start))
            .collect()
    };
    let write_window = |w: &mut dyn Write, blocks: Vec<Vec<u8>>| -> Result<(), UserError> {
        for block in blocks {
            w.write_all(&block)?;
        }
        Ok(())
    };
    let mut pending: Vec<Vec<u8>> = Vec::new();
    for first in (0..rows).step_by(window) {
        let mut next = Vec::new();
        // (In place: the writer stays on this thread; the formatting goes to the pool.)
        let written = rayon::in_place_scope(|s| {
            s.spawn(|_| next = format_window(first));
            write_window(w, std::mem::take(&mut pending))
        });
        written?;
        pending = next;
    }
    write_window(w, pending)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rows of numbers, empty cells, flags and text that needs quoting, longer than a window.
    fn field(i: usize, j: usize) -> Option<String> {
        match (i + 3 * j) % 7 {
            0 => None,
            1 => Some(format!("{}", (i as f64 + 0.1) * 1e-7 * (j as f64 - 2.5))),
            2 => Some(flag(i.is_multiple_of(2)).to_string()),
            3 => Some(format!("a,\"b\"\n{i}")),
            4 => Some("c\rd".to_string()),
            _ => Some(format!("oscillatory_{j}")),
        }
    }

    #[test]
    fn bounded_rows_are_the_csv_writers_bytes() {
        let rows = BLOCK * WINDOW_BLOCKS * 2 + 17;
        for width in [1, 2, 9] {
            let mut a = Vec::new();
            write_rows(&mut a, rows, |out, buf, i| {
                for j in 0..width {
                    if j % 2 == 1 {
                        out.write_field(number(buf, (i as f64) * 0.37 - j as f64))?;
                    }
                    out.write_field(field(i, j).unwrap_or_default())?;
                }
                Ok(())
            })
            .unwrap();
            let mut b = Vec::new();
            write_rows_bounded(&mut b, rows, |record, i| {
                for j in 0..width {
                    if j % 2 == 1 {
                        record.number((i as f64) * 0.37 - j as f64);
                    }
                    record.field(&field(i, j).unwrap_or_default());
                }
            })
            .unwrap();
            assert!(a == b, "width {width}");
            assert!(a.len() > rows);
        }
    }
}
