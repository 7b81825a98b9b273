//! The writer and the reader against each other, and against the parquet crate's own row reader.

use super::*;
use crate::output::TEMP_PREFIX;
use parquet::file::reader::FileReader;
use parquet::file::serialized_reader::SerializedFileReader;
use parquet::record::Field as RecordField;
use phugoid_core::Status;
use std::path::Path;

fn fields() -> Vec<Field> {
    vec![
        Field::new("x", Kind::Real, "1/rad", "a real column"),
        Field::new("ok", Kind::Flag, "-", "a flag"),
        Field::new("exact_status", Kind::Status, "-", "a status"),
        Field::new("note", Kind::Text, "", ""),
    ]
}

/// Files in `dir`, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// The parquet crate's own reader of `path`.
fn crate_reader(path: &Path) -> SerializedFileReader<std::fs::File> {
    SerializedFileReader::new(std::fs::File::open(path).unwrap()).unwrap()
}

/// Two chunks, with nulls in every kind that has them and values whose bits must survive.
fn write_two_chunks(path: &Path) {
    let mut w = TableWriter::create(path, &fields(), &["line one".into(), "line two".into()])
        .expect("created");
    let x1 = [0.1, f64::NAN, -0.0, 1e-310];
    let ok1 = [1.0, 0.0, f64::NAN, 1.0];
    let st1 = [
        Status::Oscillatory,
        Status::Real,
        Status::NotApplicable,
        Status::SolverFailed,
    ];
    let note1 = ["a", "", "b,\"c\"", "é"];
    w.write(&[
        Cells::Real(&x1),
        Cells::Flag(&ok1),
        Cells::Status(&st1),
        Cells::Text(&note1),
    ])
    .expect("chunk 1");
    // An empty chunk writes no row group.
    w.write(&[
        Cells::Real(&[]),
        Cells::Flag(&[]),
        Cells::Status(&[]),
        Cells::Text(&[]),
    ])
    .expect("empty chunk");
    w.write(&[
        Cells::Real(&[f64::MAX]),
        Cells::Flag(&[0.0]),
        Cells::Status(&[Status::InvalidInput]),
        Cells::Text(&["z"]),
    ])
    .expect("chunk 2");
    w.finish().expect("finished");
}

#[test]
fn what_is_written_reads_back_bit_for_bit_with_nulls_and_metadata() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("t.parquet");
    write_two_chunks(&path);
    assert_eq!(listing(dir.path()), ["t.parquet"]);
    let r = TableReader::open(&path).expect("opened");
    assert_eq!(r.names(), ["x", "ok", "exact_status", "note"]);
    assert_eq!((r.row_groups(), r.rows()), (2, 5));
    let g = r.row_group(0).unwrap();
    let Values::Real(x) = &g[0] else {
        panic!("{:?}", g[0])
    };
    let bits: Vec<Option<u64>> = x.to_options().iter().map(|v| v.map(f64::to_bits)).collect();
    assert_eq!(
        bits,
        [
            Some(0.1f64.to_bits()),
            None,
            Some((-0.0f64).to_bits()),
            Some(1e-310f64.to_bits())
        ]
    );
    assert_eq!(
        g[1],
        Values::Flag(vec![Some(true), Some(false), None, Some(true)])
    );
    let text = |v: &Values| {
        (0..v.len())
            .map(|i| v.text(i).into_owned())
            .collect::<Vec<_>>()
    };
    assert_eq!(
        text(&g[2]),
        ["oscillatory", "real", "not_applicable", "solver_failed"]
    );
    assert_eq!(
        g[3],
        Values::Text(vec![
            Some("a".into()),
            None,
            Some("b,\"c\"".into()),
            Some("é".into())
        ])
    );
    // As CSV cells: the same text the CSV writer gives.
    assert_eq!(text(&g[0]), ["0.1", "", "-0.0", "1e-310"]);
    assert_eq!(text(&g[1]), ["true", "false", "", "true"]);
    let g = r.row_group(1).unwrap();
    assert_eq!(g[0].number(0), Some(f64::MAX));
    assert_eq!(text(&g[2]), ["invalid_input"]);

    assert_eq!(r.metadata(HEADER_KEY), Some("line one\nline two"));
    let units: serde_json::Value = serde_json::from_str(r.metadata(UNITS_KEY).unwrap()).unwrap();
    assert_eq!(units["x"], "1/rad");
    let columns: serde_json::Value =
        serde_json::from_str(r.metadata(COLUMNS_KEY).unwrap()).unwrap();
    assert_eq!(columns[0]["description"], "a real column");
    assert_eq!(columns.as_array().unwrap().len(), 4);
}

#[test]
fn the_schema_types_are_double_boolean_and_utf8_strings_with_a_dictionary_for_statuses() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("t.parquet");
    write_two_chunks(&path);
    let r = crate_reader(&path);
    let schema = r.metadata().file_metadata().schema_descr_ptr();
    let types: Vec<String> = schema
        .columns()
        .iter()
        .map(|c| format!("{} {:?}", c.physical_type(), c.logical_type_ref()))
        .collect();
    assert_eq!(
        types,
        [
            "DOUBLE None",
            "BOOLEAN None",
            "BYTE_ARRAY Some(String)",
            "BYTE_ARRAY Some(String)"
        ]
    );
    let chunk = r.metadata().row_group(0).column(2);
    assert!(
        chunk.dictionary_page_offset().is_some(),
        "status column dictionary-encoded: {:?}",
        chunk.encodings().collect::<Vec<_>>()
    );
    assert!(r
        .metadata()
        .row_group(0)
        .column(0)
        .dictionary_page_offset()
        .is_none());
    // The crate's own record reader agrees with ours.
    let rows: Vec<parquet::record::Row> =
        r.get_row_iter(None).unwrap().map(|x| x.unwrap()).collect();
    assert_eq!(rows.len(), 5);
    let cells: Vec<(String, RecordField)> = rows[0]
        .get_column_iter()
        .map(|(n, f)| (n.clone(), f.clone()))
        .collect();
    assert_eq!(cells[0], ("x".into(), RecordField::Double(0.1)));
    assert_eq!(
        cells[2],
        (
            "exact_status".into(),
            RecordField::Str("oscillatory".into())
        )
    );
    assert_eq!(
        rows[1].get_column_iter().next().unwrap().1,
        &RecordField::Null
    );
}

/// Every column in its type's defined order, the one every reader knows: the parquet crate from 60 on puts
/// float columns in IEEE_754_TOTAL_ORDER, whose statistics pyarrow 26 ignores and whose footer polars 1.x
/// rejects. And the real column's row-group statistics are its extremes.
#[test]
fn columns_are_in_the_type_defined_order_with_the_real_columns_extremes() {
    use parquet::basic::{ColumnOrder, SortOrder};
    use parquet::file::statistics::Statistics;
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("t.parquet");
    write_two_chunks(&path);
    let r = crate_reader(&path);
    let meta = r.metadata();
    let orders = meta.file_metadata().column_orders().expect("column orders");
    assert_eq!(orders.len(), fields().len());
    for order in orders {
        assert!(
            matches!(order, ColumnOrder::TYPE_DEFINED_ORDER(_)),
            "{order:?}"
        );
    }
    assert_eq!(
        orders[0],
        ColumnOrder::TYPE_DEFINED_ORDER(SortOrder::SIGNED)
    );
    // Row group 0's reals are 0.1, null (the NaN), -0.0 and 1e-310; row group 1's is f64::MAX.
    let extremes: Vec<(f64, f64)> = (0..meta.num_row_groups())
        .map(|g| match meta.row_group(g).column(0).statistics() {
            Some(Statistics::Double(s)) => (
                *s.min_opt().expect("a minimum"),
                *s.max_opt().expect("a maximum"),
            ),
            other => panic!("row group {g}: {other:?}"),
        })
        .collect();
    assert_eq!(extremes, [(-0.0, 0.1), (f64::MAX, f64::MAX)]);
    assert!(extremes[0].0.is_sign_negative());
}

#[test]
fn a_writer_dropped_before_finish_leaves_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("t.parquet");
    {
        let mut w = TableWriter::create(&path, &fields(), &[]).unwrap();
        w.write(&[
            Cells::Real(&[1.0]),
            Cells::Flag(&[1.0]),
            Cells::Status(&[Status::Real]),
            Cells::Text(&["a"]),
        ])
        .unwrap();
        assert!(listing(dir.path())[0].starts_with(TEMP_PREFIX));
        // A mismatched chunk is an error, and the table is abandoned.
        let e = w
            .write(&[
                Cells::Real(&[1.0]),
                Cells::Flag(&[1.0, 0.0]),
                Cells::Status(&[Status::Real]),
                Cells::Text(&["a"]),
            ])
            .unwrap_err();
        assert!(e.0.contains("column \"ok\""), "{}", e.0);
    }
    assert!(listing(dir.path()).is_empty());
}

#[test]
fn a_directory_or_a_missing_directory_is_a_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let e = TableWriter::create(dir.path(), &fields(), &[])
        .err()
        .unwrap();
    assert!(e.0.contains("is a directory"), "{}", e.0);
    let missing = dir.path().join("no/such/t.parquet");
    let e = TableWriter::create(&missing, &fields(), &[]).err().unwrap();
    assert!(
        e.0.starts_with("cannot write ") && e.0.contains("t.parquet"),
        "{}",
        e.0
    );
    assert!(listing(dir.path()).is_empty());
}

#[test]
fn a_file_that_is_not_parquet_is_a_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("t.parquet");
    std::fs::write(&path, "a,b\n1,2\n").unwrap();
    let e = TableReader::open(&path).err().unwrap();
    assert!(
        e.0.contains("t.parquet") && e.0.contains("expected a Parquet table"),
        "{}",
        e.0
    );
    let e = TableReader::open(&dir.path().join("none.parquet"))
        .err()
        .unwrap();
    assert!(e.0.starts_with("cannot read "), "{}", e.0);
}

#[test]
fn the_file_is_the_same_whatever_the_thread_count() {
    let dir = tempfile::tempdir().unwrap();
    let bytes = |threads: usize| {
        let path = dir.path().join(format!("t{threads}.parquet"));
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| write_two_chunks(&path));
        std::fs::read(&path).unwrap()
    };
    assert_eq!(bytes(1), bytes(4));
}

#[test]
fn chunks_read_the_rows_in_order_within_row_groups() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("t.parquet");
    write_two_chunks(&path);
    let r = TableReader::open(&path).unwrap();
    let whole: Vec<Vec<String>> = (0..r.row_groups())
        .flat_map(|g| {
            let cols = r.row_group(g).unwrap();
            (0..cols[0].len())
                .map(|i| {
                    cols.iter()
                        .map(|c| c.text(i).into_owned())
                        .collect::<Vec<_>>()
                })
                .collect::<Vec<_>>()
        })
        .collect();
    let mut chunks = r.into_chunks();
    let mut sizes = Vec::new();
    let mut rows: Vec<Vec<String>> = Vec::new();
    while let Some(cols) = chunks.next_chunk(3).unwrap() {
        sizes.push(cols[0].len());
        for i in 0..cols[0].len() {
            rows.push(cols.iter().map(|c| c.text(i).into_owned()).collect());
        }
    }
    assert_eq!(sizes, [3, 1, 1]);
    assert_eq!(rows, whole);
    assert_eq!(chunks.rows_read(), 5);
}

/// A text column chunk gets a dictionary where its cells repeat, and is written PLAIN where they are
/// nearly all distinct; either way the cells read back as written.
#[test]
fn text_is_dictionary_encoded_only_where_its_cells_repeat() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("t.parquet");
    let fields = vec![Field::new("note", Kind::Text, "", "")];
    let distinct: Vec<String> = (0..3000).map(|i| format!("a{i}")).collect();
    let repeated: Vec<String> = (0..3000).map(|i| format!("b{}", i % 7)).collect();
    let mut w = TableWriter::create(&path, &fields, &[]).unwrap();
    for cells in [&distinct, &repeated] {
        let text: Vec<&str> = cells.iter().map(String::as_str).collect();
        w.write(&[Cells::Text(&text)]).unwrap();
    }
    w.finish().unwrap();
    let r = crate_reader(&path);
    let dictionary = |g: usize| {
        r.metadata()
            .row_group(g)
            .column(0)
            .dictionary_page_offset()
            .is_some()
    };
    assert_eq!((dictionary(0), dictionary(1)), (false, true));
    let table = TableReader::open(&path).unwrap();
    for (g, cells) in [&distinct, &repeated].into_iter().enumerate() {
        let Values::Text(read) = &table.row_group(g).unwrap()[0] else {
            panic!("text expected")
        };
        let read: Vec<&str> = read.iter().map(|c| c.as_ref().unwrap().as_str()).collect();
        assert_eq!(read, cells.iter().map(String::as_str).collect::<Vec<_>>());
    }
}

/// A real column read as values and a given mask: nulls first met past the reader's first batch, in
/// the middle of a row group, and none in another group; written back as read (`Cells::Reals`), the same
/// cells, their NaN and the bits of every value kept.
#[test]
fn reals_keep_their_nulls_and_bits_across_the_readers_batches() {
    let dir = tempfile::tempdir().unwrap();
    let fields = vec![Field::new("x", Kind::Real, "-", "")];
    let n = 3 * read::BATCH + 17;
    let with_nulls: Vec<Option<f64>> = (0..n)
        .map(|i| match i {
            _ if i > read::BATCH + 5 && i % 11 == 0 => None,
            _ if i % 97 == 0 => Some(f64::NAN),
            _ => Some((i as f64 - 7.5) * 1e-3),
        })
        .collect();
    let without: Vec<Option<f64>> = (0..n).map(|i| Some(-(i as f64))).collect();
    let bits =
        |v: &[Option<f64>]| -> Vec<Option<u64>> { v.iter().map(|x| x.map(f64::to_bits)).collect() };
    let first = dir.path().join("a.parquet");
    let mut w = TableWriter::create(&first, &fields, &[]).unwrap();
    w.write(&[Cells::Reals(&Reals::from_options(&with_nulls))])
        .unwrap();
    w.write(&[Cells::Reals(&Reals::from_options(&without))])
        .unwrap();
    w.finish().unwrap();
    let read = |path: &Path| -> Vec<Reals> {
        let table = TableReader::open(path).unwrap();
        (0..table.row_groups())
            .map(|g| match table.row_group(g).unwrap().remove(0) {
                Values::Real(r) => r,
                other => panic!("reals expected, got {other:?}"),
            })
            .collect()
    };
    let groups = read(&first);
    assert_eq!(bits(&groups[0].to_options()), bits(&with_nulls));
    assert_eq!(bits(&groups[1].to_options()), bits(&without));
    assert!(groups[0].given.is_some() && groups[1].given.is_none());
    // Written back from what was read: the same file content.
    let second = dir.path().join("b.parquet");
    let mut w = TableWriter::create(&second, &fields, &[]).unwrap();
    for r in &groups {
        w.write(&[Cells::Reals(r)]).unwrap();
    }
    w.finish().unwrap();
    assert_eq!(
        std::fs::read(&first).unwrap(),
        std::fs::read(&second).unwrap()
    );
}

/// Text cells as read from a Parquet table (the cells that are not null, with each row's level): an
/// empty cell is written as null, as an empty CSV cell is; without an empty cell the cells and levels are
/// written as they are. Either way they read back as given, empty cells null.
#[test]
fn utf8_cells_write_an_empty_cell_as_null() {
    use parquet::data_type::ByteArray;
    let dir = tempfile::tempdir().unwrap();
    let fields = vec![Field::new("note", Kind::Text, "", "")];
    for rows in [
        vec![Some("a"), None, Some(""), Some("b"), Some("")],
        vec![Some("a"), None, Some("c"), Some("b"), None],
    ] {
        let cells: Vec<ByteArray> = rows.iter().flatten().map(|&s| ByteArray::from(s)).collect();
        let levels: Vec<i16> = rows.iter().map(|r| i16::from(r.is_some())).collect();
        let utf8 = dir.path().join("u.parquet");
        let mut w = TableWriter::create(&utf8, &fields, &[]).unwrap();
        w.write(&[Cells::Utf8(&cells, &levels)]).unwrap();
        w.finish().unwrap();
        let Values::Text(read) = &TableReader::open(&utf8).unwrap().row_group(0).unwrap()[0] else {
            panic!("text expected")
        };
        let read: Vec<Option<&str>> = read.iter().map(|c| c.as_ref().map(Utf8::as_str)).collect();
        let expected: Vec<Option<&str>> =
            rows.iter().map(|r| r.filter(|s| !s.is_empty())).collect();
        assert_eq!(read, expected);
    }
}
