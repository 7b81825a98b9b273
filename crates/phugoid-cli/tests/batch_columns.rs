//! `phugoid batch` reads a table of derivative columns column by column; the test hook
//! `PHUGOID_BATCH_ROW_BY_ROW` reads it row by row, each row as a case. Both must write the same bytes and
//! say the same about every bad row (line or row, column, value, expected), CSV and Parquet, in and out,
//! with `--skip-bad` and without, in one chunk and across chunks.

use phugoid_cli::parquet::{Cells, Field, Kind, Reals, TableWriter};
use std::path::Path;
use std::process::{Command, Output};
mod common;
use common::read_commented_csv;

const HEADER: &str = "name,rx,rz,rm,rg,rx_alpha,rz_alpha,rm_alpha,rm_q,cd_over_cl,airspeed,chord,rz_alpha_dot,climb_angle";

/// Good rows of several kinds (the paper's model, a full-model row, no C_D/C_L, real roots) and a bad row
/// of every kind, each with what makes it bad.
const ROWS: &[&str] = &[
    "good,-0.00071,-0.00556,0.0,0.00278,0.0003,-0.03151,-0.0022,-0.03212,0.1272,54.864,1.709,,",
    // A cell that is not a number.
    "word,-0.00071,abc,0.0,0.00278,0.0003,-0.03151,-0.0022,-0.03212,0.1272,,,,",
    // An empty required cell.
    "empty,-0.00071,-0.00556,0.0,0.00278,0.0003,-0.03151,,-0.03212,0.1272,,,,",
    "full,-0.00071,-0.00556,0.0,0.00278,0.0003,-0.03151,-0.0022,-0.03212,0.1272,,,-0.004,0.05",
    // NaN.
    "nan,NaN,-0.00556,0.0,0.00278,0.0003,-0.03151,-0.0022,-0.03212,0.1272,,,,",
    // rg <= 0, and rg = 0.
    "rg,-0.00071,-0.00556,0.0,-0.00278,0.0003,-0.03151,-0.0022,-0.03212,0.1272,,,,",
    "rg0,-0.00071,-0.00556,0.0,0,0.0003,-0.03151,-0.0022,-0.03212,0.1272,,,,",
    // A singular full-model row (1 - R_z,alphadot = 0).
    "singular,-0.00071,-0.00556,0.0,0.00278,0.0003,-0.03151,-0.0022,-0.03212,0.1272,,,1,",
    "nocdcl,-0.00071,-0.00556,0.0,0.00278,0.0003,-0.03151,-0.0022,-0.03212,,,,,",
    // Infinite C_D/C_L.
    "cdcl,-0.00071,-0.00556,0.0,0.00278,0.0003,-0.03151,-0.0022,-0.03212,inf,,,,",
    // Airspeed without chord; a chord <= 0.
    "scale,-0.00071,-0.00556,0.0,0.00278,0.0003,-0.03151,-0.0022,-0.03212,0.1272,54.864,,,",
    "chord,-0.00071,-0.00556,0.0,0.00278,0.0003,-0.03151,-0.0022,-0.03212,0.1272,54.864,-1,,",
    "unstable,-0.00071,-0.00556,0.0,0.00278,0.0003,-0.03151,0.0022,-0.03212,0.1272,,,,",
    // No case cell at all.
    "none,,,,,,,,,,,,,",
    // A missing cell before a cell that is not a number: the cell's message (column order).
    "both,,-0.00556,x,0.00278,0.0003,-0.03151,-0.0022,-0.03212,0.1272,,,,",
    // A non-finite full-model term.
    "climb,-0.00071,-0.00556,0.0,0.00278,0.0003,-0.03151,-0.0022,-0.03212,0.1272,,,,-inf",
    "last,-0.0012,-0.009,0.0,0.004,0.0006,-0.05,-0.004,-0.06,0.09,,,,",
];

/// The table as CSV, with a record of the wrong length (CSV only).
fn csv_table() -> String {
    let mut t = format!("{HEADER}\n");
    for (i, r) in ROWS.iter().enumerate() {
        t.push_str(r);
        t.push('\n');
        if i == 5 {
            t.push_str("short,-0.00071,-0.00556\n");
        }
    }
    t
}

/// The table as Parquet: the derivatives float64 with nulls, `rz` as text (its `abc`), `rm` as int64
/// where it is a whole number (and text elsewhere makes no sense: its `x` row is null there), `name` text.
fn write_parquet(path: &Path) {
    let (_, head, rows) = read_commented_csv(&format!("{HEADER}\n{}\n", ROWS.join("\n")));
    let kind = |n: &str| match n {
        "name" | "rz" => Kind::Text,
        "rm" => Kind::Integer,
        _ => Kind::Real,
    };
    let fields: Vec<Field> = head
        .iter()
        .map(|n| Field::new(n.clone(), kind(n), "", ""))
        .collect();
    let reals: Vec<Reals> = (0..head.len())
        .map(|j| {
            let cells: Vec<Option<f64>> = rows.iter().map(|r| r[j].parse().ok()).collect();
            Reals::from_options(&cells)
        })
        .collect();
    let ints: Vec<Option<i64>> = rows
        .iter()
        .map(|r| r[3].parse::<f64>().ok().map(|x| x as i64))
        .collect();
    let text: Vec<Vec<&str>> = (0..head.len())
        .map(|j| rows.iter().map(|r| r[j].as_str()).collect())
        .collect();
    let cells: Vec<Cells> = head
        .iter()
        .enumerate()
        .map(|(j, n)| match kind(n) {
            Kind::Text => Cells::Text(&text[j]),
            Kind::Integer => Cells::Integer(&ints),
            _ => Cells::Reals(&reals[j]),
        })
        .collect();
    let mut w = TableWriter::create(path, &fields, &[]).unwrap();
    w.write(&cells).unwrap();
    w.finish().unwrap();
}

/// `phugoid batch ARGS` in `dir`, row by row or not, in chunks of `chunk` rows.
fn batch(dir: &Path, args: &[&str], row_by_row: bool, chunk: usize) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_phugoid"));
    c.current_dir(dir)
        .arg("batch")
        .args(args)
        .env("PHUGOID_BATCH_CHUNK_ROWS", chunk.to_string());
    if row_by_row {
        c.env("PHUGOID_BATCH_ROW_BY_ROW", "1");
    } else {
        c.env_remove("PHUGOID_BATCH_ROW_BY_ROW");
    }
    c.output().expect("the phugoid binary runs")
}

/// A run's exit code, standard error and output file.
type Run = (Option<i32>, String, Option<Vec<u8>>);

#[test]
fn columns_and_rows_give_the_same_bytes_and_the_same_bad_rows() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("t.csv"), csv_table()).unwrap();
    write_parquet(&dir.path().join("t.parquet"));
    for input in ["t.csv", "t.parquet"] {
        for output in ["o.csv", "o.parquet"] {
            for chunk in [3, 16384] {
                let run = |row_by_row: bool, skip: bool| -> Run {
                    let target = format!("{}{output}", if row_by_row { "r" } else { "c" });
                    let mut args = vec![input, "-o", target.as_str()];
                    if skip {
                        args.push("--skip-bad");
                    }
                    let out = batch(dir.path(), &args, row_by_row, chunk);
                    let bytes = std::fs::read(dir.path().join(&target)).ok();
                    let _ = std::fs::remove_file(dir.path().join(&target));
                    (
                        out.status.code(),
                        String::from_utf8(out.stderr).unwrap(),
                        bytes,
                    )
                };
                let what = format!("{input} -> {output}, chunks of {chunk}");
                // Without --skip-bad: exit 2, the same first bad row and count, no file.
                let same = |a: &Run, b: &Run| {
                    assert_eq!((a.0, &a.1), (b.0, &b.1), "{what}");
                    assert!(a.2 == b.2, "{what}: the output files differ");
                };
                let (columns, rows) = (run(false, false), run(true, false));
                same(&columns, &rows);
                assert_eq!(columns.0, Some(2), "{what}");
                assert!(columns.2.is_none(), "{what}");
                // With it: the same warnings and the same file, byte for byte.
                let (columns, rows) = (run(false, true), run(true, true));
                assert_eq!(columns.0, Some(0), "{what}: {}", columns.1);
                assert!(columns.2.is_some(), "{what}");
                same(&columns, &rows);
                let warnings = columns.1;
                let count = if input == "t.csv" { 13 } else { 12 };
                assert_eq!(warnings.lines().count(), count, "{what}: {warnings}");
                for expected in [
                    r#"column "rz": value "abc" is not a number: expected a number"#,
                    r#"column "rm_alpha": derivatives.rm_alpha is missing"#,
                    r#"column "rx": derivatives.rx = NaN: expected a finite number"#,
                    r#"column "rg": derivatives.rg = -0.00278: expected a finite number > 0"#,
                    r#"column "rg": derivatives.rg = 0: expected a finite number > 0"#,
                    r#"column "rz_alpha_dot": derivatives.rz_alpha_dot = 1: expected a value that keeps"#,
                    r#"column "cd_over_cl": derivatives.cd_over_cl = inf"#,
                    r#"column "chord": derivatives.chord is missing"#,
                    r#"column "chord": derivatives.chord = -1: expected a finite number > 0"#,
                    "no case given",
                    r#"column "climb_angle": derivatives.climb_angle = -inf"#,
                ] {
                    assert!(
                        warnings.contains(expected),
                        "{what}: {expected}: {warnings}"
                    );
                }
                if input == "t.csv" {
                    assert!(warnings.contains("line 8: 3 fields: expected 14 as in the header"));
                    assert!(warnings.contains(r#"line 17: column "rm": value "x""#));
                } else {
                    // An int64 column holds no `x`: that row's rm is null, rx is the missing one.
                    assert!(warnings.contains(r#"row 15: column "rx": derivatives.rx is missing"#));
                }
            }
        }
    }
}

/// A chunk longer than the parts it is read in (the core batch's own chunk, 4096 rows): bad rows of
/// every kind in every part, skipped where row by row skips them (the same file: a bad row's results are
/// empty cells) and told the same.
#[test]
fn bad_rows_keep_their_lines_in_every_part_of_a_chunk() {
    let dir = tempfile::tempdir().unwrap();
    let mut t = format!("{HEADER}\n");
    for _ in 0..600 {
        for r in ROWS {
            t.push_str(r);
            t.push('\n');
        }
    }
    std::fs::write(dir.path().join("t.csv"), t).unwrap();
    for output in ["o.csv", "o.parquet"] {
        let run = |row_by_row: bool| {
            let target = format!("{}{output}", if row_by_row { "r" } else { "c" });
            let out = batch(
                dir.path(),
                &["t.csv", "-o", target.as_str(), "--skip-bad"],
                row_by_row,
                16384,
            );
            assert_eq!(out.status.code(), Some(0), "{output}");
            let bytes = std::fs::read(dir.path().join(&target)).unwrap();
            (String::from_utf8(out.stderr).unwrap(), bytes)
        };
        let (columns, rows) = (run(false), run(true));
        assert_eq!(columns.0, rows.0, "{output}");
        assert!(columns.1 == rows.1, "{output}: the output files differ");
        // The twelve bad rows of `ROWS` (the short record is not in this table) in every block.
        assert!(columns.0.contains("(7200 in all)"), "{}", columns.0);
    }
}
