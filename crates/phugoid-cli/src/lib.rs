//! `phugoid`: the phugoid of a conventional airplane, exact and approximate (Phillips 2000).
//!
//! The command line as a library (so that its readers can be fuzzed and reused): argument types,
//! CSV tables, reports, outputs and plots. A thin shell over `phugoid-core`: parsing, file
//! formats and reports; no numerics. The binary is `src/main.rs`.

pub mod aircraft;
pub mod analyze;
pub mod batch;
pub mod case_args;
pub mod format;
pub mod html;
pub mod methods;
pub mod output;
pub mod parquet;
pub mod pipeline;
pub mod plot;
pub mod report;
pub mod response;
pub mod sweep;
pub mod table;

/// A failure a user can act on: printed as one line on stderr, exit code 2.
#[derive(Debug)]
pub struct UserError(pub String);

impl<E: std::fmt::Display> From<E> for UserError {
    fn from(e: E) -> Self {
        UserError(e.to_string())
    }
}
