//! `phugoid sweep` and `phugoid response` as Parquet: the same cells as the CSV output bit for bit (nulls
//! where the CSV is empty), the CSV's `#` lines and units in the key-value metadata, typed columns, and no
//! file at all when the target is bad or the run is interrupted.

mod common;

use common::{ok, phugoid_in, read_commented_csv};
use phugoid_cli::parquet::{TableReader, Values, COLUMNS_KEY, HEADER_KEY, UNITS_KEY};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Every cell of a Parquet table, row by row, as the CSV writer prints it, and the column kinds.
fn cells(path: &Path) -> (Vec<String>, Vec<Vec<String>>, Vec<&'static str>) {
    let r = TableReader::open(path).expect("a readable Parquet file");
    let mut rows: Vec<Vec<String>> = Vec::new();
    let mut kinds = Vec::new();
    for g in 0..r.row_groups() {
        let columns = r.row_group(g).expect("a row group");
        kinds = columns
            .iter()
            .map(|c| match c {
                Values::Real(_) => "real",
                Values::Integer(_) => "integer",
                Values::Flag(_) => "flag",
                Values::Text(_) => "text",
            })
            .collect();
        let n = columns.first().map_or(0, Values::len);
        for i in 0..n {
            rows.push(columns.iter().map(|c| c.text(i).into_owned()).collect());
        }
    }
    assert_eq!(rows.len(), r.rows());
    (r.names().to_vec(), rows, kinds)
}

/// The CSV table and the Parquet table agree cell by cell: numbers bit for bit (their shortest
/// round-trip text is the same), empty cells null, flags and statuses by name.
fn assert_same_table(csv: &Path, parquet: &Path) -> (Vec<String>, Vec<&'static str>) {
    let (_, head, rows) = read_commented_csv(&std::fs::read_to_string(csv).unwrap());
    let (names, prows, kinds) = cells(parquet);
    assert_eq!(names, head);
    assert_eq!(prows.len(), rows.len());
    for (i, (a, b)) in rows.iter().zip(&prows).enumerate() {
        for (j, (x, y)) in a.iter().zip(b).enumerate() {
            if let (Ok(u), Ok(v)) = (x.parse::<f64>(), y.parse::<f64>()) {
                assert_eq!(u.to_bits(), v.to_bits(), "row {i} column {}", head[j]);
            }
            assert_eq!(x, y, "row {i} column {}", head[j]);
        }
    }
    (head, kinds)
}

/// The CSV's `#` lines: all but the units line are the header metadata; the units line is the units key.
fn assert_same_header(csv: &Path, parquet: &Path) {
    let (comments, _, _) = read_commented_csv(&std::fs::read_to_string(csv).unwrap());
    let r = TableReader::open(parquet).unwrap();
    let lines: Vec<&str> = comments
        .iter()
        .map(|l| l.trim_start_matches("# "))
        .filter(|l| !l.starts_with("units: "))
        .collect();
    assert!(!lines.is_empty());
    assert_eq!(r.metadata(HEADER_KEY), Some(lines.join("\n").as_str()));
    let units_line = comments
        .iter()
        .find_map(|l| l.strip_prefix("# units: "))
        .expect("a units line");
    let units: serde_json::Map<String, serde_json::Value> =
        serde_json::from_str(r.metadata(UNITS_KEY).expect("units")).unwrap();
    for item in units_line.split(", ") {
        let (name, unit) = item.split_once(" [").unwrap();
        assert_eq!(units[name], unit.trim_end_matches(']'), "unit of {name}");
    }
    let columns: Vec<serde_json::Value> =
        serde_json::from_str(r.metadata(COLUMNS_KEY).expect("columns")).unwrap();
    assert_eq!(columns.len(), r.names().len());
}

/// Run `args` in `dir` twice, `-o STEM.csv` and `-o STEM.parquet`, and check the two tables agree cell by
/// cell ([`assert_same_table`]) and the CSV's `#` lines are the Parquet metadata ([`assert_same_header`]).
/// Returns the column names, their kinds in the Parquet file, and its path.
fn csv_and_parquet(
    dir: &Path,
    args: &[&str],
    stem: &str,
) -> (Vec<String>, Vec<&'static str>, PathBuf) {
    let names = [format!("{stem}.csv"), format!("{stem}.parquet")];
    for name in &names {
        let mut run = args.to_vec();
        run.extend(["-o", name]);
        ok(&phugoid_in(dir, &run));
    }
    let (csv, parquet) = (dir.join(&names[0]), dir.join(&names[1]));
    let (head, kinds) = assert_same_table(&csv, &parquet);
    assert_same_header(&csv, &parquet);
    (head, kinds, parquet)
}

const SWEEP: [&str; 18] = [
    "sweep", "--param", "cm_alpha", "--from", "-0.8", "--to", "0.05", "--steps", "9", "--param",
    "airspeed", "--from", "20", "--to", "80", "--steps", "7", "-q",
];

#[test]
fn a_sweep_as_parquet_is_the_csv_bit_for_bit_with_its_header_in_the_metadata() {
    let dir = tempfile::tempdir().unwrap();
    let (head, kinds, parquet) = csv_and_parquet(dir.path(), &SWEEP, "s");
    let kind = |name: &str| kinds[head.iter().position(|h| h == name).unwrap()];
    assert_eq!(kind("exact_re"), "real");
    assert_eq!(kind("exact_oscillatory"), "flag");
    assert_eq!(kind("classic_status"), "text");
    // The grid reaches statically unstable points: nulls (empty CSV cells) are exercised.
    let (_, rows, _) = cells(&parquet);
    let col = head
        .iter()
        .position(|h| h == "phillips_quadratic_status")
        .unwrap();
    assert!(
        rows.iter().any(|r| r[col] == "not_applicable"),
        "no point outside Eq. (22)'s domain"
    );
    let col = head.iter().position(|h| h == "exact_real_root_1").unwrap();
    assert!(rows.iter().any(|r| r[col].is_empty()) && rows.iter().any(|r| !r[col].is_empty()));
    // `--format parquet` says the same as the extension.
    let mut flag_args = SWEEP.to_vec();
    flag_args.extend(["-o", "s.bin", "--format", "parquet"]);
    ok(&phugoid_in(dir.path(), &flag_args));
    assert_eq!(
        std::fs::read(dir.path().join("s.bin")).unwrap(),
        std::fs::read(&parquet).unwrap()
    );
}

#[test]
fn a_sweep_longer_than_a_chunk_is_several_row_groups_with_the_same_cells() {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "sweep",
        "--param",
        "cm_alpha",
        "--from",
        "-1",
        "--to",
        "-0.2",
        "--steps",
        "257",
        "--param",
        "cm_q",
        "--from",
        "-20",
        "--to",
        "-5",
        "--steps",
        "256",
        "--methods",
        "exact",
        "-q",
    ];
    let (_, _, parquet) = csv_and_parquet(dir.path(), &args, "g");
    let r = TableReader::open(&parquet).unwrap();
    assert!(r.row_groups() >= 2, "{} row groups", r.row_groups());
    assert_eq!(r.rows(), 257 * 256);
}

#[test]
fn a_response_as_parquet_is_the_csv_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let args = ["response", "--samples", "301", "--initial", "q=0.01"];
    let (head, kinds, _) = csv_and_parquet(dir.path(), &args, "r");
    assert!(
        head.len() > 7 && kinds.iter().all(|k| *k == "real"),
        "{kinds:?}"
    );
}

#[test]
fn a_bad_target_exits_2_and_leaves_no_file() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("sub")).unwrap();
    for (args, expected) in [
        (
            vec!["response", "-o", "missing/r.parquet"],
            "cannot write missing/r.parquet",
        ),
        (
            vec!["response", "-o", "sub", "--format", "parquet"],
            "is a directory",
        ),
        (
            vec![
                "sweep",
                "--param",
                "cm_q",
                "--from",
                "-20",
                "--to",
                "-5",
                "--steps",
                "3",
                "-o",
                "no/s.parquet",
            ],
            "cannot write no/s.parquet",
        ),
        (
            vec!["response", "--format", "parquet"],
            "expected -o FILE.parquet",
        ),
        (
            vec!["response", "--format", "csv", "-o", "r.parquet"],
            "names a parquet file",
        ),
        (vec!["response", "-o", "r.jsonl"], "does not write jsonl"),
    ] {
        let out = phugoid_in(dir.path(), &args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(expected), "{args:?}: {err}");
        let left: Vec<String> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        assert_eq!(left, ["sub"], "{args:?}");
        assert_eq!(
            std::fs::read_dir(dir.path().join("sub")).unwrap().count(),
            0
        );
    }
}

#[test]
fn an_interrupted_parquet_sweep_leaves_nothing() {
    common::interrupted_sweep_leaves_nothing("big.parquet");
}

#[test]
fn a_jsonl_file_name_writes_json_lines() {
    let dir = tempfile::tempdir().unwrap();
    let out = phugoid_in(
        dir.path(),
        &[
            "sweep", "--param", "cm_q", "--from", "-20", "--to", "-5", "--steps", "3", "-o",
            "s.jsonl", "-q",
        ],
    );
    ok(&out);
    let text = std::fs::read_to_string(dir.path().join("s.jsonl")).unwrap();
    let lines: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).expect("a JSON line"))
        .collect();
    assert_eq!(lines.len(), 4);
    assert!(lines[0]["header"].is_array());
}

/// A batch table of the paper's derivatives and variations: a statically unstable row (methods that do not
/// apply: empty cells), a row without C_D/C_L, a text column with an empty cell, an integer column.
const BATCH_CSV: &str = "name,rx,rz,rm,rg,rx_alpha,rz_alpha,rm_alpha,rm_q,cd_over_cl,n
a,-0.00071,-0.00556,0.0,0.00278,0.0003,-0.03151,-0.0022,-0.03212,0.1272264631043257,1
b,-0.00071,-0.00556,0.0,0.00278,0.0003,-0.03151,0.0022,-0.03212,,2
,-0.0007,-0.005,0.0001,0.0027,0.0003,-0.031,-0.0022,-0.032,0.12,3
d,-0.0012,-0.009,0.0,0.004,0.0006,-0.05,-0.004,-0.06,0.09,4
e,-0.0004,-0.003,0.0,0.0015,0.0001,-0.02,-0.0011,-0.02,0.15,5
";

/// The same table as Parquet, written through the CLI's writer: numbers float64, `n` int64, `name` text.
fn write_batch_parquet(path: &Path) {
    use phugoid_cli::parquet::{Cells, Field, Kind, TableWriter};
    let (_, head, rows) = read_commented_csv(BATCH_CSV);
    let fields: Vec<Field> = head
        .iter()
        .map(|n| {
            let kind = match n.as_str() {
                "name" => Kind::Text,
                "n" => Kind::Integer,
                _ => Kind::Real,
            };
            Field::new(n.clone(), kind, "", "")
        })
        .collect();
    let reals: Vec<Vec<f64>> = (0..head.len())
        .map(|j| {
            rows.iter()
                .map(|r| r[j].parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    let ints: Vec<Option<i64>> = rows.iter().map(|r| r[10].parse().ok()).collect();
    let names: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
    let cells: Vec<Cells> = fields
        .iter()
        .enumerate()
        .map(|(j, f)| match f.kind {
            Kind::Text => Cells::Text(&names),
            Kind::Integer => Cells::Integer(&ints),
            _ => Cells::Real(&reals[j]),
        })
        .collect();
    let mut w = TableWriter::create(path, &fields, &[]).unwrap();
    // Two row groups: the source reads across them.
    let split: Vec<Cells> = cells
        .iter()
        .map(|c| match c {
            Cells::Text(v) => Cells::Text(&v[..2]),
            Cells::Integer(v) => Cells::Integer(&v[..2]),
            Cells::Real(v) => Cells::Real(&v[..2]),
            _ => unreachable!(),
        })
        .collect();
    w.write(&split).unwrap();
    let rest: Vec<Cells> = cells
        .iter()
        .map(|c| match c {
            Cells::Text(v) => Cells::Text(&v[2..]),
            Cells::Integer(v) => Cells::Integer(&v[2..]),
            Cells::Real(v) => Cells::Real(&v[2..]),
            _ => unreachable!(),
        })
        .collect();
    w.write(&rest).unwrap();
    w.finish().unwrap();
}

/// The result columns (everything after the input's 11 columns) of a CSV batch output.
fn results_of_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let (_, head, rows) = read_commented_csv(&std::fs::read_to_string(path).unwrap());
    (
        head[11..].to_vec(),
        rows.into_iter().map(|r| r[11..].to_vec()).collect(),
    )
}

#[test]
fn batch_writes_parquet_with_the_csv_values_and_reads_parquet_to_the_same_results() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("t.csv"), BATCH_CSV).unwrap();
    write_batch_parquet(&dir.path().join("t.parquet"));
    ok(&phugoid_in(
        dir.path(),
        &["batch", "t.csv", "-o", "csv.csv"],
    ));
    // CSV in, Parquet out: the same cells; the input columns carried through as text.
    ok(&phugoid_in(
        dir.path(),
        &["batch", "t.csv", "-o", "csv.parquet"],
    ));
    let (head, kinds) =
        assert_same_table(&dir.path().join("csv.csv"), &dir.path().join("csv.parquet"));
    assert!(kinds[..11].iter().all(|k| *k == "text"), "{kinds:?}");
    let kind = |name: &str| kinds[head.iter().position(|h| h == name).unwrap()];
    assert_eq!(
        (kind("exact_re"), kind("exact_divergent")),
        ("real", "flag")
    );

    // Parquet in (two row groups, chunks of 2 rows across them): the same results as the CSV input.
    for chunk in ["2", "32768"] {
        let run = |args: &[&str]| {
            let out = Command::new(env!("CARGO_BIN_EXE_phugoid"))
                .current_dir(dir.path())
                .env("PHUGOID_BATCH_CHUNK_ROWS", chunk)
                .args(args)
                .output()
                .unwrap();
            ok(&out);
        };
        run(&["batch", "t.parquet", "-o", "pq.csv"]);
        assert_eq!(
            results_of_csv(&dir.path().join("csv.csv")),
            results_of_csv(&dir.path().join("pq.csv"))
        );
        // Parquet to Parquet: the input columns keep their types, the results are the CSV's.
        run(&["batch", "t.parquet", "-o", "pq.parquet"]);
        let (names, rows, kinds) = cells(&dir.path().join("pq.parquet"));
        assert_eq!(kinds[0], "text");
        assert_eq!(kinds[1], "real");
        assert_eq!(kinds[10], "integer");
        let (result_names, result_rows) = results_of_csv(&dir.path().join("csv.csv"));
        assert_eq!(names[11..], result_names[..]);
        let tail: Vec<Vec<String>> = rows.iter().map(|r| r[11..].to_vec()).collect();
        assert_eq!(tail, result_rows);
        // The integer column reads back as its digits, the empty name as null.
        assert_eq!(
            rows.iter().map(|r| r[10].as_str()).collect::<Vec<_>>(),
            ["1", "2", "3", "4", "5"]
        );
        assert_eq!(rows[2][0], "");
    }
    // Some result cells are empty (the unstable row's approximations), some flags true.
    let (_, result_rows) = results_of_csv(&dir.path().join("csv.csv"));
    assert!(result_rows.iter().flatten().any(String::is_empty));
}

#[test]
fn a_bad_row_of_a_parquet_table_is_named_by_row_and_nothing_is_written() {
    use phugoid_cli::parquet::{Cells, Field, Kind, TableWriter};
    let dir = tempfile::tempdir().unwrap();
    let names = [
        "rx", "rz", "rm", "rg", "rx_alpha", "rz_alpha", "rm_alpha", "rm_q",
    ];
    let fields: Vec<Field> = names
        .iter()
        .map(|n| Field::new(*n, Kind::Real, "", ""))
        .collect();
    let paper = [
        -0.00071, -0.00556, 0.0, 0.00278, 0.0003, -0.03151, -0.0022, -0.03212,
    ];
    // Row 2 has rg = inf: a given value out of its domain (a null would be a value not given).
    let columns: Vec<Vec<f64>> = paper
        .iter()
        .enumerate()
        .map(|(j, &v)| vec![v, if j == 3 { f64::INFINITY } else { v }, v])
        .collect();
    let mut w = TableWriter::create(&dir.path().join("t.parquet"), &fields, &[]).unwrap();
    w.write(&columns.iter().map(|c| Cells::Real(c)).collect::<Vec<_>>())
        .unwrap();
    w.finish().unwrap();
    let out = phugoid_in(dir.path(), &["batch", "t.parquet", "-o", "o.parquet"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("t.parquet: row 2: column \"rg\""), "{err}");
    let left: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(left, ["t.parquet"]);
    // With --skip-bad the row's results are null and the others filled.
    let out = phugoid_in(
        dir.path(),
        &["batch", "t.parquet", "-o", "o.parquet", "--skip-bad"],
    );
    ok(&out);
    let (names, rows, _) = cells(&dir.path().join("o.parquet"));
    let re = names.iter().position(|n| n == "exact_re").unwrap();
    assert!(!rows[0][re].is_empty() && rows[1][re].is_empty() && !rows[2][re].is_empty());
    // Not a Parquet file: one line naming it.
    std::fs::write(dir.path().join("bad.parquet"), "rx,rz\n1,2\n").unwrap();
    let out = phugoid_in(dir.path(), &["batch", "bad.parquet"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("bad.parquet: not a readable Parquet file")
    );
}

/// The paper's derivatives as Parquet columns of `rows` equal rows, plus `extra` columns, through the
/// CLI's writer.
fn write_paper_table(path: &Path, rows: usize, drop: &str, extra: &[(&str, Vec<Option<f64>>)]) {
    use phugoid_cli::parquet::{Cells, Field, Kind, Reals, TableWriter};
    let paper = [
        ("rx", -0.00071),
        ("rz", -0.00556),
        ("rm", 0.0),
        ("rg", 0.00278),
        ("rx_alpha", 0.0003),
        ("rz_alpha", -0.03151),
        ("rm_alpha", -0.0022),
        ("rm_q", -0.03212),
    ];
    let mut columns: Vec<(&str, Vec<Option<f64>>)> = paper
        .iter()
        .filter(|(n, _)| *n != drop)
        .map(|&(n, v)| (n, vec![Some(v); rows]))
        .collect();
    columns.extend(extra.iter().cloned());
    let fields: Vec<Field> = columns
        .iter()
        .map(|(n, _)| Field::new(*n, Kind::Real, "", ""))
        .collect();
    let reals: Vec<Reals> = columns
        .iter()
        .map(|(_, c)| Reals::from_options(c))
        .collect();
    let mut w = TableWriter::create(path, &fields, &[]).unwrap();
    w.write(&reals.iter().map(Cells::Reals).collect::<Vec<_>>())
        .unwrap();
    w.finish().unwrap();
}

#[test]
fn a_parquet_tables_header_errors_name_its_schema_and_a_nan_input_cell_stays_nan() {
    let dir = tempfile::tempdir().unwrap();
    // A missing case column: the message names the file's schema, not a CSV line.
    write_paper_table(&dir.path().join("short.parquet"), 2, "rm_q", &[]);
    let out = phugoid_in(dir.path(), &["batch", "short.parquet", "-o", "o.parquet"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("short.parquet: schema: column \"rm_q\""),
        "{err}"
    );
    assert!(!err.contains("line"), "{err}");
    // A carried-through float column keeps its NaN, its null and its number, in Parquet and in CSV.
    let w = vec![Some(f64::NAN), None, Some(1.5)];
    write_paper_table(&dir.path().join("t.parquet"), 3, "", &[("w", w)]);
    ok(&phugoid_in(
        dir.path(),
        &["batch", "t.parquet", "-o", "o.parquet", "-q"],
    ));
    let r = TableReader::open(&dir.path().join("o.parquet")).unwrap();
    let col = r.names().iter().position(|n| n == "w").unwrap();
    match &r.row_group(0).unwrap()[col] {
        Values::Real(v) => {
            let v = v.to_options();
            assert!(v[0].is_some_and(f64::is_nan), "{v:?}");
            assert_eq!(v[1..], [None, Some(1.5)]);
        }
        other => panic!("w read as {other:?}"),
    }
    ok(&phugoid_in(
        dir.path(),
        &["batch", "t.parquet", "-o", "o.csv", "-q"],
    ));
    let (_, head, rows) =
        read_commented_csv(&std::fs::read_to_string(dir.path().join("o.csv")).unwrap());
    let col = head.iter().position(|n| n == "w").unwrap();
    assert_eq!(
        [&rows[0][col], &rows[1][col], &rows[2][col]],
        ["NaN", "", "1.5"]
    );
}
