//! The Arrow schema of a table, stored under [`ARROW_SCHEMA_KEY`] in the file's key-value metadata as
//! Arrow's own writers do: an Arrow IPC `Schema` message (a FlatBuffers table, `format/Schema.fbs` and
//! `format/Message.fbs` of the Arrow specification), framed as an encapsulated IPC message and base64
//! encoded. Readers built on Arrow (pyarrow, polars) take a column's Arrow type from it where the Parquet
//! types alone do not say it: here, that a status column is a dictionary-encoded string
//! (`dictionary<values=string, indices=int32>`), as [`Kind::Status`] is written.
//!
//! The message is small and fixed in shape (one `Field` per column, no nesting), so it is built here by
//! a minimal FlatBuffers builder rather than through the `arrow-ipc` crate and the Arrow array crates it
//! depends on. tests/python/test_cli_parquet.py reads it back with pyarrow and polars.

use super::{Field, Kind};

/// The key Arrow's Parquet writers and readers use for the serialized Arrow schema.
pub const ARROW_SCHEMA_KEY: &str = "ARROW:schema";

/// The `Type` union's member numbers (`union Type` of Schema.fbs, `NONE` = 0).
mod type_id {
    pub const INT: u8 = 2;
    pub const FLOATING_POINT: u8 = 3;
    pub const UTF8: u8 = 5;
    pub const BOOL: u8 = 6;
}

/// `MetadataVersion.V5` (Schema.fbs: V1 = 0 ... V5 = 4), the current IPC format.
const METADATA_V5: i16 = 4;
/// `MessageHeader.Schema` (Message.fbs: `NONE` = 0, `Schema` = 1).
const HEADER_SCHEMA: u8 = 1;
/// `Precision.DOUBLE` (Schema.fbs: HALF, SINGLE, DOUBLE).
const PRECISION_DOUBLE: i16 = 2;

/// The base64 text of the Arrow IPC schema message describing `fields`, with `metadata` (key, value) as
/// the schema's own metadata: Arrow readers show that, not the file's key-value metadata, when this entry
/// is present, so the file's other entries are repeated in it.
pub fn encoded(fields: &[Field], metadata: &[(&str, &str)]) -> String {
    base64(&ipc_message(&schema_message(fields, metadata)))
}

/// The FlatBuffers `Message` whose header is the `Schema` of `fields`: every field nullable (the
/// Parquet columns are OPTIONAL), without children, statuses dictionary-encoded with int32 indices;
/// `metadata` its `custom_metadata`.
fn schema_message(fields: &[Field], metadata: &[(&str, &str)]) -> Vec<u8> {
    let mut b = Builder::default();
    let pairs: Vec<Ref> = metadata
        .iter()
        .map(|(k, v)| {
            let (k, v) = (b.string(k), b.string(v));
            b.table(&[(0, Slot::Offset(k)), (1, Slot::Offset(v))])
        })
        .collect();
    let custom_metadata = b.offsets(&pairs);
    let mut dictionary_id = 0i64;
    let mut refs = Vec::with_capacity(fields.len());
    for f in fields {
        let name = b.string(&f.name);
        let (kind, ty) = match f.kind {
            Kind::Real => (
                type_id::FLOATING_POINT,
                b.table(&[(0, Slot::I16(PRECISION_DOUBLE))]),
            ),
            Kind::Integer => (type_id::INT, int_type(&mut b, 64)),
            Kind::Flag => (type_id::BOOL, b.table(&[])),
            Kind::Status | Kind::Text => (type_id::UTF8, b.table(&[])),
        };
        let dictionary = (f.kind == Kind::Status).then(|| {
            let index = int_type(&mut b, 32);
            let d = b.table(&[
                (0, Slot::I64(dictionary_id)),
                (1, Slot::Offset(index)),
                (2, Slot::U8(0)),
            ]);
            dictionary_id += 1;
            d
        });
        // Arrow's C++ reader requires the children vector, empty for a flat column.
        let children = b.offsets(&[]);
        let mut slots = vec![
            (0, Slot::Offset(name)),
            (1, Slot::U8(1)),
            (2, Slot::U8(kind)),
            (3, Slot::Offset(ty)),
            (5, Slot::Offset(children)),
        ];
        if let Some(d) = dictionary {
            slots.push((4, Slot::Offset(d)));
        }
        refs.push(b.table(&slots));
    }
    let fields = b.offsets(&refs);
    // Endianness Little (0) is the default and left out, as Arrow's writers do.
    let schema = b.table(&[
        (1, Slot::Offset(fields)),
        (2, Slot::Offset(custom_metadata)),
    ]);
    let message = b.table(&[
        (0, Slot::I16(METADATA_V5)),
        (1, Slot::U8(HEADER_SCHEMA)),
        (2, Slot::Offset(schema)),
        (3, Slot::I64(0)),
    ]);
    b.finish(message)
}

/// An `Int` type table: `bit_width` bits, signed.
fn int_type(b: &mut Builder, bit_width: i32) -> Ref {
    b.table(&[(0, Slot::I32(bit_width)), (1, Slot::U8(1))])
}

/// An encapsulated IPC message without body: the continuation marker `0xFFFFFFFF`, the metadata's length
/// (a multiple of 8), the metadata padded to it.
fn ipc_message(flatbuffer: &[u8]) -> Vec<u8> {
    let padded = flatbuffer.len().div_ceil(8) * 8;
    let mut out = Vec::with_capacity(8 + padded);
    out.extend_from_slice(&[0xff; 4]);
    out.extend_from_slice(&(padded as u32).to_le_bytes());
    out.extend_from_slice(flatbuffer);
    out.resize(8 + padded, 0);
    out
}

/// Standard base64 (RFC 4648, section 4) with `=` padding.
fn base64(bytes: &[u8]) -> String {
    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for group in bytes.chunks(3) {
        let n = group
            .iter()
            .enumerate()
            .fold(0u32, |n, (i, &b)| n | u32::from(b) << (16 - 8 * i));
        for i in 0..4 {
            if i <= group.len() {
                out.push(char::from(ALPHABET[(n >> (18 - 6 * i)) as usize & 63]));
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// An object already in the buffer: its distance from the buffer's end.
#[derive(Debug, Clone, Copy)]
struct Ref(usize);

/// A table field's value.
#[derive(Debug, Clone, Copy)]
enum Slot {
    U8(u8),
    I16(i16),
    I32(i32),
    I64(i64),
    /// A reference to an object built before the table.
    Offset(Ref),
}

/// A FlatBuffers builder: objects are added back to front (children before the tables that refer to
/// them, so every unsigned offset points forward), each aligned relative to the buffer's end, which
/// [`Builder::finish`] pads to the largest alignment used. The bytes are kept reversed until then.
#[derive(Default)]
struct Builder {
    reversed: Vec<u8>,
    max_align: usize,
}

impl Builder {
    /// Bytes written so far (the distance of the last object from the end).
    fn len(&self) -> usize {
        self.reversed.len()
    }

    /// Prepend `bytes` (in their final order).
    fn push(&mut self, bytes: &[u8]) {
        self.reversed.extend(bytes.iter().rev());
    }

    /// Pad so that `align` divides the length once `extra` more bytes are prepended.
    fn prep(&mut self, align: usize, extra: usize) {
        self.max_align = self.max_align.max(align);
        let pad = (align - (self.len() + extra) % align) % align;
        self.reversed.resize(self.len() + pad, 0);
    }

    /// Prepend an unsigned offset to `target`, relative to the offset's own position.
    fn offset(&mut self, target: Ref) {
        self.prep(4, 0);
        let distance = (self.len() + 4 - target.0) as u32;
        self.push(&distance.to_le_bytes());
    }

    /// A string: its length, its UTF-8 bytes, a terminating zero.
    fn string(&mut self, s: &str) -> Ref {
        self.prep(4, s.len() + 1);
        self.push(&[0]);
        self.push(s.as_bytes());
        self.push(&(s.len() as u32).to_le_bytes());
        Ref(self.len())
    }

    /// A vector of references (to tables).
    fn offsets(&mut self, items: &[Ref]) -> Ref {
        self.prep(4, 4 * items.len());
        for &r in items.iter().rev() {
            self.offset(r);
        }
        self.push(&(items.len() as u32).to_le_bytes());
        Ref(self.len())
    }

    /// A table of `slots` (field number, value), and its vtable just before it.
    fn table(&mut self, slots: &[(u16, Slot)]) -> Ref {
        let start = self.len();
        let mut at = Vec::with_capacity(slots.len());
        for &(id, value) in slots {
            match value {
                Slot::U8(v) => self.push(&[v]),
                Slot::I16(v) => {
                    self.prep(2, 0);
                    self.push(&v.to_le_bytes());
                }
                Slot::I32(v) => {
                    self.prep(4, 0);
                    self.push(&v.to_le_bytes());
                }
                Slot::I64(v) => {
                    self.prep(8, 0);
                    self.push(&v.to_le_bytes());
                }
                Slot::Offset(r) => self.offset(r),
            }
            at.push((id, self.len()));
        }
        // The table starts with the signed offset to its vtable, filled in below.
        self.prep(4, 0);
        self.push(&[0; 4]);
        let table = self.len();
        let n = slots
            .iter()
            .map(|&(id, _)| usize::from(id) + 1)
            .max()
            .unwrap_or(0);
        let mut entries = vec![0u16; n];
        for (id, pos) in at {
            entries[usize::from(id)] = (table - pos) as u16;
        }
        for e in entries.iter().rev() {
            self.push(&e.to_le_bytes());
        }
        self.push(&((table - start) as u16).to_le_bytes());
        self.push(&((4 + 2 * n) as u16).to_le_bytes());
        // The vtable lies before the table: the table's address minus this offset.
        let to_vtable = (self.len() - table) as i32;
        for (k, b) in to_vtable.to_le_bytes().iter().enumerate() {
            self.reversed[table - 1 - k] = *b;
        }
        Ref(table)
    }

    /// The finished buffer: the root offset to `root`, then the objects.
    fn finish(mut self, root: Ref) -> Vec<u8> {
        self.prep(self.max_align.max(4), 4);
        self.offset(root);
        self.reversed.reverse();
        self.reversed
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_matches_the_rfc_4648_test_vectors() {
        // RFC 4648, section 10.
        for (plain, encoded) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(plain.as_bytes()), encoded, "{plain:?}");
        }
        assert_eq!(base64(&[0xff, 0xfe, 0x00]), "//4A");
    }

    #[test]
    fn the_message_is_framed_and_its_root_and_vtables_are_in_bounds() {
        let fields = [
            Field::new("x", Kind::Real, "m", ""),
            Field::new("s", Kind::Status, "-", ""),
        ];
        let fb = schema_message(&fields, &[("k", "v")]);
        assert_eq!(fb.len() % 8, 0);
        let framed = ipc_message(&fb);
        assert_eq!(framed[..4], [0xff; 4]);
        assert_eq!(
            u32::from_le_bytes(framed[4..8].try_into().unwrap()) as usize,
            fb.len()
        );
        // The root table and its vtable: the vtable names four Message fields, the header type Schema.
        let u32_at = |p: usize| u32::from_le_bytes(fb[p..p + 4].try_into().unwrap()) as usize;
        let u16_at = |p: usize| u16::from_le_bytes(fb[p..p + 2].try_into().unwrap()) as usize;
        let root = u32_at(0);
        assert_eq!(root % 4, 0);
        let vtable = (root as i64
            - i64::from(i32::from_le_bytes(fb[root..root + 4].try_into().unwrap())))
            as usize;
        assert_eq!(u16_at(vtable), 4 + 2 * 4);
        let header_type = u16_at(vtable + 4 + 2);
        assert_eq!(fb[root + header_type], HEADER_SCHEMA);
        let version = u16_at(vtable + 4);
        assert_eq!(
            i16::from_le_bytes(fb[root + version..root + version + 2].try_into().unwrap()),
            METADATA_V5
        );
        // Every name is in the buffer as a length-prefixed, zero-terminated string.
        for name in ["x", "s", "k", "v"] {
            let needle = [
                &(name.len() as u32).to_le_bytes()[..],
                name.as_bytes(),
                &[0],
            ]
            .concat();
            assert!(fb.windows(needle.len()).any(|w| w == needle), "{name}");
        }
    }
}
