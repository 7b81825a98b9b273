//! callgrind subject: the batch exact phugoid (`batch::exact_phugoid`, one thread) over 65 536 generated
//! airplanes, values only and then with eigenvectors, for comparing the instruction counts of the batch
//! path between two commits, which timings on a shared machine cannot resolve. Under valgrind the CPU check
//! finds no AVX-512, so this counts the portable path.
//!
//! ```text
//! cargo build --release --example cg_batch
//! valgrind --tool=callgrind --toggle-collect='*batch_all*' --callgrind-out-file=cg.out \
//!     target/release/examples/cg_batch
//! callgrind_annotate cg.out | head        # "PROGRAM TOTALS": the instructions of batch_all
//! ```
//!
//! `--time K` instead runs the batch K times (natively, so on AVX-512 where the CPU has it) and prints the
//! best ns per point, for interleaving the same binary built at two commits.
use phugoid_core::batch::{self, BatchOptions};
use phugoid_suite::{Columns, Outputs};

#[inline(never)]
fn batch_all(cols: &Columns, out: &mut Outputs, vectors: bool) {
    let options = BatchOptions {
        threads: Some(1),
        ..BatchOptions::default()
    };
    let stats = batch::exact_phugoid(&cols.view(), out.output(vectors), &options);
    std::hint::black_box((&stats, &out.re));
}

fn main() {
    let derivatives = phugoid_suite::derivatives(2026, 65_536);
    let cols = Columns::new(&derivatives);
    let mut out = Outputs::new(derivatives.len());
    let args: Vec<String> = std::env::args().collect();
    let vectors = args.iter().any(|a| a == "--vectors");
    let repeats = args
        .iter()
        .position(|a| a == "--time")
        .and_then(|k| args.get(k + 1)?.parse::<usize>().ok());
    match repeats {
        None => batch_all(std::hint::black_box(&cols), &mut out, vectors),
        Some(k) => {
            let best = (0..k.max(1))
                .map(|_| {
                    let t = std::time::Instant::now();
                    batch_all(std::hint::black_box(&cols), &mut out, vectors);
                    t.elapsed().as_secs_f64()
                })
                .fold(f64::INFINITY, f64::min);
            println!("{:.2} ns per point", best * 1e9 / derivatives.len() as f64);
        }
    }
}
