//! Phillips' improved approximation: Eqs. (16)-(17), (20), (22)-(34) and (38).
//!
//! Every complex quantity here is the one for the upper sign of `±`/`∓` in the paper, i.e. for the phugoid
//! eigenvalue in the upper half-plane; the lower-sign values are the conjugates.

use super::NotApplicable;
use crate::applicability::{is_zero, Verdict};
use crate::damping::{checked_denominator, PhugoidRatios};
use crate::mode::{ModeSolution, PairLanes, Roots};
use crate::simd::{Complex, Real};
use crate::system::{normalize, Eigenvector};
use crate::Derivatives;
use num_complex::Complex64;

/// The complex coefficients `R_xc`, `R_zc` that relate Δα and Δq to Δv (Eq. 15).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ComplexCoefficients {
    /// `R_xc`: Δα = R_xc Δv.
    pub rxc: Complex64,
    /// `R_zc`: Δq = R_zc Δv.
    pub rzc: Complex64,
}

fn denominator(d: &Derivatives) -> Result<f64, NotApplicable> {
    let (den, why) = checked_denominator(d.rz_alpha, d.rm_alpha, d.rm_q, Ok(()));
    why.map(|()| den)
}

/// `R_xa = R_z R_M,q / (R_M,alpha - R_z,alpha R_M,q)`, Eq. (25).
pub fn rxa(d: &Derivatives) -> Result<f64, NotApplicable> {
    Ok(d.rz * d.rm_q / denominator(d)?)
}

/// `R_za = -R_z R_M,alpha / (R_M,alpha - R_z,alpha R_M,q)`, Eq. (26).
pub fn rza(d: &Derivatives) -> Result<f64, NotApplicable> {
    Ok(-d.rz * d.rm_alpha / denominator(d)?)
}

/// `R_xp = (R_M,alpha + R_M,q^2) / (R_M,q (R_M,alpha - R_z,alpha R_M,q))`, Eq. (27).
pub fn rxp(d: &Derivatives) -> Result<f64, NotApplicable> {
    if d.rm_q == 0.0 {
        return Err(NotApplicable::Singular("R_M,q = 0 in Eq. (27)"));
    }
    Ok((d.rm_alpha + d.rm_q * d.rm_q) / (d.rm_q * denominator(d)?))
}

/// `R_zp = (R_z,alpha + R_M,q) / (R_M,alpha - R_z,alpha R_M,q)`, Eq. (28).
pub fn rzp(d: &Derivatives) -> Result<f64, NotApplicable> {
    Ok((d.rz_alpha + d.rm_q) / denominator(d)?)
}

/// The dimensionless undamped natural frequency `w_n = sqrt(R_g R_za)`, Eq. (33).
pub fn natural_frequency(d: &Derivatives) -> Result<f64, NotApplicable> {
    let (den, why) = checked_denominator(d.rz_alpha, d.rm_alpha, d.rm_q, Ok(()));
    let (wn, why) = natural_frequency_of(d.rz, d.rg, d.rm_alpha, den, why);
    why.map(|()| wn)
}

/// [`natural_frequency`] of one airplane or lanes of them, `den` the denominator of Eq. (26)
/// ([`checked_denominator`]), with `why` updated where `R_g R_za < 0` (no natural frequency).
#[inline(always)]
fn natural_frequency_of<T: Verdict>(rz: T, rg: T, rm_alpha: T, den: T, why: T::Why) -> (T, T::Why) {
    // Eqs. (26), (33).
    let w2 = rg * (-rz * rm_alpha / den);
    let why = T::unless(
        why,
        !T::splat(0.0).le(w2),
        NotApplicable::NoNaturalFrequency,
    );
    (w2.sqrt(), why)
}

/// Eqs. (16)-(17) of one airplane or lanes of them, `den` = `R_M,alpha - R_z,alpha R_M,q`: `(R_xc, R_zc)`
/// (see [`ComplexCoefficients::exact`]).
#[inline(always)]
fn exact_coefficients<T: Real>(
    rz: T,
    rz_alpha: T,
    rm_alpha: T,
    rm_q: T,
    den: T,
    wn: T,
) -> (Complex<T>, Complex<T>) {
    let big_d = Complex::new(den + wn * wn, wn * (rz_alpha + rm_q));
    (
        Complex::new(rz * rm_q, -rz * wn).div(big_d),
        Complex::new(-rz * rm_alpha, T::splat(0.0)).div(big_d),
    )
}

impl ComplexCoefficients {
    /// Eqs. (16)-(17), exact in `w_n`:
    /// `R_xc = R_z (R_M,q - i w_n) / D`, `R_zc = -R_z R_M,alpha / D`, with
    /// `D = R_M,alpha - R_z,alpha R_M,q + w_n^2 + i w_n (R_z,alpha + R_M,q)`.
    pub fn exact(d: &Derivatives, wn: f64) -> Self {
        let (rxc, rzc) = exact_coefficients(
            d.rz,
            d.rz_alpha,
            d.rm_alpha,
            d.rm_q,
            d.pitch_denominator(),
            wn,
        );
        Self {
            rxc: Complex64::new(rxc.re, rxc.im),
            rzc: Complex64::new(rzc.re, rzc.im),
        }
    }

    /// Eqs. (23)-(24), first order in `w_n`: `R_xc = R_xa (1 - i w_n R_xp)`, `R_zc = R_za (1 - i w_n R_zp)`
    /// (Eqs. 25-28). The paper's printed approximate eigenvector (Results, Eqs. 20 and 38) is computed
    /// with these, with `w_n` from Eq. (33).
    pub fn linearized(d: &Derivatives, wn: f64) -> Result<Self, NotApplicable> {
        Ok(Self {
            rxc: rxa(d)? * Complex64::new(1.0, -wn * rxp(d)?),
            rzc: rza(d)? * Complex64::new(1.0, -wn * rzp(d)?),
        })
    }
}

/// Eq. (22): the roots of `lambda^2 - (R_x + R_x,alpha R_xc) lambda + R_g R_zc = 0` (Eq. 21). The coefficients
/// are complex, so the two roots are not conjugates; the one in the upper half-plane is the phugoid
/// eigenvalue for the upper sign. Where neither root lies above the real axis the approximation predicts
/// no oscillation and the real parts of both roots are returned.
pub fn eq22(d: &Derivatives, c: &ComplexCoefficients) -> Roots {
    let cx = |z: Complex64| Complex::new(z.re, z.im);
    eq22_pair(d.rx, d.rx_alpha, d.rg, cx(c.rxc), cx(c.rzc)).roots()
}

/// [`eq22`] of one airplane or lanes of them: `b = (R_x + R_x,alpha R_xc) / 2`, `lambda = b ± sqrt(b^2 -
/// R_g R_zc)` with the algebraic square root of [`Complex::sqrt`], the root with the larger imaginary
/// part where it is above the real axis, else the real parts of both.
#[inline(always)]
pub(crate) fn eq22_pair<T: Real>(
    rx: T,
    rx_alpha: T,
    rg: T,
    rxc: Complex<T>,
    rzc: Complex<T>,
) -> PairLanes<T> {
    let zero = T::splat(0.0);
    let half = T::splat(0.5);
    let b = Complex::new(rx + rx_alpha * rxc.re, rx_alpha * rxc.im).scale(half);
    let s = b.mul(b).sub(rzc.scale(rg)).sqrt();
    let (r1, r2) = (b.add(s), b.sub(s));
    let first = r2.im.le(r1.im);
    let upper = Complex::new(
        T::select(first, r1.re, r2.re),
        T::select(first, r1.im, r2.im),
    );
    let osc = zero.lt(upper.im);
    // Real roots: the real parts in order (a NaN puts the second first, as `Roots::from_pair`).
    let ordered = r1.re.le(r2.re);
    let (low, high) = (
        T::select(ordered, r1.re, r2.re),
        T::select(ordered, r2.re, r1.re),
    );
    PairLanes {
        osc,
        re: T::select(osc, upper.re, high),
        im: T::select(osc, upper.im, zero),
        low: T::select(osc, upper.re, low),
    }
}

/// The `phillips_quadratic` roots of one airplane or lanes of them (`d` in the order of
/// [`Derivatives::to_array`]): Eq. (22) with the coefficients of Eqs. (16)-(17) at `w_n` of Eq. (33),
/// through the same code as [`natural_frequency`] and [`ComplexCoefficients::exact`].
#[inline(always)]
pub(crate) fn quadratic_pair<T: Verdict>(d: &[T; 8], why: T::Why) -> (PairLanes<T>, T::Why) {
    let [rx, rz, _, rg, rx_alpha, rz_alpha, rm_alpha, rm_q] = *d;
    let (den, why) = checked_denominator(rz_alpha, rm_alpha, rm_q, why);
    let (wn, why) = natural_frequency_of(rz, rg, rm_alpha, den, why);
    let (rxc, rzc) = exact_coefficients(rz, rz_alpha, rm_alpha, rm_q, den, wn);
    (eq22_pair(rx, rx_alpha, rg, rxc, rzc), why)
}

/// Eq. (29): Eq. (22) with the first-order coefficients of Eqs. (23)-(24) and `w_n` of Eq. (33).
pub fn eq29(d: &Derivatives) -> Result<Roots, NotApplicable> {
    let c = ComplexCoefficients::linearized(d, natural_frequency(d)?)?;
    Ok(eq22(d, &c))
}

/// Eq. (32): `lambda = b + w_n R_zp sqrt(R_g R_za) / 2 ± i sqrt(R_g R_za - b^2)`, with
/// `b = (R_x + R_x,alpha R_xa) / 2` and `w_n` of Eq. (33).
///
/// The paper typesets the phase term as `(w_n R_zp) sqrt(R_g R_za / 2)`; the sentence that follows it, the
/// expansion of Eq. (31) and Eq. (34) all give `w_n R_zp sqrt(R_g R_za) / 2`, which is what is used.
pub fn eq32(d: &Derivatives) -> Result<Roots, NotApplicable> {
    let wn = natural_frequency(d)?;
    let b = 0.5 * (d.rx + d.rx_alpha * rxa(d)?);
    let w2 = d.rg * rza(d)?;
    let phase = 0.5 * wn * rzp(d)? * w2.sqrt();
    Ok(Roots::from_discriminant(b + phase, b * b - w2))
}

/// Eq. (34): `lambda = (R_z/2) {[(R_x/R_z) + R_d - R_p] ± i sqrt(-(4 R_g/R_z) R_s - [(R_x/R_z) + R_d]^2)}`,
/// with the ratios of Eqs. (35)-(37).
pub fn eq34(d: &Derivatives, r: &PhugoidRatios) -> Result<Roots, NotApplicable> {
    let (pair, why) = eq34_pair(&d.to_array(), r, Ok(()));
    why.map(|()| pair.roots())
}

/// [`eq34`] of one airplane or lanes of them (`d` in the order of [`Derivatives::to_array`]).
#[inline(always)]
pub(crate) fn eq34_pair<T: Verdict>(
    d: &[T; 8],
    r: &PhugoidRatios<T>,
    why: T::Why,
) -> (PairLanes<T>, T::Why) {
    let [rx, rz, _, rg, ..] = *d;
    let why = T::unless(
        why,
        is_zero(rz),
        NotApplicable::Singular("R_z = 0 in Eq. (34)"),
    );
    let h = T::splat(0.5) * rz;
    let x = rx / rz + r.pitch_damping;
    let under = -(T::splat(4.0) * rg / rz) * r.stability - x * x;
    let pair = PairLanes::from_discriminant(h * (x - r.phase_divergence), -h * h * under);
    (pair, why)
}

/// Eq. (38), level flight with thrust independent of airspeed and aligned with the flight direction:
/// `lambda = R_g {[-(C_D/C_L) - R_d + R_p] ± i sqrt(2 R_s - [(C_D/C_L) + R_d]^2)}`.
pub fn eq38(d: &Derivatives, cd_over_cl: f64, r: &PhugoidRatios) -> Roots {
    eq38_pair(d.rg, cd_over_cl, r).roots()
}

/// [`eq38`] of one airplane or lanes of them.
#[inline(always)]
pub(crate) fn eq38_pair<T: Real>(rg: T, cd_over_cl: T, r: &PhugoidRatios<T>) -> PairLanes<T> {
    let x = cd_over_cl + r.pitch_damping;
    PairLanes::from_discriminant(
        rg * (-x + r.phase_divergence),
        -rg * rg * (T::splat(2.0) * r.stability - x * x),
    )
}

/// Eq. (20): `(lambda, R_xc lambda, R_zc lambda, 1, R_xc - R_zc / lambda, R_zc)`.
pub fn eigenvector(lambda: Complex64, c: &ComplexCoefficients) -> Option<Eigenvector> {
    normalize(&Eigenvector::new(
        lambda,
        c.rxc * lambda,
        c.rzc * lambda,
        Complex64::new(1.0, 0.0),
        c.rxc - c.rzc / lambda,
        c.rzc,
    ))
}

/// The eigenvector of Eq. (20) with the coefficients of Eqs. (23)-(24), where the roots are oscillatory.
fn with_linearized_vector(d: &Derivatives, roots: Roots) -> Result<ModeSolution, NotApplicable> {
    let eigenvector = match roots.oscillatory() {
        Some(l) => eigenvector(
            l.0,
            &ComplexCoefficients::linearized(d, natural_frequency(d)?)?,
        ),
        None => None,
    };
    Ok(ModeSolution { roots, eigenvector })
}

/// The `phillips` method: Eq. (34) with the eigenvector of Eq. (20) (coefficients of Eqs. 23-24).
pub fn phillips(d: &Derivatives) -> Result<ModeSolution, NotApplicable> {
    let roots = eq34(d, &PhugoidRatios::new(d)?)?;
    with_linearized_vector(d, roots)
}

/// The `phillips_level` method: Eq. (38) with the eigenvector of Eq. (20) (coefficients of Eqs. 23-24).
pub fn phillips_level(d: &Derivatives, cd_over_cl: f64) -> Result<ModeSolution, NotApplicable> {
    let roots = eq38(d, cd_over_cl, &PhugoidRatios::new(d)?);
    with_linearized_vector(d, roots)
}

/// The `phillips_quadratic` method: Eq. (22) with the coefficients of Eqs. (16)-(17) at `w_n` of Eq. (33)
/// ([`phillips_quadratic_roots`]), and the eigenvector of Eq. (20) with the same coefficients.
pub fn phillips_quadratic(d: &Derivatives) -> Result<ModeSolution, NotApplicable> {
    let roots = phillips_quadratic_roots(d)?;
    let c = ComplexCoefficients::exact(d, natural_frequency(d)?);
    Ok(ModeSolution {
        roots,
        eigenvector: roots.oscillatory().and_then(|l| eigenvector(l.0, &c)),
    })
}

/// The roots of [`phillips_quadratic`] alone (no eigenvector): [`quadratic_pair`] of one airplane.
pub fn phillips_quadratic_roots(d: &Derivatives) -> Result<Roots, NotApplicable> {
    let (pair, why) = quadratic_pair(&d.to_array(), Ok(()));
    why.map(|()| pair.roots())
}
