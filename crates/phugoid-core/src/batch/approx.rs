//! An approximation's phugoid, and the sensitivities it predicts, over a batch, point by point.

use super::approx_lanes::roots_pass;
use super::{
    exact_phugoid, exact_sensitivities, parallel, with_starts, BatchOptions, BatchStats,
    DerivativeColumns, ModeOutput, SensitivityOutput,
};
use crate::approx::{self, Method};
use crate::error::InputError;
use crate::mode::ModeSolution;
use crate::sensitivity::{self, GRADIENT_LEN};
use crate::status::Status;
use crate::Model;
use num_complex::Complex64;

/// The phugoid of every point by `method`; `cd_over_cl` (one value per point) is needed by
/// `classic` and `phillips_level` (without it their points are [`Status::NotApplicable`]).
/// `Method::Exact` is [`exact_phugoid`].
pub fn approx_phugoid(
    method: Method,
    cols: &DerivativeColumns,
    cd_over_cl: Option<&[f64]>,
    out: ModeOutput,
    options: &BatchOptions,
) -> Result<BatchStats, InputError> {
    if method == Method::Exact {
        return exact_phugoid(cols, out, options);
    }
    cols.check_uniform()?;
    out.check(cols.len(), "phugoid")?;
    check_ratio(cols, cd_over_cl)?;
    if out.vector.is_none() {
        // Without a vector output the eigenvector is not built (it is most of an approximation's cost)
        // and the closed forms run over lane groups.
        return Ok(roots_over_chunks(method, cols, cd_over_cl, out, options));
    }
    let full = cols.is_full();
    over_points(cols, out, options, |i, _| {
        let model = model_at(cols, full, cd_over_cl, i)?;
        approx::estimate(method, &model).map_err(|_| Status::NotApplicable)
    })
}

/// [`approx_phugoid`] without a vector output: [`roots_pass`] over chunks on the pool `options` asks for.
fn roots_over_chunks(
    method: Method,
    cols: &DerivativeColumns,
    cd_over_cl: Option<&[f64]>,
    out: ModeOutput,
    options: &BatchOptions,
) -> BatchStats {
    let chunk = options.chunk_size.max(1);
    let jobs = with_starts(out.split(chunk), chunk);
    let work = |(start, mut o): (usize, ModeOutput)| {
        let end = start + o.re.len();
        let ratio = cd_over_cl.map(|r| &r[start..end]);
        roots_pass(method, &cols.range(start, end), ratio, &mut o);
        let mut stats = BatchStats {
            points: o.re.len(),
            ..BatchStats::default()
        };
        stats.count_status(&o);
        stats
    };
    parallel(jobs, options, work)
}

/// `cd_over_cl`, where given, has one value per point.
fn check_ratio(cols: &DerivativeColumns, cd_over_cl: Option<&[f64]>) -> Result<(), InputError> {
    match cd_over_cl {
        Some(r) if r.len() != cols.len() => Err(InputError::new(
            "derivatives.cd_over_cl (length)",
            r.len() as f64,
            "the same length as derivatives.rx",
        )),
        _ => Ok(()),
    }
}

/// Point `i` as the approximations take it (the full model's terms with the derivatives: `estimate`
/// gives the paper's methods the effective derivatives and `phillips_full` the whole model), or
/// [`Status::InvalidInput`].
pub(super) fn model_at(
    cols: &DerivativeColumns,
    full: bool,
    cd_over_cl: Option<&[f64]>,
    i: usize,
) -> Result<Model, Status> {
    let (derivatives, extras) = if full {
        let d = cols.get_full(i);
        d.validate().map_err(|_| Status::InvalidInput)?;
        (d.base, d.extras())
    } else {
        let d = cols.get(i);
        d.validate().map_err(|_| Status::InvalidInput)?;
        (d, [0.0; 8])
    };
    let model = Model {
        derivatives,
        extras,
        cd_over_cl: cd_over_cl.map(|r| r[i]),
        scales: None,
    };
    if model.cd_over_cl.is_some_and(|r| !r.is_finite()) {
        return Err(Status::InvalidInput);
    }
    Ok(model)
}

/// The phugoid sensitivities `method` predicts at every point: its root and status in `out.mode` and, when
/// asked for, its `d lambda / d R` along the sixteen derivatives per unit tau
/// ([`sensitivity::approx::phugoid_gradient`]: the closed form differentiated on duals; C_D/C_L held).
/// `cd_over_cl` as for [`approx_phugoid`]. A point where the method does not apply (or `method` has no
/// closed-form sensitivities: [`sensitivity::approx::METHODS`]) is NaN with [`Status::NotApplicable`]; at
/// or near a double root the root is written, the gradient NaN and the status [`Status::NotApplicable`],
/// as [`exact_sensitivities`]. `Method::Exact` is [`exact_sensitivities`] of the phugoid.
///
/// Errors only for slices of unequal lengths (naming the slice).
pub fn approx_sensitivities(
    method: Method,
    cols: &DerivativeColumns,
    cd_over_cl: Option<&[f64]>,
    out: SensitivityOutput,
    options: &BatchOptions,
) -> Result<BatchStats, InputError> {
    if method == Method::Exact {
        return exact_sensitivities(cols, out, None, options);
    }
    cols.check_uniform()?;
    out.check(cols.len(), "phugoid")?;
    check_ratio(cols, cd_over_cl)?;
    let full = cols.is_full();
    let chunk = options.chunk_size.max(1);
    let jobs = with_starts(out.split(chunk), chunk);
    let nan = Complex64::new(f64::NAN, f64::NAN);
    let work = |(start, mut o): (usize, SensitivityOutput)| {
        let mut stats = BatchStats {
            points: o.mode.re.len(),
            ..BatchStats::default()
        };
        for i in 0..o.mode.re.len() {
            let answer = model_at(cols, full, cd_over_cl, start + i).and_then(|m| {
                sensitivity::approx::phugoid_gradient(method, &m).ok_or(Status::NotApplicable)
            });
            let gradient = match answer {
                Ok((l, gradient)) => {
                    o.mode.re[i] = l.re;
                    o.mode.im[i] = l.im;
                    o.mode.status[i] = match gradient {
                        None => Status::NotApplicable,
                        Some(_) if l.im == 0.0 => Status::Real,
                        Some(_) => Status::Oscillatory,
                    }
                    .code();
                    gradient
                }
                Err(status) => {
                    o.mode.write_nan(i, status.code());
                    None
                }
            };
            if let Some(g) = o.gradient.as_deref_mut() {
                let g = &mut g[GRADIENT_LEN * i..GRADIENT_LEN * (i + 1)];
                match gradient {
                    Some(grad) => g.copy_from_slice(&grad),
                    None => g.fill(nan),
                }
            }
        }
        stats.count_status(&o.mode);
        stats
    };
    Ok(parallel(jobs, options, work))
}

/// The phugoid of every point by Phillips' approximation re-derived for the full model
/// ([`crate::longitudinal::phillips_full`]; with the new terms zero it is Eq. (34)'s, `phillips`):
/// [`approx_phugoid`] with [`Method::PhillipsFull`].
///
/// Errors only for slices of unequal lengths (naming the slice).
pub fn phillips_full_phugoid(
    cols: &DerivativeColumns,
    out: ModeOutput,
    options: &BatchOptions,
) -> Result<BatchStats, InputError> {
    approx_phugoid(Method::PhillipsFull, cols, None, out, options)
}

/// `point(i, with_vector)` for every point `i`, in chunks on the pool `options` asks for: its mode, or
/// the status that makes it NaN.
fn over_points<F>(
    cols: &DerivativeColumns,
    out: ModeOutput,
    options: &BatchOptions,
    point: F,
) -> Result<BatchStats, InputError>
where
    F: Fn(usize, bool) -> Result<ModeSolution, Status> + Sync + Send,
{
    debug_assert_eq!(cols.len(), out.re.len());
    let chunk = options.chunk_size.max(1);
    let jobs = with_starts(out.split(chunk), chunk);
    let work = |(start, mut o): (usize, ModeOutput)| {
        let mut stats = BatchStats {
            points: o.re.len(),
            ..BatchStats::default()
        };
        let with_vector = o.vector.is_some();
        for i in 0..o.re.len() {
            match point(start + i, with_vector) {
                Ok(m) => o.write_mode(i, &m),
                Err(status) => o.write_nan(i, status.code()),
            }
        }
        stats.count_status(&o);
        stats
    };
    Ok(parallel(jobs, options, work))
}
