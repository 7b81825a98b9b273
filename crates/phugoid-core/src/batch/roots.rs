//! The oscillatory roots of a mode's output as complex numbers (the Python package's array convention).

use super::VectorStores;
use crate::error::InputError;
use crate::simd;
use crate::status::Status;
use num_complex::Complex64;

/// The oscillatory roots of a mode's output as complex numbers, the array convention of the Python
/// package: `re[i] + i im[i]` where `status[i]` is [`Status::Oscillatory`], NaN + NaN i elsewhere, into `dst`
/// (one per point). With [`VectorStores::Streaming`] (or `Auto` and at least [`STREAMING_BYTES`] of output)
/// through streaming stores, for an output too large to be read back from cache; the values are the same.
///
/// Errors for slices of unequal lengths (naming the slice).
pub fn oscillatory_roots(
    re: &[f64],
    im: &[f64],
    status: &[u8],
    dst: &mut [Complex64],
    stores: VectorStores,
) -> Result<(), InputError> {
    let n = dst.len();
    for (name, len) in [("re", re.len()), ("im", im.len()), ("status", status.len())] {
        if len != n {
            return Err(InputError::new(
                format!("oscillatory_roots.{name} (length)"),
                len as f64,
                "the length of the output",
            ));
        }
    }
    let stream = stores.streams_bytes(std::mem::size_of_val(dst));
    simd::select_pairs(
        re,
        im,
        status,
        Status::Oscillatory.code(),
        bytemuck::cast_slice_mut(dst),
        stream,
    );
    Ok(())
}
