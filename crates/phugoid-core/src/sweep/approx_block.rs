//! The approximations' roots of a block of sweep points through the batch's lane path: the block's models
//! as the batch's columns ([`batch::ModelColumns`]), each method with a lane form through
//! [`batch::pairs_pass`] (the closed forms of [`crate::approx::lane_pair`] that
//! [`estimate_roots`] runs for one airplane), and the scalar [`estimate_roots`] of the point's model
//! wherever the lane test of validity rejects a point and for the methods without a lane form, so that
//! every root is the one [`estimate_roots`] gives.

use crate::approx::{estimate_roots, has_lane_form, Method};
use crate::batch::{self, ModelColumns, PairOutput};
use crate::mode::{PairLanes, Roots};
use crate::status::Status;
use crate::Model;

/// The roots of each of `methods` (approximations) at each of `models` in order: `None` where the method
/// does not apply (an `Err` of [`estimate_roots`]) or the point has no model. `table` holds the block's
/// models as columns, row `j` that of `models[j]` where it has one (whatever it holds elsewhere, a point
/// without a model reports none): the exact kernel's input too ([`super::kernel::block_eigenvalues`]).
pub(super) fn block_roots(
    methods: &[Method],
    models: &[Option<&Model>],
    table: &ModelColumns,
) -> Vec<Vec<Option<Roots>>> {
    let n = models.len();
    debug_assert_eq!(table.len(), n);
    let scalar = |m: Method| -> Vec<Option<Roots>> {
        models
            .iter()
            .map(|model| model.and_then(|model| estimate_roots(m, model).ok()))
            .collect()
    };
    let Ok(cols) = table.columns() else {
        // (Not reached: the columns are built with equal lengths.)
        return methods.iter().map(|&m| scalar(m)).collect();
    };
    let (mut re, mut im, mut low, mut status) =
        (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0u8; n]);
    let mut redo = vec![false; n];
    methods
        .iter()
        .map(|&m| {
            if !has_lane_form(m) {
                return scalar(m);
            }
            let mut out = PairOutput {
                re: &mut re,
                im: &mut im,
                low: &mut low,
                status: &mut status,
            };
            // C_D/C_L only for the methods that read it: for the others the lanes would reject a point
            // without it, which `estimate_roots` answers.
            let cd_over_cl = table.cd_over_cl().filter(|_| m.needs_drag_to_lift());
            redo.fill(false);
            for j in batch::pairs_pass(m, &cols, cd_over_cl, &mut out) {
                redo[j] = true;
            }
            models
                .iter()
                .enumerate()
                .map(|(j, model)| {
                    let model = (*model)?;
                    if redo[j] {
                        return estimate_roots(m, model).ok();
                    }
                    let osc = status[j] == Status::Oscillatory.code();
                    (osc || status[j] == Status::Real.code()).then(|| {
                        PairLanes {
                            osc,
                            re: re[j],
                            im: im[j],
                            low: low[j],
                        }
                        .roots()
                    })
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bits(r: Option<Roots>) -> Option<[u64; 4]> {
        r.map(|r| {
            let [a, b] = r.both();
            [a.re, a.im, b.re, b.im].map(f64::to_bits)
        })
    }

    /// Every point against [`estimate_roots`] of its model, bit for bit: lane groups and a remainder, points
    /// without a model, C_D/C_L given for some points only, a full-model point among Eq. (1)'s, and points
    /// the lane test of validity rejects (R_g not positive, a derivative not finite) that the scalar rule
    /// answers or declines.
    #[test]
    fn block_roots_are_estimate_roots_bit_for_bit() {
        let paper = Model::paper();
        let mut models: Vec<Option<Model>> = (0..19)
            .map(|k| {
                let mut m = paper;
                m.derivatives.rm_alpha = -0.5 + 0.03 * k as f64;
                m.derivatives.rg *= 1.0 + 0.1 * k as f64;
                Some(m)
            })
            .collect();
        models[2] = None;
        if let Some(m) = &mut models[4] {
            m.cd_over_cl = None;
        }
        if let Some(m) = &mut models[5] {
            m.derivatives.rg = -m.derivatives.rg;
        }
        if let Some(m) = &mut models[6] {
            m.derivatives.rx = f64::INFINITY;
        }
        if let Some(m) = &mut models[9] {
            m.extras[3] = 0.01;
            m.extras[2] = -0.002;
        }
        // Eq. (11)'s and Eq. (38)'s pairs real.
        for j in [12, 13] {
            if let Some(m) = &mut models[j] {
                m.cd_over_cl = Some(1.5 * (j - 11) as f64);
            }
        }
        if let Some(m) = &mut models[17] {
            m.derivatives.rg = 0.0;
        }
        let refs: Vec<Option<&Model>> = models.iter().map(Option::as_ref).collect();
        let mut overdamped = 0;
        for take in [refs.len(), 8, 11] {
            let refs = &refs[..take];
            let table = ModelColumns::from_models(refs.iter().copied());
            let got = block_roots(&Method::APPROXIMATIONS, refs, &table);
            for (m, column) in Method::APPROXIMATIONS.iter().zip(&got) {
                for (j, (model, r)) in refs.iter().zip(column).enumerate() {
                    let want = model.and_then(|model| estimate_roots(*m, model).ok());
                    assert_eq!(bits(*r), bits(want), "{m}, point {j} of {take}");
                    overdamped += usize::from(want.and_then(|w| w.damping_ratio()) >= Some(1.0));
                }
            }
        }
        assert!(overdamped > 0);
    }
}
