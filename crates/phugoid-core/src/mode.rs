//! What a user reads off a mode's eigenvalues: oscillatory or not, divergent or not, period, frequencies,
//! damping ratio and the time to half or double amplitude.

use crate::simd::Real;
use crate::system::Eigenvector;
use crate::units::{PerSecond, PerSecondRate, PerTau, ReferenceScales, Seconds};
use num_complex::Complex64;

/// `z.norm()` (`hypot`), bit for bit, without the call where a part is zero: `hypot(x, +-0)` is `|x|`
/// (C's Annex F), the case of a real root, of the exact zeros of the rigid pair and of the product of a
/// conjugate pair (whose imaginary part cancels exactly). A NaN part still goes to `hypot`, whose NaN
/// keeps the sign it had.
#[inline]
pub(crate) fn magnitude(z: Complex64) -> f64 {
    if z.im == 0.0 && !z.re.is_nan() {
        z.re.abs()
    } else if z.re == 0.0 && !z.im.is_nan() {
        z.im.abs()
    } else {
        z.norm()
    }
}

/// [`magnitude`] of each of `z` (its `norm()`, bit for bit), with a value whose parts have the
/// magnitudes of the previous value's (the second of a conjugate pair, the rigid pair's second zero)
/// taking the previous magnitude: `hypot(x, y)` depends on `|x|` and `|y|` only (C's Annex F), so it is
/// the same bits without a second call.
pub(crate) fn norms<const N: usize>(z: &[Complex64; N]) -> [f64; N] {
    let mut previous: Option<(Complex64, f64)> = None;
    z.map(|z| {
        let n = match previous {
            Some((p, n)) if p.re.abs() == z.re.abs() && p.im.abs() == z.im.abs() => n,
            _ => magnitude(z),
        };
        previous = Some((z, n));
        n
    })
}

/// The two roots of a mode of Eq. (1) (the phugoid or the short period).
///
/// An oscillatory mode is a complex-conjugate pair, stored by its member in the upper half-plane. A mode
/// that is not oscillatory (the pair split into two real roots, e.g. at low pitch stability) is a result,
/// not an error: it is stored as its two real roots in ascending order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Roots {
    /// `lambda` and its conjugate; `lambda.im > 0`.
    Oscillatory(PerTau),
    /// Two real roots, `[smaller, larger]`.
    Real([f64; 2]),
}

impl Roots {
    /// The roots of a pair given as two (possibly complex) values, classified: a pair with nonzero imaginary
    /// parts is oscillatory (stored with `im > 0`), otherwise two real roots sorted ascending.
    pub fn from_pair(a: Complex64, b: Complex64) -> Self {
        if a.im != 0.0 || b.im != 0.0 {
            let upper = if a.im >= b.im { a } else { b };
            if upper.im > 0.0 {
                // Average with the partner's conjugate: the pair is conjugate up to rounding.
                let partner = if a.im >= b.im { b } else { a };
                let mean = 0.5 * (upper + partner.conj());
                return Roots::Oscillatory(PerTau(Complex64::new(mean.re, mean.im.abs())));
            }
        }
        let (x, y) = (a.re, b.re);
        Roots::Real(if x <= y { [x, y] } else { [y, x] })
    }

    /// From a closed form `re ± sqrt(disc)`: oscillatory when `disc < 0`, two real roots otherwise
    /// ([`PairLanes::from_discriminant`] of one lane).
    pub fn from_discriminant(re: f64, disc: f64) -> Self {
        PairLanes::from_discriminant(re, disc).roots()
    }

    /// True for a complex pair.
    pub fn is_oscillatory(&self) -> bool {
        matches!(self, Roots::Oscillatory(_))
    }

    /// True when any root has a positive real part (the motion grows).
    pub fn is_divergent(&self) -> bool {
        self.dominant().re > 0.0
    }

    /// True when every root is finite.
    pub fn is_finite(&self) -> bool {
        match self {
            Roots::Oscillatory(l) => l.0.re.is_finite() && l.0.im.is_finite(),
            Roots::Real([a, b]) => a.is_finite() && b.is_finite(),
        }
    }

    /// The root that governs the long-term motion: the upper one of a complex pair, or the real root with
    /// the larger real part (slowest decay or fastest growth). Eigenvectors are given for this root.
    pub fn dominant(&self) -> Complex64 {
        match self {
            Roots::Oscillatory(l) => l.0,
            Roots::Real([_, b]) => Complex64::new(*b, 0.0),
        }
    }

    /// The upper-half-plane eigenvalue of an oscillatory pair, `None` for real roots.
    pub fn oscillatory(&self) -> Option<PerTau> {
        match self {
            Roots::Oscillatory(l) => Some(*l),
            Roots::Real(_) => None,
        }
    }

    /// Both roots as complex values.
    pub fn both(&self) -> [Complex64; 2] {
        match self {
            Roots::Oscillatory(l) => [l.0, l.0.conj()],
            Roots::Real([a, b]) => [Complex64::new(*a, 0.0), Complex64::new(*b, 0.0)],
        }
    }

    /// Undamped natural frequency per unit tau, `sqrt(|lambda_1 lambda_2|)`.
    pub fn undamped_frequency(&self) -> f64 {
        let [a, b] = self.both();
        magnitude(a * b).sqrt()
    }

    /// Damped frequency per unit tau (imaginary part); zero for real roots.
    pub fn damped_frequency(&self) -> f64 {
        self.oscillatory().map_or(0.0, |l| l.0.im)
    }

    /// Damping ratio `-(lambda_1 + lambda_2) / (2 sqrt(lambda_1 lambda_2))`, with its sign (negative when
    /// divergent). For real roots of the same sign it is `>= 1` in magnitude; for real roots of opposite signs
    /// (a static divergence) it is undefined and `None`.
    pub fn damping_ratio(&self) -> Option<f64> {
        let [a, b] = self.both();
        let product = (a * b).re;
        if product > 0.0 {
            // `+ 0.0` turns the -0.0 of an undamped pair into 0.0 for reports.
            Some(-(a + b).re / (2.0 * product.sqrt()) + 0.0)
        } else {
            None
        }
    }

    /// Time to half amplitude (convergent) or to double amplitude (divergent), in units of tau, from the
    /// dominant root: `ln 2 / |Re lambda|`. `None` for a neutral mode.
    pub fn amplitude_time(&self) -> Option<AmplitudeTime<f64>> {
        let re = self.dominant().re;
        let t = std::f64::consts::LN_2 / re.abs();
        if re < 0.0 {
            Some(AmplitudeTime::Half(t))
        } else if re > 0.0 {
            Some(AmplitudeTime::Double(t))
        } else {
            None
        }
    }
}

/// The time for the amplitude to halve or to double.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AmplitudeTime<T> {
    /// Convergent mode: time to half amplitude.
    Half(T),
    /// Divergent mode: time to double amplitude.
    Double(T),
}

/// A mode's roots and the eigenvector of its dominant root (see [`Roots::dominant`]), normalized as the
/// paper prints eigenvectors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeSolution {
    /// The pair of roots.
    pub roots: Roots,
    /// The eigenvector of the dominant root, where the method gives one.
    pub eigenvector: Option<Eigenvector>,
}

/// Dimensional characteristics of a mode, from its roots and the reference scales.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeCharacteristics {
    /// The dominant eigenvalue in 1/s.
    pub eigenvalue: PerSecond,
    /// Period `2 pi / omega_d`; `None` when not oscillatory.
    pub period: Option<Seconds>,
    /// Damped angular frequency.
    pub damped_frequency: PerSecondRate,
    /// Undamped natural angular frequency.
    pub undamped_frequency: PerSecondRate,
    /// Damping ratio with its sign (see [`Roots::damping_ratio`]).
    pub damping_ratio: Option<f64>,
    /// Time to half or double amplitude.
    pub amplitude_time: Option<AmplitudeTime<Seconds>>,
    /// Complex pair or not.
    pub oscillatory: bool,
    /// Growing or not.
    pub divergent: bool,
}

impl ModeCharacteristics {
    /// Characteristics of `roots` in seconds through `scales`.
    pub fn new(roots: &Roots, scales: &ReferenceScales) -> Self {
        let damped = scales.rate_per_second(roots.damped_frequency());
        Self {
            eigenvalue: scales.per_second(PerTau(roots.dominant())),
            period: roots
                .oscillatory()
                .map(|_| Seconds(2.0 * std::f64::consts::PI / damped.0)),
            damped_frequency: damped,
            undamped_frequency: scales.rate_per_second(roots.undamped_frequency()),
            damping_ratio: roots.damping_ratio(),
            amplitude_time: roots.amplitude_time().map(|t| match t {
                AmplitudeTime::Half(t) => AmplitudeTime::Half(scales.seconds(t)),
                AmplitudeTime::Double(t) => AmplitudeTime::Double(scales.seconds(t)),
            }),
            oscillatory: roots.is_oscillatory(),
            divergent: roots.is_divergent(),
        }
    }
}

/// A closed form's pair of roots for one airplane (`f64`) or lanes of them ([`Real`]): what [`Roots`]
/// holds, with the kind as a mask, so that a closed form is written once for both.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PairLanes<T: Real> {
    /// Where the pair is complex (the upper root is `re + i im`).
    pub osc: T::Mask,
    /// The real part of the dominant root: of the upper root, or the larger real root.
    pub re: T,
    /// The imaginary part of the upper root; zero for real roots.
    pub im: T,
    /// The smaller real root (where the pair is real).
    pub low: T,
}

impl<T: Real> PairLanes<T> {
    /// `re ± sqrt(disc)`: oscillatory where `disc < 0`, two real roots elsewhere (NaN: real, not finite).
    #[inline(always)]
    pub(crate) fn from_discriminant(re: T, disc: T) -> Self {
        let zero = T::splat(0.0);
        let osc = disc.lt(zero);
        let s = disc.sqrt();
        Self {
            osc,
            re: T::select(osc, re, re + s),
            im: T::select(osc, (-disc).sqrt(), zero),
            low: re - s,
        }
    }

    /// The complex pair `re ± i im` (whatever the sign of `im`).
    #[inline(always)]
    pub(crate) fn oscillatory(re: T, im: T) -> Self {
        let zero = T::splat(0.0);
        Self {
            osc: zero.le(zero),
            re,
            im,
            low: re,
        }
    }

    /// Where both roots are finite ([`Roots::is_finite`]).
    #[inline(always)]
    pub(crate) fn finite(&self) -> T::Mask {
        self.re.finite() & ((self.osc & self.im.finite()) | (!self.osc & self.low.finite()))
    }
}

impl PairLanes<f64> {
    /// The pair as [`Roots`].
    #[inline(always)]
    pub(crate) fn roots(self) -> Roots {
        if self.osc {
            Roots::Oscillatory(PerTau(Complex64::new(self.re, self.im)))
        } else {
            Roots::Real([self.low, self.re])
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`magnitude`] and [`norms`] against `norm()` bit for bit: zero parts of either sign, subnormal,
    /// huge, infinite and NaN parts, conjugates and sign flips of the previous value, and values with
    /// no shared magnitude.
    #[test]
    fn magnitudes_are_norm_bit_for_bit() {
        let special = [
            0.0,
            -0.0,
            f64::MIN_POSITIVE / 8.0,
            1e-300,
            3.0e-3,
            -0.7,
            1.0,
            4.0,
            1e300,
            f64::MAX,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        // A fixed sequence of varied values (an LCG's bits as doubles in a wide range).
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            let mantissa = (state >> 12) as f64 / (1u64 << 52) as f64 - 0.5;
            mantissa * 10f64.powi((state % 41) as i32 - 20)
        };
        let mut values: Vec<f64> = special.to_vec();
        values.extend((0..400).map(|_| next()));
        let bits = |x: f64| x.to_bits();
        let mut checked = 0;
        for &re in &values {
            for &im in values.iter().step_by(7) {
                let z = Complex64::new(re, im);
                assert_eq!(bits(magnitude(z)), bits(z.norm()), "{z}");
                let ws = [
                    z,
                    z.conj(),
                    -z,
                    Complex64::new(im, re),
                    Complex64::new(next(), im),
                ];
                let got = norms(&ws);
                for (w, n) in ws.iter().zip(got) {
                    assert_eq!(bits(n), bits(w.norm()), "{w} after {z}");
                    checked += 1;
                }
            }
        }
        assert!(checked > 10_000);
    }
}
