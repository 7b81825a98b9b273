//! Any bytes as a case file: the reader answers Ok or a one-line error, never panics; a case it accepts
//! builds a model and an analysis without panicking.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match phugoid_cli::case_file::parse(text, "fuzz.toml") {
        Ok(spec) => {
            if let Ok(model) = spec.model() {
                let _ = phugoid_core::Analysis::new(&model);
            }
        }
        Err(message) => assert!(!message.contains('\n'), "multi-line error: {message}"),
    }
});
