//! Snappy compression of a column chunk's pages with an encoder and an output buffer kept per thread.
//!
//! The `parquet` crate's own Snappy codec is made anew for every column writer (one per column and row
//! group), allocates the encoder's hash table each time, and grows and zero-fills a fresh output buffer
//! of the worst-case size for every page. Here the column writers write uncompressed pages
//! ([`super::write`] sets no codec), and [`SnappyPages`] compresses each page as it is written, with the
//! same `snap` encoder the crate uses, into a buffer that is zero-filled only when it grows: the same
//! bytes, page header and all (a page header does not name its codec; the column chunk's metadata does,
//! and [`snappy_metadata`] sets it).

use bytes::Bytes;
use parquet::basic::Compression;
use parquet::column::page::{CompressedPage, Page, PageWriteSpec, PageWriter};
use parquet::errors::{ParquetError, Result};
use parquet::file::metadata::ColumnChunkMetaData;
use std::cell::RefCell;

/// The pages of one column chunk, Snappy-compressed, then written by `inner`.
pub struct SnappyPages<W: PageWriter> {
    inner: W,
}

impl<W: PageWriter> SnappyPages<W> {
    /// Compress the pages given to it and hand them to `inner`.
    pub fn new(inner: W) -> Self {
        Self { inner }
    }
}

/// A thread's Snappy encoder and output buffer, reused from page to page.
struct Codec {
    encoder: snap::raw::Encoder,
    out: Vec<u8>,
}

thread_local! {
    static CODEC: RefCell<Codec> = RefCell::new(Codec {
        encoder: snap::raw::Encoder::new(),
        out: Vec::new(),
    });
}

/// `input` Snappy-compressed, as the `parquet` crate's codec compresses a page.
fn compress(input: &[u8]) -> Result<Bytes> {
    CODEC.with(|codec| {
        let mut codec = codec.borrow_mut();
        let Codec { encoder, out } = &mut *codec;
        let room = snap::raw::max_compress_len(input.len());
        if out.len() < room {
            out.resize(room, 0);
        }
        let n = encoder
            .compress(input, &mut out[..room])
            .map_err(|e| ParquetError::External(Box::new(e)))?;
        Ok(Bytes::copy_from_slice(&out[..n]))
    })
}

impl<W: PageWriter> PageWriter for SnappyPages<W> {
    fn write_page(&mut self, page: CompressedPage) -> Result<PageWriteSpec> {
        let uncompressed_size = page.uncompressed_size();
        let compressed = match page.compressed_page() {
            Page::DataPage {
                buf,
                num_values,
                encoding,
                def_level_encoding,
                rep_level_encoding,
                statistics,
            } => Page::DataPage {
                buf: compress(buf)?,
                num_values: *num_values,
                encoding: *encoding,
                def_level_encoding: *def_level_encoding,
                rep_level_encoding: *rep_level_encoding,
                statistics: statistics.clone(),
            },
            Page::DictionaryPage {
                buf,
                num_values,
                encoding,
                is_sorted,
            } => Page::DictionaryPage {
                buf: compress(buf)?,
                num_values: *num_values,
                encoding: *encoding,
                is_sorted: *is_sorted,
            },
            // A version 2 data page records whether it is compressed in its header: the column writer,
            // given no codec, would have said no. The tables here are written as version 1.
            Page::DataPageV2 { .. } => {
                return Err(ParquetError::General(
                    "internal: a version 2 data page given to the Snappy page writer".into(),
                ))
            }
        };
        self.inner
            .write_page(CompressedPage::new(compressed, uncompressed_size))
    }

    fn close(&mut self) -> Result<()> {
        self.inner.close()
    }
}

/// A column chunk's metadata as its column writer made it (no codec), naming Snappy, which compressed
/// its pages ([`SnappyPages`]).
pub fn snappy_metadata(metadata: ColumnChunkMetaData) -> Result<ColumnChunkMetaData> {
    metadata
        .into_builder()
        .set_compression(Compression::SNAPPY)
        .build()
}
