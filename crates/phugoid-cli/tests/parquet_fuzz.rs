//! The Parquet reader on damaged files: a table the CLI writes, then copies of it with bytes flipped,
//! runs overwritten, the footer's length changed or the file cut short, each read to the end. Every copy
//! must give its rows or an error naming the file; none may panic (the parquet crate's decoders are fed
//! whatever the file holds).
//!
//! tests/data/damaged-column-chunk.parquet is one such copy (a column chunk's offset made negative) on which
//! the parquet crate's reader panics: the CLI must report it as one error line, exit code 2.
//!
//! `PHUGOID_FUZZ_CASES=N` (default 1500) sets the number of damaged copies; the seed is fixed, so a failure
//! repeats. For a long run: `PHUGOID_FUZZ_CASES=200000 cargo test --release -p phugoid-cli --test
//! parquet_fuzz`.

mod common;

use phugoid_cli::parquet::{Cells, Field, Kind, TableReader, TableWriter};
use phugoid_core::Status;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;

/// xorshift64*: a fixed, dependency-free sequence.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// A batch table (a name, the eight derivatives, a carried flag and status) in two row groups, with nulls:
/// every kind the reader takes.
fn write_table(path: &Path) {
    let derivatives = [
        "rx", "rz", "rm", "rg", "rx_alpha", "rz_alpha", "rm_alpha", "rm_q",
    ];
    let paper = [
        -0.00071, -0.00556, 0.0, 0.00278, 0.00030, -0.03151, -0.0022, -0.03212,
    ];
    let mut fields = vec![Field::new("name", Kind::Text, "", "")];
    fields.extend(derivatives.map(|d| Field::new(d, Kind::Real, "-", "a derivative")));
    fields.push(Field::new("checked", Kind::Flag, "-", "a flag"));
    fields.push(Field::new("status", Kind::Status, "-", "a status"));
    let mut w = TableWriter::create(path, &fields, &["# a header line".into()]).unwrap();
    for chunk in 0..2 {
        let n = 150 + 37 * chunk;
        let names: Vec<String> = (0..n).map(|i| format!("airplane {i}")).collect();
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        let columns: Vec<Vec<f64>> = paper
            .iter()
            .map(|&p| {
                (0..n)
                    .map(|i| {
                        if i % 41 == 5 {
                            f64::NAN
                        } else {
                            p * (1.0 + 1e-3 * i as f64)
                        }
                    })
                    .collect()
            })
            .collect();
        let flag: Vec<f64> = (0..n).map(|i| [0.0, 1.0, f64::NAN][i % 3]).collect();
        let status: Vec<Status> = (0..n).map(|i| Status::ALL[i % Status::ALL.len()]).collect();
        let mut cells = vec![Cells::Text(&names)];
        cells.extend(columns.iter().map(|c| Cells::Real(c)));
        cells.push(Cells::Flag(&flag));
        cells.push(Cells::Status(&status));
        w.write(&cells).unwrap();
    }
    w.finish().unwrap();
}

/// One way of damaging `bytes`.
fn damage(bytes: &mut Vec<u8>, rng: &mut Rng) {
    let n = bytes.len();
    // The footer (metadata, its length, the magic) is where most decoding starts: damage it more often.
    let footer = n.saturating_sub(600);
    let at = |rng: &mut Rng| {
        if rng.below(2) == 0 {
            footer + rng.below(n - footer)
        } else {
            rng.below(n)
        }
    };
    match rng.below(5) {
        0 => {
            for _ in 0..1 + rng.below(8) {
                let i = at(rng);
                bytes[i] ^= 1 << rng.below(8);
            }
        }
        1 => {
            let i = at(rng);
            let len = (1 + rng.below(32)).min(n - i);
            for b in &mut bytes[i..i + len] {
                *b = rng.next() as u8;
            }
        }
        2 => {
            // The footer's length field (4 bytes before the closing magic).
            let len = n - 8;
            let v = match rng.below(3) {
                0 => rng.next() as u32,
                1 => {
                    u32::from_le_bytes(bytes[len..len + 4].try_into().unwrap()) ^ 1 << rng.below(12)
                }
                _ => u32::MAX - rng.below(16) as u32,
            };
            bytes[len..len + 4].copy_from_slice(&v.to_le_bytes());
        }
        3 => bytes.truncate(rng.below(n)),
        _ => {
            // A special value where a length or count may be read: zero, all ones, a large varint.
            let i = at(rng);
            let v: &[u8] = [&[0u8][..], &[0xFF; 4], &[0xFF, 0xFF, 0xFF, 0xFF, 0x0F]][rng.below(3)];
            let end = (i + v.len()).min(n);
            bytes[i..end].copy_from_slice(&v[..end - i]);
        }
    }
}

/// Read every row of `path` with the reader the CLI uses: the rows read, or the error's message.
fn read_all(path: &Path) -> Result<usize, String> {
    let table = TableReader::open(path).map_err(|e| e.0)?;
    let mut chunks = table.into_chunks();
    let mut rows = 0;
    while let Some(values) = chunks.next_chunk(64).map_err(|e| e.0)? {
        rows += values.first().map_or(0, |v| v.len());
    }
    Ok(rows)
}

#[test]
fn damaged_parquet_files_give_rows_or_an_error_naming_the_file_never_a_panic() {
    let dir = std::env::temp_dir().join(format!("phugoid-parquet-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = dir.join("good.parquet");
    write_table(&good);
    assert_eq!(read_all(&good), Ok(337), "the undamaged table reads whole");
    let original = std::fs::read(&good).unwrap();
    let cases: usize = std::env::var("PHUGOID_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1500);
    let mut rng = Rng(0x5EED_F00D_2026);
    let path = dir.join("damaged.parquet");
    let (mut errors, mut caught, mut panics) = (0, 0, Vec::new());
    for case in 0..cases {
        let mut bytes = original.clone();
        damage(&mut bytes, &mut rng);
        std::fs::write(&path, &bytes).unwrap();
        match catch_unwind(AssertUnwindSafe(|| read_all(&path))) {
            Ok(Ok(_)) => {}
            Ok(Err(message)) => {
                errors += 1;
                // A panic of the decoder that the reader caught (`PHUGOID_FUZZ_KEEP=1` keeps the file, for
                // tests/data/damaged-*.parquet).
                if message.contains("the decoder failed") {
                    caught += 1;
                    if std::env::var("PHUGOID_FUZZ_KEEP").is_ok() {
                        std::fs::write(dir.join(format!("caught-{case}.parquet")), &bytes).unwrap();
                    }
                }
                assert!(
                    message.contains("damaged.parquet"),
                    "case {case}: the error does not name the file: {message}"
                );
            }
            Err(_) => {
                std::fs::write(dir.join(format!("panic-{case}.parquet")), &bytes).unwrap();
                panics.push(case);
            }
        }
    }
    assert!(
        panics.is_empty(),
        "{} of {cases} damaged files panicked (kept in {}): cases {:?}",
        panics.len(),
        dir.display(),
        &panics[..panics.len().min(20)]
    );
    eprintln!("{cases} damaged files: {errors} errors, of which {caught} caught decoder panics");
    // Most damage is detected (a flipped bit in a value's bytes may leave a readable table).
    assert!(errors > cases / 4, "{errors} errors in {cases} cases");
    if std::env::var("PHUGOID_FUZZ_KEEP").is_err() {
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

#[test]
fn a_file_the_parquet_decoder_panics_on_is_one_error_line_and_exit_code_2() {
    let dir = std::env::temp_dir().join(format!("phugoid-parquet-damaged-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let data =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/damaged-column-chunk.parquet");
    let input = data.to_str().unwrap();
    for output in ["out.csv", "out.parquet"] {
        let out = common::phugoid_in(&dir, &["batch", input, "-o", output]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{stderr}");
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        assert!(
            stderr.starts_with("error: ")
                && stderr.contains("damaged-column-chunk.parquet: not a readable Parquet file"),
            "{stderr}"
        );
        assert!(!stderr.contains("panicked"), "{stderr}");
        assert!(!dir.join(output).exists(), "no output file");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
