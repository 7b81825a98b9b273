//! The levels of many points at once, over columns (sweep columns, NumPy arrays), without allocating per
//! point: the same band functions as the verdicts, without the reasons.

use super::criteria::{self, ClassGroup, ModeMeasures};
use super::{Category, Class};
use crate::error::InputError;
use crate::mode::Roots;
use num_complex::Complex64;

/// The level code written for a point whose inputs are not finite (or whose n/alpha is not positive):
/// no band was applied. Levels are written as 1-4.
pub const NOT_JUDGED: u8 = 0;

/// One mode per point, in 1/s: the upper-half-plane root of a complex pair, or the larger real root of a
/// real pair (`im = 0`), as the batch and sweep columns give them.
#[derive(Debug, Clone, Copy)]
pub struct ModeColumns<'a> {
    /// Real part of the upper root, or the larger real root, 1/s.
    pub re: &'a [f64],
    /// Imaginary part of the upper root (`> 0`), or `0` for a real pair, 1/s.
    pub im: &'a [f64],
    /// The smaller real root of a real pair, 1/s (read only where `im == 0`). A real pair's damping ratio
    /// and frequency need both roots: without this column a real short period is [`NOT_JUDGED`]. The
    /// phugoid's level depends on the larger root only, so it does not need it.
    pub smaller_real: Option<&'a [f64]>,
}

impl ModeColumns<'_> {
    fn len(&self) -> usize {
        self.re.len()
    }

    /// The roots of point `i`, `None` when a real pair's smaller root is not given.
    fn roots(&self, i: usize) -> Option<Roots> {
        let (re, im) = (self.re[i], self.im[i]);
        if im != 0.0 {
            let l = Complex64::new(re, im.abs());
            return Some(Roots::from_pair(l, l.conj()));
        }
        let other = self.smaller_real?[i];
        Some(Roots::Real(if other <= re {
            [other, re]
        } else {
            [re, other]
        }))
    }

    fn check(&self, n: usize, what: &str) -> Result<(), InputError> {
        let lengths = [
            ("re", self.re.len()),
            ("im", self.im.len()),
            ("smaller_real", self.smaller_real.map_or(n, <[f64]>::len)),
        ];
        check_lengths(what, &lengths, n)
    }
}

/// Where the levels go: one code per point (1-4, or [`NOT_JUDGED`]).
#[derive(Debug)]
pub struct LevelColumns<'a> {
    /// `exact_phugoid_level` (3.2.1.2).
    pub phugoid: &'a mut [u8],
    /// `exact_short_period_level`: the worse of Table IV and Figures 1-3 (Table IV alone without n/alpha).
    pub short_period: &'a mut [u8],
}

fn check_lengths(what: &str, lengths: &[(&str, usize)], n: usize) -> Result<(), InputError> {
    for (name, len) in lengths {
        if *len != n {
            return Err(InputError::new(
                format!("{what}.{name} (length)"),
                *len as f64,
                "the number of points",
            ));
        }
    }
    Ok(())
}

/// The phugoid and short-period levels of every point for one flight-phase category (and class, for the
/// Category C frequency floors; see [`ClassGroup::of`]), from the modes' roots in 1/s and, when known,
/// n/alpha in g/rad. Errors: columns of different lengths.
pub fn levels(
    phugoid: ModeColumns<'_>,
    short_period: ModeColumns<'_>,
    n_alpha: Option<&[f64]>,
    category: Category,
    class: Option<Class>,
    out: LevelColumns<'_>,
) -> Result<(), InputError> {
    levels_by_category(
        phugoid,
        short_period,
        n_alpha,
        &[category],
        class,
        out.phugoid,
        &mut [out.short_period],
    )
}

/// [`levels`] for several categories at once, `short_period[k]` for `categories[k]`: each point's
/// phugoid level (no category changes it) and short-period measures are computed once, the categories'
/// bands applied to them. Errors: columns of different lengths, or not one short-period column per
/// category.
pub fn levels_by_category(
    phugoid: ModeColumns<'_>,
    short_period: ModeColumns<'_>,
    n_alpha: Option<&[f64]>,
    categories: &[Category],
    class: Option<Class>,
    phugoid_out: &mut [u8],
    short_period_out: &mut [&mut [u8]],
) -> Result<(), InputError> {
    let n = phugoid.len();
    phugoid.check(n, "phugoid")?;
    short_period.check(n, "short_period")?;
    check_lengths(
        "levels",
        &[
            ("n_alpha", n_alpha.map_or(n, <[f64]>::len)),
            ("phugoid", phugoid_out.len()),
        ],
        n,
    )?;
    for out in short_period_out.iter() {
        check_lengths("levels", &[("short_period", out.len())], n)?;
    }
    check_lengths(
        "levels",
        &[("short_period (columns)", short_period_out.len())],
        categories.len(),
    )?;
    let (group, _) = ClassGroup::of(class);
    for i in 0..n {
        phugoid_out[i] = phugoid_code(&phugoid, i);
        let na = n_alpha.map(|c| c[i]);
        let measures = short_period_measures(&short_period, i, na);
        for (out, category) in short_period_out.iter_mut().zip(categories) {
            out[i] = measures.map_or(NOT_JUDGED, |m| short_period_code(&m, na, *category, group));
        }
    }
    Ok(())
}

fn phugoid_code(cols: &ModeColumns<'_>, i: usize) -> u8 {
    let (re, im) = (cols.re[i], cols.im[i]);
    if !(re.is_finite() && im.is_finite()) {
        return NOT_JUDGED;
    }
    // The level of a real pair depends on its larger root only: stand it in for both.
    let roots = if im != 0.0 {
        let l = Complex64::new(re, im.abs());
        Roots::from_pair(l, l.conj())
    } else {
        Roots::Real([re, re])
    };
    criteria::phugoid_level(&ModeMeasures::from_roots_per_second(&roots))
        .0
        .number()
}

/// The short period's measures at point `i`, `None` where it is not judged (a root or n/alpha not given
/// or not finite, n/alpha not positive).
fn short_period_measures(
    cols: &ModeColumns<'_>,
    i: usize,
    n_alpha: Option<f64>,
) -> Option<ModeMeasures> {
    let roots = cols.roots(i)?;
    if !roots.is_finite() || n_alpha.is_some_and(|n| !(n.is_finite() && n > 0.0)) {
        return None;
    }
    Some(ModeMeasures::from_roots_per_second(&roots))
}

/// The short-period level of measures `m` for `category`: the worse of Table IV and, with n/alpha,
/// Figures 1-3.
fn short_period_code(
    m: &ModeMeasures,
    n_alpha: Option<f64>,
    category: Category,
    group: ClassGroup,
) -> u8 {
    let damping = criteria::damping_level(m.damping_ratio, category);
    let level = match n_alpha {
        Some(n) => damping.worst(criteria::cap_level(m.omega_sp(), n, category, group)),
        None => damping,
    };
    level.number()
}
