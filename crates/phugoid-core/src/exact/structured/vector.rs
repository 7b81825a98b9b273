//! The closed-form eigenvector of a root (module documentation of [`super`]), lane-wise, and the
//! paper's normalization.

use super::full::{plus, Extras, FullInput, VectorInput};
use crate::longitudinal::FullDerivatives;
use crate::simd::Real;
use crate::system::{normalize, Eigenvector};
use crate::Derivatives;
use num_complex::Complex64;

/// The unnormalized closed-form eigenvector `(v, alpha, q, xi, zeta, theta)` for `lambda` (module docs),
/// interleaved `[re, im]`, and whether it is free of cancellation (its `(v, alpha, q)` part not below `1e-8`
/// of the size of the terms that form it).
#[inline(always)]
pub(crate) fn raw_vector(x: &[f64; 8], lr: f64, li: f64) -> ([f64; 12], bool) {
    raw_vector_lanes::<f64>(x, lr, li)
}

/// [`raw_vector`], lane-wise. (Inlined in optimized builds only, as [`kernel_lanes`].)
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline(never))]
pub(crate) fn raw_vector_lanes<T: Real>(x: &[T; 8], lr: T, li: T) -> ([T; 12], T::Mask) {
    raw_vector_model::<T, false>(x, &Extras::zero(), lr, li)
}

/// The closed-form eigenvector of Eq. (1) (`FULL = false`, `e` unused: exactly the arithmetic of the
/// module documentation of [`super`]) or of the full model (`FULL = true`: `x` the effective eight
/// derivatives, `e` the new terms), lane-wise.
///
/// The full model, with the mass matrix (`m = 1 - R_z,alphadot`, `z = 1 + R_z,q`, `(S, C)` the sine and
/// cosine of the climb angle): rows 2-3 with `theta = q / lambda` are
///
/// ```text
/// (m lambda - R_z,alpha) alpha - (z - R_g S / lambda) q = R_z v
/// -(R_M,alpha + R_M,alphadot lambda) alpha + (lambda - R_M,q) q = R_M v
/// ```
///
/// and Cramer's rule, scaled by the determinant `D(lambda)`, gives
///
/// ```text
/// v     = D = lambda^2 - s lambda + p
///             - R_z,ad lambda (lambda - R_M,q) - R_z,q R_M,alpha - z R_M,ad lambda + R_g S (R_M,alpha / lambda + R_M,ad)
/// alpha = R_z (lambda - R_M,q) + R_M + R_M (R_z,q - R_g S / lambda)
/// q     = R_M (lambda - R_z,alpha) + R_z R_M,alpha + lambda (R_z R_M,ad - R_M R_z,ad)
/// ```
///
/// (each the paper's expression and the new terms, added by [`plus`] so that where they are zero the
/// value is the paper's bit for bit). Row 1, `(lambda - R_x) v = R_x,alpha alpha + R_x,q q - R_g C theta`,
/// is the alternative for `v` where `D` cancels. The positions, `xi = (C v + S (alpha - theta)) / lambda`
/// and `zeta = (C (alpha - theta) - S v) / lambda`, from the position rows with climb.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline(never))]
pub(crate) fn raw_vector_model<T: Real, const FULL: bool>(
    x: &[T; 8],
    e: &Extras<T>,
    lr: T,
    li: T,
) -> ([T; 12], T::Mask) {
    let [rx, rz, rm, rg, rxa, rza, rma, rmq] = *x;
    let s = rza + rmq;
    let p = rza * rmq - rma;
    // v = D(lambda) = lambda^2 - s lambda + p.
    let dr = lr * lr - li * li - s * lr + p;
    let di = T::splat(2.0) * lr * li - s * li;
    // alpha = R_z (lambda - R_M,q) + R_M; q = R_M (lambda - R_z,alpha) + R_z R_M,alpha.
    let ar = rz * (lr - rmq) + rm;
    let ai = rz * li;
    let qr = rm * (lr - rza) + rz * rma;
    let qi = rm * li;
    // 1 / lambda.
    let m2 = lr * lr + li * li;
    let inv = T::splat(1.0) / m2;
    let (ir, ii) = (lr * inv, -li * inv);
    let modulus = m2.sqrt();
    // The full model's terms (module documentation above) and the scale of what they add.
    let (dr, di, ar, ai, qr, qi, extra_scale) = if FULL {
        let (rzq, rzad, rmad) = (e.rz_q, e.rz_alpha_dot, e.rm_alpha_dot);
        let one = T::splat(1.0);
        let z = plus(one, rzq);
        let gs = rg * e.sin;
        // -R_z,ad lambda (lambda - R_M,q) - z R_M,ad lambda = -lambda (R_z,ad (lambda - R_M,q) + z R_M,ad).
        let (fr, fi) = (rzad * (lr - rmq) + z * rmad, rzad * li);
        let (lfr, lfi) = complex_mul(lr, li, fr, fi);
        // R_g S (R_M,alpha / lambda + R_M,ad) - R_z,q R_M,alpha.
        let (gr, gi) = (gs * (rma * ir + rmad) - rzq * rma, gs * rma * ii);
        let dr = plus(dr, gr - lfr);
        let di = plus(di, gi - lfi);
        // R_M (R_z,q - R_g S / lambda).
        let ar = plus(ar, rm * (rzq - gs * ir));
        let ai = plus(ai, -(rm * gs * ii));
        // lambda (R_z R_M,ad - R_M R_z,ad).
        let h = rz * rmad - rm * rzad;
        let qr = plus(qr, lr * h);
        let qi = plus(qi, li * h);
        let scale = rzad.abs() * modulus * (modulus + rmq.abs())
            + (rzq * rma).abs()
            + (z * rmad).abs() * modulus
            + gs.abs() * (rma.abs() / modulus + rmad.abs())
            + rm.abs() * (rzq.abs() + gs.abs() / modulus)
            + modulus * (rz * rmad).abs()
            + modulus * (rm * rzad).abs();
        (dr, di, ar, ai, qr, qi, scale)
    } else {
        (dr, di, ar, ai, qr, qi, T::splat(0.0))
    };
    let (thr, thi) = complex_mul(qr, qi, ir, ii);
    // Where D(lambda) cancels (a short-period root near a root of D: weak coupling to the speed, R_z and
    // R_M small), row 1 gives v from alpha and theta without the cancellation: (lambda - R_x) v =
    // R_x,alpha alpha - R_g theta (+ R_x,q q, and R_g cos(gamma0) for R_g, in the full model). Equal to
    // D(lambda) at an eigenvalue; the one with the smaller relative rounding error (terms' scale over the
    // result) is used.
    let rgc = if FULL { rg * e.cos } else { rg };
    let (tr, ti) = (rxa * ar - rgc * thr, rxa * ai - rgc * thi);
    let (tr, ti, rxq_scale) = if FULL {
        let rxq = e.rx_q;
        (
            plus(tr, rxq * qr),
            plus(ti, rxq * qi),
            rxq.abs() * (qr.abs() + qi.abs()),
        )
    } else {
        (tr, ti, T::splat(0.0))
    };
    let d_scale = m2 + s.abs() * modulus + p.abs();
    let d_scale = if FULL { d_scale + extra_scale } else { d_scale };
    let t_scale = rxa.abs() * (ar.abs() + ai.abs()) + rgc.abs() * (thr.abs() + thi.abs());
    let t_scale = if FULL { t_scale + rxq_scale } else { t_scale };
    let d2 = dr * dr + di * di;
    let t2 = tr * tr + ti * ti;
    let row1_better = (d2 * t_scale * t_scale).lt(t2 * d_scale * d_scale);
    // The division is done only where some lane takes row 1 (rare: the short period of a weakly
    // speed-coupled airplane); each lane's value is the same either way.
    let (vr, vi) = if T::all(!row1_better) {
        (dr, di)
    } else {
        let (er, ei) = (lr - rx, li);
        let inv_e = T::splat(1.0) / (er * er + ei * ei);
        let (wr, wi) = complex_mul(tr, ti, er * inv_e, -ei * inv_e);
        let use_row1 = row1_better & wr.finite() & wi.finite();
        (T::select(use_row1, wr, dr), T::select(use_row1, wi, di))
    };
    let (xir, xii, zr, zi) = if FULL {
        // xi = (C v + S (alpha - theta)) / lambda, zeta = (C (alpha - theta) - S v) / lambda.
        let (c, sn) = (e.cos, e.sin);
        let (br, bi) = (ar - thr, ai - thi);
        let (xr, xi) = (plus(c * vr, sn * br), plus(c * vi, sn * bi));
        let (yr, yi) = (plus(c * br, -(sn * vr)), plus(c * bi, -(sn * vi)));
        let (xir, xii) = complex_mul(xr, xi, ir, ii);
        let (zr, zi) = complex_mul(yr, yi, ir, ii);
        (xir, xii, zr, zi)
    } else {
        let (xir, xii) = complex_mul(vr, vi, ir, ii);
        let (zr, zi) = complex_mul(ar - thr, ai - thi, ir, ii);
        (xir, xii, zr, zi)
    };
    let scale = d_scale
        + rz.abs() * (modulus + rmq.abs())
        + rm.abs() * (T::splat(1.0) + modulus + rza.abs())
        + (rz * rma).abs();
    let size = vr * vr + vi * vi + ar * ar + ai * ai + qr * qr + qi * qi;
    let sound = (T::splat(1e-16) * scale * scale).lt(size);
    ([vr, vi, ar, ai, qr, qi, xir, xii, zr, zi, thr, thi], sound)
}

/// `(ar + i ai)(br + i bi)`.
#[inline(always)]
fn complex_mul<T: Real>(ar: T, ai: T, br: T, bi: T) -> (T, T) {
    (ar * br - ai * bi, ar * bi + ai * br)
}

/// The closed-form eigenvector for `lambda` (module docs), normalized as the paper prints it; `None` where
/// the formula cancels or is not finite.
pub fn eigenvector(d: &Derivatives, lambda: Complex64) -> Option<Eigenvector> {
    let (w, sound) = raw_vector(&d.to_array(), lambda.re, lambda.im);
    normalized(&w, sound)
}

/// The closed-form eigenvector of the full model for `lambda` ([`raw_vector_model`]), normalized as the
/// paper prints it; `None` where the formula cancels or is not finite.
pub fn full_eigenvector(d: &FullDerivatives, lambda: Complex64) -> Option<Eigenvector> {
    let (w, sound) = FullInput::of(d).raw_vector(lambda.re, lambda.im);
    normalized(&w, sound)
}

/// The paper normalization's factors of a raw vector `w` ([`raw_vector_lanes`]): `|w|^2`, `|zeta|^2` and the
/// phase `conj(zeta) / (|zeta| |w|)`, lane-wise (the batch's vector pass uses the same function, so that
/// its vectors are bit for bit those of [`eigenvector`]). The phase takes one square root, of
/// `|zeta|^2 |w|^2`; it is not finite where that product overflows or underflows, and the caller then
/// normalizes otherwise.
#[inline(always)]
pub(crate) fn normalization<T: Real>(w: &[T; 12]) -> (T, T, T, T) {
    let mut norm2 = w[0] * w[0];
    for c in &w[1..] {
        norm2 = norm2 + *c * *c;
    }
    let (zr, zi) = (w[8], w[9]);
    let zeta2 = zr * zr + zi * zi;
    let f = T::splat(1.0) / (zeta2 * norm2).sqrt();
    (norm2, zeta2, zr * f, -zi * f)
}

/// Where the phase of [`normalization`] anchors the vector: Δζ not (nearly) zero, `|zeta| > 1e-12 |w|`,
/// and `|zeta|^2 |w|^2` a normal finite number (so that the phase is finite and not zero).
#[inline(always)]
pub(crate) fn anchored<T: Real>(norm2: T, zeta2: T) -> T::Mask {
    let product = zeta2 * norm2;
    (T::splat(1e-24) * norm2).lt(zeta2) & product.finite() & T::splat(f64::MIN_POSITIVE).lt(product)
}

/// `w` (interleaved `[re, im]`) times the phase `pr + i pi` of [`normalization`], lane-wise, with the
/// imaginary part of Δζ, real by construction, cleared of what rounding leaves.
#[inline(always)]
pub(crate) fn rotated<T: Real>(w: &[T; 12], pr: T, pi: T) -> [T; 12] {
    let mut z = *w;
    for k in 0..6 {
        let (a, b) = (w[2 * k], w[2 * k + 1]);
        z[2 * k] = a * pr - b * pi;
        z[2 * k + 1] = a * pi + b * pr;
    }
    z[9] = T::splat(0.0);
    z
}

/// A raw vector normalized as the paper prints it (unit 2-norm, Δζ real and positive: `w` times
/// [`normalization`]'s phase); where Δζ is (nearly) zero, [`normalize`] picks another anchor. `None` where
/// the formula cancels (`sound` false) or the vector is not finite.
pub(crate) fn normalized(w: &[f64; 12], sound: bool) -> Option<Eigenvector> {
    let (norm2, zeta2, pr, pi) = normalization(w);
    if !(sound && norm2.is_finite()) {
        return None;
    }
    if anchored(norm2, zeta2) {
        let z = rotated(w, pr, pi);
        Some(Eigenvector::from_fn(|k, _| {
            Complex64::new(z[2 * k], z[2 * k + 1])
        }))
    } else {
        normalize(&Eigenvector::from_fn(|k, _| {
            Complex64::new(w[2 * k], w[2 * k + 1])
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cancelling_eigenvector_formula_is_detected() {
        // With R_z = R_M = 0, alpha and q of the formula vanish, and at a root of
        // D(lambda) = lambda^2 - s lambda + p so does v: the formula gives the zero vector.
        let d = Derivatives {
            rz: 0.0,
            rm: 0.0,
            ..Derivatives::PAPER
        };
        let s = d.rz_alpha + d.rm_q;
        let p = d.rz_alpha * d.rm_q - d.rm_alpha;
        let disc = s * s / 4.0 - p;
        let root = if disc < 0.0 {
            Complex64::new(s / 2.0, (-disc).sqrt())
        } else {
            Complex64::new(s / 2.0 + disc.sqrt(), 0.0)
        };
        let (_, sound) = raw_vector(&d.to_array(), root.re, root.im);
        assert!(!sound);
        assert_eq!(eigenvector(&d, root), None);
        // Away from that root the same airplane gives a sound vector.
        let (_, sound) = raw_vector(&d.to_array(), 0.01, 0.02);
        assert!(sound);
    }
}
