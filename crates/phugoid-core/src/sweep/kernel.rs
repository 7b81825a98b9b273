//! The exact eigenvalues of a block of sweep points through the batch kernel: the points grouped by the
//! model their matrix is (the paper's Eq. (1), or the full model), each group as structure-of-arrays
//! columns through [`batch::exact_eigenvalues`], so that a sweep point costs what a batch point does.

use super::track;
use crate::batch::ModelColumns;
use crate::longitudinal::FullDerivatives;
use crate::{batch, Derivatives, Model};
use num_complex::Complex64;

/// An exact answer of a point: its six eigenvalues, or why there are none.
pub(super) type Eigenvalues = Result<[Complex64; 6], crate::Error>;

/// The six exact eigenvalues of each point with a model (`models[j]`, whose row of `table` it is) into
/// `out[j]`, as [`grouped_eigenvalues`] gives them; the others are left alone.
///
/// Where no model of the block has a full-model term, every point's matrix is its Eq. (1) as it stands
/// (an absent speed part leaves R_x, R_z, R_M as they are: [`FullDerivatives::effective`]), so the
/// block's columns go to the kernel as they are, without grouping or copying the points; a row without a
/// model is the table's NaN placeholder, whose answer is not read.
pub(super) fn block_eigenvalues(
    table: &ModelColumns,
    models: &[Option<&Model>],
    out: &mut [Option<Eigenvalues>],
) {
    let cols = match table.columns() {
        Ok(cols) if !cols.is_full() => cols,
        // Full-model terms, or (not reached: the table's columns have equal lengths) no columns.
        _ => {
            let inputs: Vec<(usize, ExactInput)> = models
                .iter()
                .enumerate()
                .filter_map(|(j, m)| m.map(|m| (j, ExactInput::of(m))))
                .collect();
            return grouped_eigenvalues(&inputs, out);
        }
    };
    let mut ev = vec![Ok([Complex64::new(0.0, 0.0); 6]); cols.len()];
    batch::exact_eigenvalues(&cols, &mut ev);
    for ((slot, result), model) in out.iter_mut().zip(ev).zip(models) {
        if model.is_some() {
            *slot = Some(result.and_then(|ev| track::checked_finite(ev, false)));
        }
    }
}

/// The exact input of a model: Eq. (1)'s derivatives where its matrix is that of an Eq. (1) (the paper's
/// model, or the full model's speed terms alone, folded), else the full model's.
pub(super) enum ExactInput {
    Paper(Derivatives),
    Full(FullDerivatives),
}

impl ExactInput {
    pub(super) fn of(model: &Model) -> Self {
        let full = model.full();
        match full.folded() {
            Some(d) => ExactInput::Paper(d),
            None => ExactInput::Full(full),
        }
    }
}

/// The six exact eigenvalues of `points` (each a block position and its input) into `out` at those
/// positions: the points of each kind as columns through the batch kernel ([`batch::exact_eigenvalues`]),
/// checked finite as every exact answer of a sweep ([`track::checked_finite`]).
pub(super) fn grouped_eigenvalues(points: &[(usize, ExactInput)], out: &mut [Option<Eigenvalues>]) {
    for full in [false, true] {
        let group: Vec<(usize, [f64; 8], [f64; 8])> = points
            .iter()
            .filter_map(|(j, x)| match (x, full) {
                (ExactInput::Paper(d), false) => Some((*j, d.to_array(), [0.0; 8])),
                (ExactInput::Full(d), true) => Some((*j, d.base.to_array(), d.extras())),
                _ => None,
            })
            .collect();
        if group.is_empty() {
            continue;
        }
        let mut base: [Vec<f64>; 8] = std::array::from_fn(|_| Vec::with_capacity(group.len()));
        let cap = if full { group.len() } else { 0 };
        let mut extras: [Vec<f64>; 8] = std::array::from_fn(|_| Vec::with_capacity(cap));
        for (_, b, e) in &group {
            for k in 0..8 {
                base[k].push(b[k]);
                if full {
                    extras[k].push(e[k]);
                }
            }
        }
        let cols = batch::DerivativeColumns::from_parts(
            std::array::from_fn(|k| base[k].as_slice()),
            std::array::from_fn(|k| full.then_some(extras[k].as_slice())),
        );
        let mut ev = vec![Ok([Complex64::new(0.0, 0.0); 6]); group.len()];
        batch::exact_eigenvalues(&cols, &mut ev);
        for ((j, _, _), result) in group.iter().zip(ev) {
            out[*j] = Some(result.and_then(|ev| track::checked_finite(ev, full)));
        }
    }
}
