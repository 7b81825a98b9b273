//! Any bytes as a batch table: whole-table errors are one line, every row gives a model or a one-line
//! message, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    match phugoid_cli::batch::read_table(data, "fuzz.csv") {
        Ok(table) => {
            assert_eq!(table.records.len(), table.models.len());
            for m in &table.models {
                match m {
                    Ok(model) => {
                        let _ = phugoid_core::Analysis::new(model);
                    }
                    Err(message) => assert!(!message.contains('\n'), "multi-line error: {message}"),
                }
            }
        }
        Err(e) => assert!(!e.0.contains('\n'), "multi-line error: {}", e.0),
    }
});
