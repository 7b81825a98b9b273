//! Write `phugoid_suite::generate(seed, n)` (the benches' generated airplanes) as a NumPy `.npy` file, so
//! that `benches/python_vs_numpy.py --airplanes FILE` times phugoid and numpy on the same airplanes as the
//! Rust benches.
//!
//! `cargo run --release --example generate_airplanes -- [N] [FILE] [SEED]` (defaults: 10^6,
//! `target/airplanes.npy`, 2026). The array is float64 of shape `(N, 9)`: the eight derivatives in the
//! order of `Derivatives::NAMES`, then the family (0 general aviation, 1 transport, 2 low static margin,
//! 3 statically unstable, 4 divergent, 5 raw derivatives).

use phugoid_suite::Family;
use std::io::{BufWriter, Write};

fn family_code(f: Family) -> f64 {
    match f {
        Family::GeneralAviation => 0.0,
        Family::Transport => 1.0,
        Family::LowStaticMargin => 2.0,
        Family::StaticallyUnstable => 3.0,
        Family::Divergent => 4.0,
        Family::RawDerivatives => 5.0,
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().map_or(Ok(1_000_000), |s| s.parse())?;
    let path = args.next().unwrap_or_else(|| "target/airplanes.npy".into());
    let seed: u64 = args.next().map_or(Ok(2026), |s| s.parse())?;
    let airplanes = phugoid_suite::generate(seed, n);
    // NPY format 1.0: magic, version, little-endian header length, a Python dict literal padded with
    // spaces to a multiple of 64 bytes (newline last), then the data in C order.
    let dict = format!("{{'descr': '<f8', 'fortran_order': False, 'shape': ({n}, 9), }}");
    let unpadded = 10 + dict.len() + 1;
    let header = format!(
        "{dict}{}\n",
        " ".repeat(unpadded.next_multiple_of(64) - unpadded)
    );
    let tmp = format!("{path}.partial");
    let mut out = BufWriter::new(std::fs::File::create(&tmp)?);
    out.write_all(b"\x93NUMPY\x01\x00")?;
    out.write_all(&u16::try_from(header.len())?.to_le_bytes())?;
    out.write_all(header.as_bytes())?;
    for g in &airplanes {
        for x in g.derivatives.to_array() {
            out.write_all(&x.to_le_bytes())?;
        }
        out.write_all(&family_code(g.family).to_le_bytes())?;
    }
    out.into_inner()?.sync_all()?;
    std::fs::rename(&tmp, &path)?;
    eprintln!("{n} airplanes (seed {seed}) written to {path}");
    Ok(())
}
