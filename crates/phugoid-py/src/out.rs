//! `exact(..., out=(eigenvalues, eigenvectors, status))`: the caller's arrays borrowed for writing, checked
//! to be C-contiguous and of the broadcast shape, and handed to the batch as its destination.

use crate::evaluate::Dest;
use crate::inputs;
use crate::populate::Pages;
use numpy::{PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use phugoid_core::Complex64;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// The caller's `out=(eigenvalues, eigenvectors, status)` for `exact`.
pub(crate) type OutArrays<'py> = (
    Bound<'py, PyArrayDyn<Complex64>>,
    Bound<'py, PyArrayDyn<Complex64>>,
    Bound<'py, PyArrayDyn<u8>>,
);

/// `out=` borrowed for writing (numpy's borrow tracking refuses arrays that overlap the inputs or each
/// other).
pub(crate) struct BorrowedOut<'py> {
    ev: numpy::PyReadwriteArrayDyn<'py, Complex64>,
    vectors: numpy::PyReadwriteArrayDyn<'py, Complex64>,
    status: numpy::PyReadwriteArrayDyn<'py, u8>,
}

pub(crate) trait BorrowOut<'py> {
    fn borrow(self) -> PyResult<BorrowedOut<'py>>;
}

impl<'py> BorrowOut<'py> for OutArrays<'py> {
    fn borrow(self) -> PyResult<BorrowedOut<'py>> {
        let err = |k: usize| {
            move |e: numpy::BorrowError| {
                PyValueError::new_err(format!(
                    "out[{k}]: {e} (expected a writeable array not shared with the inputs or another out \
                     array)"
                ))
            }
        };
        Ok(BorrowedOut {
            ev: self.0.try_readwrite().map_err(err(0))?,
            vectors: self.1.try_readwrite().map_err(err(1))?,
            status: self.2.try_readwrite().map_err(err(2))?,
        })
    }
}

impl BorrowedOut<'_> {
    /// The three arrays' shapes and contiguous slices.
    pub(crate) fn slices(&mut self) -> PyResult<([Vec<usize>; 3], Dest<'_>)> {
        let shapes = [
            self.ev.as_array().shape().to_vec(),
            self.vectors.as_array().shape().to_vec(),
            self.status.as_array().shape().to_vec(),
        ];
        let not_c =
            |k: usize| PyValueError::new_err(format!("out[{k}]: expected a C-contiguous array"));
        // `as_slice_mut` also accepts Fortran order (its memory order); the points are written in C order.
        let c_order = [
            self.ev.is_c_contiguous(),
            self.vectors.is_c_contiguous(),
            self.status.is_c_contiguous(),
        ];
        if let Some(k) = c_order.iter().position(|c| !c) {
            return Err(not_c(k));
        }
        let dest = Dest {
            ev: self.ev.as_slice_mut().map_err(|_| not_c(0))?,
            vectors: Some(self.vectors.as_slice_mut().map_err(|_| not_c(1))?),
            status: self.status.as_slice_mut().map_err(|_| not_c(2))?,
            // A caller's array: reused call after call (mapped already), or just made by `numpy.empty`
            // (fresh): each chunk finds out.
            pages: [Pages::Unknown; 2],
        };
        Ok((shapes, dest))
    }
}

/// `out=` must have the broadcast shape `S` (eigenvalues, status) and `S + (6,)` (eigenvectors).
pub(crate) fn check_out_shapes(shapes: &[Vec<usize>; 3], shape: &[usize]) -> PyResult<()> {
    let mut with_six = shape.to_vec();
    with_six.push(6);
    for (k, (got, want)) in shapes.iter().zip([shape, &with_six[..], shape]).enumerate() {
        if got[..] != *want {
            return Err(PyValueError::new_err(format!(
                "out[{k}] has shape {}: expected {} (the broadcast shape of the inputs{})",
                inputs::shape_str(got),
                inputs::shape_str(want),
                if k == 1 { " and 6" } else { "" }
            )));
        }
    }
    Ok(())
}
