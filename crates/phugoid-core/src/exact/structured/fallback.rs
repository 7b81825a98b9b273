//! [`Fallback`]: why the kernel tier declined a point (the next tier then answers).

crate::coded::coded_enum! {
    /// Why the kernel tier did not answer a point (the polished tier, then the generic one, try it next:
    /// [`crate::exact::Tier`]).
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
    pub enum Fallback {
        /// No low-frequency quadratic to start from (`c2 = 0`).
        NoStartingPoint = 1 => "no starting point",
        /// Bairstow's iteration on the phugoid or the short-period factor did not converge (steps not
        /// contracting to rounding level), or the phugoid root's residual is above its rounding bound.
        NoConvergence = 2 => "no convergence",
        /// The phugoid is a real pair with a root within 1e-3 of the short-period frequency of zero.
        NotOscillatory = 3 => "real phugoid root near zero",
        /// The two factors' undamped frequencies (or, with four real roots, the magnitudes that pair them)
        /// are equal to rounding, or the polished factors do not multiply back to the quartic.
        RootsClose = 4 => "roots close",
        /// A value is not finite (overflow), or the input is invalid (a derivative not finite, `R_g <= 0`).
        NonFinite = 5 => "non-finite",
        /// The closed-form eigenvector cancels to (nearly) zero.
        DegenerateVector = 6 => "degenerate eigenvector",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_round_trip() {
        for f in Fallback::ALL {
            assert_eq!(Fallback::from_code(f.code()), Some(f));
        }
        assert_eq!(Fallback::from_code(0), None);
        assert_eq!(Fallback::from_code(7), None);
    }
}
