//! Why a closed form gives no result for a model: a result to report, not an error. Its own module because
//! both the approximations and the ratios of Eqs. (35)-(37) return it.

use crate::simd::{Lanes, Real};

/// Why a method gives no result for a model. This is a result to report, not an error.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum NotApplicable {
    /// Eqs. (11) and (38) need C_D/C_L, which the model does not give.
    #[error("needs C_D/C_L")]
    NeedsDragToLift,
    /// A denominator of the closed form vanishes (e.g. `R_M,alpha = 0` in Eq. 6, or
    /// `R_M,alpha - R_z,alpha R_M,q = 0` in Eqs. 35-37).
    #[error("singular: {0}")]
    Singular(&'static str),
    /// Eq. (33) takes the square root of `R_g R_za`, negative here (statically unstable airplane).
    #[error("no natural frequency: R_g R_za < 0 in Eq. (33)")]
    NoNaturalFrequency,
}

/// Whether a closed form applies, for one airplane (`f64`: the first reason it does not, as the scalar
/// functions report it) or lanes of them (where any reason holds), so that each closed form states its
/// conditions once, as masks, for both.
pub(crate) trait Verdict: Real {
    /// What is known so far.
    type Why: Copy;
    /// Applies (no reason yet).
    fn applies() -> Self::Why;
    /// `why`, and `reason` where `fails` holds and no earlier reason did.
    fn unless(why: Self::Why, fails: Self::Mask, reason: NotApplicable) -> Self::Why;
    /// Where some reason holds.
    fn fails(why: Self::Why) -> Self::Mask;
}

impl Verdict for f64 {
    type Why = Result<(), NotApplicable>;
    #[inline(always)]
    fn applies() -> Self::Why {
        Ok(())
    }
    #[inline(always)]
    fn unless(why: Self::Why, fails: bool, reason: NotApplicable) -> Self::Why {
        match why {
            Ok(()) if fails => Err(reason),
            why => why,
        }
    }
    #[inline(always)]
    fn fails(why: Self::Why) -> bool {
        why.is_err()
    }
}

/// Lanes: the mask of the lanes where the closed form does not apply.
impl<const L: usize> Verdict for Lanes<L> {
    type Why = <Self as Real>::Mask;
    #[inline(always)]
    fn applies() -> Self::Why {
        let zero = Self::splat(0.0);
        zero.lt(zero)
    }
    #[inline(always)]
    fn unless(why: Self::Why, fails: Self::Mask, _: NotApplicable) -> Self::Why {
        why | fails
    }
    #[inline(always)]
    fn fails(why: Self::Why) -> Self::Mask {
        why
    }
}

/// Where `x` is zero (`-0.0` too), lane-wise.
#[inline(always)]
pub(crate) fn is_zero<T: Real>(x: T) -> T::Mask {
    !x.ne(T::splat(0.0))
}
