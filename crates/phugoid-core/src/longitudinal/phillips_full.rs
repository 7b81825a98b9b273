//! `phillips_full`: Phillips' approximation (Eqs. 13-34) re-derived for the full model, keeping alpha-dot,
//! the pitch-rate forces, the speed derivatives (R_x,u and R_z,u in the v row, R_M,u in the alpha-q
//! balance) and the climb angle. The derivation, step by step with the paper's equation numbers, is
//! `docs/phillips-full.md`.
//!
//! With `m = 1 - R_z,alphadot`, `z = 1 + R_z,q`, `(S, C) = (sin gamma0, cos gamma0)`:
//!
//! ```text
//! D_f  = z R_M,alpha - R_z,alpha R_M,q                      (Eq. 35's denominator)
//! s_f  = R_z,alpha + m R_M,q + z R_M,alphadot                 (Eq. 28's numerator)
//! k    = C - (R_x / R_z) S                                     (climb factor)
//! R_s  = [k R_M,alpha - R_M,u (C R_z,alpha - S R_x,alpha) / R_z] / D_f                      (Eq. 35)
//! R_d  = [R_x,alpha R_M,q + R_M,alpha (R_g S / R_z - R_x,q)
//!         + R_M,u (R_x,q R_z,alpha - z R_x,alpha) / R_z] / D_f                              (Eq. 36)
//! R_p  = R_g [R_s s_f - k R_M,alphadot - m C R_M,u / R_z] / D_f                             (Eq. 37)
//! ```
//!
//! and the eigenvalue is Eq. (34) with these ratios. The eigenvector is Eq. (20) with the coefficients of
//! Eqs. (23)-(28) in their full form and the climb's feedback of theta into the normal-force balance.
//!
//! Still neglected (as in the paper): the thrust's part of R_M in the alpha and q rows (Eq. 14); the
//! damping of alpha and q (Eq. 14); the squares of the phugoid frequency in Eqs. (16)-(17) (Eqs. 23-24);
//! the phase of the coefficients in the linear term of Eq. (21) (Eq. 30); the expansion of the square root
//! (Eq. 31).

use super::derivatives::FullDerivatives;
use crate::applicability::{is_zero, Verdict};
use crate::approx::phillips::{self, ComplexCoefficients};
use crate::approx::NotApplicable;
use crate::damping::PhugoidRatios;
use crate::exact::structured::{plus, Extras, FullInput};
use crate::mode::{ModeSolution, PairLanes, Roots};
use crate::system::{normalize, Eigenvector};
use num_complex::Complex64;

/// What `phillips_full` neglects, for reports.
pub const NEGLECTS: &str = "the thrust's R_M (offset from the CG) in the alpha and q rows; the damping of \
    alpha and q; the squared phugoid frequency in the alpha-q balance; the phase of the linear coefficient; the \
    square-root expansion (Eqs. 14, 23-24, 30-31)";

/// The quantities shared by the ratios and the eigenvector coefficients.
struct Parts<T> {
    /// `D_f = z R_M,alpha - R_z,alpha R_M,q`.
    den: T,
    /// `s_f = R_z,alpha + m R_M,q + z R_M,alphadot`.
    s: T,
    /// `k = C - (R_x/R_z) S`.
    climb: T,
}

fn parts(d: &FullDerivatives) -> Result<Parts<f64>, NotApplicable> {
    let f = FullInput::of(d);
    let (p, why) = parts_of(&f.x, &f.e, Ok(()));
    why.map(|()| p)
}

/// [`Parts`] of one airplane or lanes of them: `x` the effective derivatives
/// ([`FullDerivatives::effective`], in the order of [`crate::Derivatives::to_array`]), `e` the other
/// terms.
#[inline(always)]
fn parts_of<T: Verdict>(x: &[T; 8], e: &Extras<T>, why: T::Why) -> (Parts<T>, T::Why) {
    let [rx, rz, _, _, _, rz_alpha, rm_alpha, rm_q] = *x;
    let one = T::splat(1.0);
    let z = plus(one, e.rz_q);
    let den = z * rm_alpha - rz_alpha * rm_q;
    let why = T::unless(
        why,
        is_zero(den) | !den.finite(),
        NotApplicable::Singular("(1 + R_z,q) R_M,alpha - R_z,alpha R_M,q = 0"),
    );
    let climb = T::select(e.sin.ne(T::splat(0.0)), e.cos - (rx / rz) * e.sin, e.cos);
    let mass_factor = one - e.rz_alpha_dot;
    let p = Parts {
        den,
        s: plus(rz_alpha + mass_factor * rm_q, z * e.rm_alpha_dot),
        climb,
    };
    (p, why)
}

/// The ratios R_s, R_d, R_p of Eqs. (35)-(37) for the full model (see the module documentation); with
/// every new term zero they are [`PhugoidRatios::new`]'s bit for bit.
pub fn ratios(d: &FullDerivatives) -> Result<PhugoidRatios, NotApplicable> {
    let f = FullInput::of(d);
    let (r, why) = ratios_of(&f.x, &f.e, d.rm_u, Ok(()));
    why.map(|()| r)
}

/// [`ratios`] of one airplane or lanes of them (`x`, `e` as [`parts_of`]; `rm_u` is R_M,u).
#[inline(always)]
pub(crate) fn ratios_of<T: Verdict>(
    x: &[T; 8],
    e: &Extras<T>,
    rm_u: T,
    why: T::Why,
) -> (PhugoidRatios<T>, T::Why) {
    let [_, rz, _, rg, rx_alpha, rz_alpha, rm_alpha, rm_q] = *x;
    let (p, why) = parts_of(x, e, why);
    let (sin, cos) = (e.sin, e.cos);
    let zero = T::splat(0.0);
    let one = T::splat(1.0);
    let climbing = sin.ne(zero);
    let stability = p.climb * (rm_alpha / p.den);
    let gravity_turn = T::select(climbing, rg * sin / rz, zero);
    let pitch = plus(rx_alpha * rm_q, rm_alpha * plus(gravity_turn, -e.rx_q));
    // R_M,u in the q row: the speed change's pitching moment moves alpha and q (Eqs. 15'-17').
    let speed = rm_u.ne(zero);
    let tilt = T::select(climbing, cos * rz_alpha - sin * rx_alpha, cos * rz_alpha);
    let z = plus(one, e.rz_q);
    let mass_factor = one - e.rz_alpha_dot;
    let stability = T::select(speed, stability - rm_u * tilt / (rz * p.den), stability);
    let pitch = T::select(
        speed,
        pitch + rm_u * (e.rx_q * rz_alpha - z * rx_alpha) / rz,
        pitch,
    );
    let speed_phase = T::select(speed, -(rg * (mass_factor * cos * rm_u / rz)), zero);
    let phase = plus(rg * stability * p.s, -(rg * p.climb * e.rm_alpha_dot));
    let r = PhugoidRatios {
        stability,
        pitch_damping: pitch / p.den,
        phase_divergence: plus(phase, speed_phase) / p.den,
    };
    (r, why)
}

/// The phugoid roots of `phillips_full`: Eq. (34) with the full model's R_x, R_z and [`ratios`].
pub fn roots(d: &FullDerivatives) -> Result<Roots, NotApplicable> {
    let f = FullInput::of(d);
    let (pair, why) = pair(&f.x, &f.e, d.rm_u, Ok(()));
    why.map(|()| pair.roots())
}

/// [`roots`] of one airplane or lanes of them (arguments as [`ratios_of`]).
#[inline(always)]
pub(crate) fn pair<T: Verdict>(
    x: &[T; 8],
    e: &Extras<T>,
    rm_u: T,
    why: T::Why,
) -> (PairLanes<T>, T::Why) {
    let (r, why) = ratios_of(x, e, rm_u, why);
    phillips::eq34_pair(x, &r, why)
}

/// The dimensionless undamped natural frequency, Eq. (33'): `w_n^2 = -R_g R_z R_s` with the full model's
/// R_s ([`ratios`]); `w_n = sqrt(R_g k R_za)`, `R_za = -R_z R_M,alpha / D_f`, where R_M,u is zero.
pub fn natural_frequency(d: &FullDerivatives) -> Result<f64, NotApplicable> {
    let e = d.effective();
    let w2 = if d.rm_u == 0.0 {
        let p = parts(d)?;
        let rza = -e.rz * e.rm_alpha / p.den;
        e.rg * (p.climb * rza)
    } else {
        -(e.rg * e.rz * ratios(d)?.stability)
    };
    if w2 >= 0.0 {
        Ok(w2.sqrt())
    } else {
        Err(NotApplicable::NoNaturalFrequency)
    }
}

/// Eqs. (23')-(28'): `R_xc = R_xa (1 - i w_n R_xp)`, `R_zc = R_za (1 - i w_n R_zp)`, alpha and q per unit
/// `v` before the climb's theta feedback (see [`eigenvector`]), with the pitching moment `rm v` of the
/// q row kept (`rm` is R_M,u; zero gives the coefficients of the normal-force balance alone):
/// `R_xa = (R_z R_M,q - z rm) / D_f`, `R_xp = s_f / D_f + R_z / (R_z R_M,q - z rm)`,
/// `R_za = (R_z,alpha rm - R_z R_M,alpha) / D_f`, `R_zp = s_f / D_f + (R_z R_M,alphadot + m rm) /
/// (R_z,alpha rm - R_z R_M,alpha)`. Where `rm` is zero these are
/// `R_xp = (z R_M,alpha + m R_M,q^2 + z R_M,q R_M,alphadot) / (R_M,q D_f)` and
/// `R_zp = s_f / D_f - R_M,alphadot / R_M,alpha`, evaluated so, and Eqs. (25)-(28) with the new terms zero.
fn coefficients_with(
    d: &FullDerivatives,
    wn: f64,
    rm: f64,
) -> Result<ComplexCoefficients, NotApplicable> {
    let e = d.effective();
    let p = parts(d)?;
    if e.rm_q == 0.0 {
        return Err(NotApplicable::Singular("R_M,q = 0 in Eq. (27)"));
    }
    let z = plus(1.0, d.rz_q);
    let (rxa, rza, rxp, rzp) = if rm == 0.0 {
        let rxp = plus(
            z * e.rm_alpha + d.mass_factor() * (e.rm_q * e.rm_q),
            z * e.rm_q * d.rm_alpha_dot,
        ) / (e.rm_q * p.den);
        let rzp = p.s / p.den;
        let rzp = if d.rm_alpha_dot == 0.0 {
            rzp
        } else {
            rzp - d.rm_alpha_dot / e.rm_alpha
        };
        (e.rz * e.rm_q / p.den, -e.rz * e.rm_alpha / p.den, rxp, rzp)
    } else {
        let xa = e.rz * e.rm_q - z * rm;
        let za = e.rz_alpha * rm - e.rz * e.rm_alpha;
        if xa == 0.0 || za == 0.0 {
            return Err(NotApplicable::Singular(
                "R_z R_M,q - z R_M,u = 0 or R_z,alpha R_M,u - R_z R_M,alpha = 0",
            ));
        }
        let za_phase = plus(e.rz * d.rm_alpha_dot, d.mass_factor() * rm);
        (
            xa / p.den,
            za / p.den,
            p.s / p.den + e.rz / xa,
            p.s / p.den + za_phase / za,
        )
    };
    Ok(ComplexCoefficients {
        rxc: rxa * Complex64::new(1.0, -wn * rxp),
        rzc: rza * Complex64::new(1.0, -wn * rzp),
    })
}

/// [`coefficients_with`] the full model's R_M,u: Eqs. (23')-(28') (see `docs/phillips-full.md`).
pub fn coefficients(d: &FullDerivatives, wn: f64) -> Result<ComplexCoefficients, NotApplicable> {
    coefficients_with(d, wn, d.rm_u)
}

/// Eq. (20') for the full model at the phugoid eigenvalue `lambda` and frequency `wn`. In a climb theta
/// feeds back into the normal-force balance (`- R_g S theta` in the alpha row): with `A_c`, `Q_c` the
/// coefficients of that balance alone (`R_z A_c`, `R_z Q_c` are [`coefficients_with`] `rm = 0`) and
/// `R_xc`, `R_zc` those of [`coefficients`], `q = R_zc' v`, `alpha = R_xc' v` with
/// `R_zc' = f R_zc`, `R_xc' = R_xc - R_g S A_c R_zc / (lambda + R_g S Q_c)`,
/// `f = lambda / (lambda + R_g S Q_c)` (where R_M,u is zero, `R_xc' = f R_xc`). The positions follow the
/// climb's kinematics: with `w = R_xc' - R_zc' / lambda`,
/// `(v, alpha, q, xi, zeta, theta) = (lambda, R_xc' lambda, R_zc' lambda, C + S w, -S + C w, R_zc')`.
/// In level flight this is [`phillips::eigenvector`] of [`coefficients`].
/// Errors as [`coefficients`]; `None` where the vector cannot be normalized.
pub fn eigenvector(
    d: &FullDerivatives,
    lambda: Complex64,
    wn: f64,
) -> Result<Option<Eigenvector>, NotApplicable> {
    let c = coefficients(d, wn)?;
    let (sin, cos) = d.climb_sin_cos();
    if sin == 0.0 {
        return Ok(phillips::eigenvector(lambda, &c));
    }
    let e = d.effective();
    let (rxc, rzc) = if d.rm_u == 0.0 {
        let f = lambda / (lambda + c.rzc * (e.rg * sin / e.rz));
        (c.rxc * f, c.rzc * f)
    } else {
        let c0 = coefficients_with(d, wn, 0.0)?;
        let g = e.rg * sin / e.rz;
        let feedback = lambda + c0.rzc * g;
        (
            c.rxc - c0.rxc * g * c.rzc / feedback,
            c.rzc * (lambda / feedback),
        )
    };
    let w = rxc - rzc / lambda;
    Ok(normalize(&Eigenvector::new(
        lambda,
        rxc * lambda,
        rzc * lambda,
        w * sin + cos,
        w * cos - sin,
        rzc,
    )))
}

/// The `phillips_full` method: the roots of [`roots`] with the eigenvector of [`eigenvector`]. With every
/// new term zero it is [`phillips::phillips`] bit for bit.
pub fn phillips_full(d: &FullDerivatives) -> Result<ModeSolution, NotApplicable> {
    let roots = roots(d)?;
    let eigenvector = match roots.oscillatory() {
        Some(l) => eigenvector(d, l.0, natural_frequency(d)?)?,
        None => None,
    };
    Ok(ModeSolution { roots, eigenvector })
}
