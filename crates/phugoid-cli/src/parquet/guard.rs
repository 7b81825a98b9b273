//! The parquet crate's decoders panic on some damaged files (an index or a shift out of range while
//! decoding metadata or pages) where they should return an error: every read of a file's bytes runs
//! under [`guarded`], which turns such a panic into an error naming the file, with the panic's own
//! message left out of the terminal (the user sees one error line, exit code 2).

use crate::UserError;
use std::cell::Cell;
use std::panic::{self, AssertUnwindSafe};
use std::sync::Once;

thread_local! {
    /// Whether this thread is inside [`guarded`] (its panics are reported as errors, not printed).
    static DECODING: Cell<bool> = const { Cell::new(false) };
}

/// Install, once, a panic hook that stays silent for panics inside [`guarded`] and passes every other
/// panic to the hook there was before.
fn install_hook() {
    static HOOK: Once = Once::new();
    HOOK.call_once(|| {
        let previous = panic::take_hook();
        panic::set_hook(Box::new(move |info| {
            if !DECODING.with(Cell::get) {
                previous(info);
            }
        }));
    });
}

/// `read()`, with a panic inside it turned into the error "`file`: not a readable Parquet file".
pub(super) fn guarded<T>(
    file: &str,
    read: impl FnOnce() -> Result<T, UserError>,
) -> Result<T, UserError> {
    install_hook();
    let outer = DECODING.with(|d| d.replace(true));
    let result = panic::catch_unwind(AssertUnwindSafe(read));
    DECODING.with(|d| d.set(outer));
    result.unwrap_or_else(|payload| {
        let why = payload
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_default();
        Err(UserError(format!(
            "{file}: not a readable Parquet file (damaged data: the decoder failed: {why}): expected a Parquet table"
        )))
    })
}
