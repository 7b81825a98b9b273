"""phillips_quadratic (Eq. 22 with the complex coefficients of Eqs. 16-17 at w_n of Eq. 33) against the same
formula evaluated with 50-digit mpmath from the same float64 inputs: the program's roots (an algebraic complex
square root, IEEE operations only) are at least as accurate as those of the polar square root it replaced
(num_complex's ``sqrt``: ``hypot``, ``atan2``, ``cos``/``sin``), rebuilt here in float64 operation for
operation, over the published airplanes of ``aircraft/`` and generated ones. And the batch
(``phugoid.eigenvalues``), the scalar analysis of a case (``Case.analyze``) and the sweep give the same bits."""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest

import phugoid
from conftest import generated_airplanes

mpmath.mp.dps = 50

KEYS = ("rx", "rz", "rm", "rg", "rx_alpha", "rz_alpha", "rm_alpha", "rm_q")


def reference(d: dict[str, float]) -> complex | None:
    """Eq. (22)'s upper root in 50 digits from the float64 inputs (exact binary values), None where it is not
    above the real axis or Eq. (33) has no natural frequency."""
    rx, rz, _, rg, rxa, rza, rma, rmq = (mpmath.mpf(d[k]) for k in KEYS)
    den = rma - rza * rmq
    w2 = rg * (-rz * rma / den)  # Eqs. (26), (33)
    if w2 < 0:
        return None
    wn = mpmath.sqrt(w2)
    big_d = mpmath.mpc(den + wn**2, wn * (rza + rmq))
    rxc = rz * mpmath.mpc(rmq, -wn) / big_d  # Eq. (16)
    rzc = -rz * rma / big_d  # Eq. (17)
    b = (rx + rxa * rxc) / 2
    s = mpmath.sqrt(b * b - rg * rzc)
    r1, r2 = b + s, b - s
    root = r1 if r1.imag >= r2.imag else r2
    return complex(root) if root.imag > 0 else None


def _polar_sqrt(re: float, im: float) -> tuple[float, float]:
    """num_complex 0.4's ``Complex::sqrt`` in float64 (Python's ``math.hypot`` is not the C library's and may
    differ from it in the last bit, rarely)."""
    if im == 0.0:
        if math.copysign(1.0, re) > 0:
            return math.sqrt(re), im
        return 0.0, math.copysign(math.sqrt(-re), im)
    if re == 0.0:
        x = math.sqrt(abs(im) / 2.0)
        return x, math.copysign(x, im)
    r, theta = math.hypot(re, im), math.atan2(im, re)
    r, t = math.sqrt(r), theta / 2.0
    return r * math.cos(t), r * math.sin(t)


def _div(a: tuple[float, float], c: tuple[float, float]) -> tuple[float, float]:
    """num_complex's quotient (not Python's, which scales)."""
    n = c[0] * c[0] + c[1] * c[1]
    return (a[0] * c[0] + a[1] * c[1]) / n, (a[1] * c[0] - a[0] * c[1]) / n


def polar(d: dict[str, float]) -> complex | None:
    """The replaced computation, float64 operation for operation, with the polar square root."""
    rx, rz, _, rg, rxa, rza, rma, rmq = (float(d[k]) for k in KEYS)
    den = rma - rza * rmq
    w2 = rg * (-rz * rma / den)
    if not w2 >= 0.0:
        return None
    wn = math.sqrt(w2)
    big_d = (den + wn * wn, wn * (rza + rmq))
    rxc = _div((rz * rmq, -rz * wn), big_d)
    rzc = _div((-rz * rma, 0.0), big_d)
    b = (0.5 * (rx + rxa * rxc[0]), 0.5 * (rxa * rxc[1]))
    disc = (b[0] * b[0] - b[1] * b[1] - rg * rzc[0], b[0] * b[1] + b[1] * b[0] - rg * rzc[1])
    s = _polar_sqrt(*disc)
    r1, r2 = complex(b[0] + s[0], b[1] + s[1]), complex(b[0] - s[0], b[1] - s[1])
    root = r1 if r1.imag >= r2.imag else r2
    return root if root.imag > 0 else None


def published() -> list[dict[str, float]]:
    return [phugoid.Case.aircraft(a["name"]).derivatives for a in phugoid.aircraft()]


def generated() -> list[dict[str, float]]:
    # Around the paper's airplane (factors within 4) and a wider spread (factors within 30).
    out = []
    for n, seed in ((2000, 22), (1000, 23)):
        g = generated_airplanes(n, seed=seed)
        out += [{k: float(g[k][i]) for k in KEYS} for i in range(n)]
    rng = np.random.default_rng(24)
    paper = {k: v[0] for k, v in generated_airplanes(1, seed=0).items()}
    for _ in range(1000):
        out.append({k: float(paper[k] * math.exp(rng.uniform(-3.4, 3.4))) for k in KEYS})
    return out


def errors(points: list[dict[str, float]]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Relative errors against the reference of the program's root and of the polar one, of the complex
    value (``|z - ref| / |ref|``) and of its real part (the damping, ``|re - ref.re| / |ref.re|``)."""
    got = phugoid.eigenvalues("phillips_quadratic", **{k: np.array([p[k] for p in points]) for k in KEYS})
    new_z, old_z, new_re, old_re = [], [], [], []
    for p, g in zip(points, got):
        want = reference(p)
        old = polar(p)
        assert (want is None) == np.isnan(g) == (old is None), p
        if want is None:
            continue
        new_z.append(abs(g - want) / abs(want))
        old_z.append(abs(old - want) / abs(want))
        new_re.append(abs(g.real - want.real) / abs(want.real))
        old_re.append(abs(old.real - want.real) / abs(want.real))
    return tuple(np.array(e) for e in (new_z, old_z, new_re, old_re))


@pytest.mark.parametrize("which", ["published", "generated"])
def test_roots_are_at_least_as_accurate_as_the_polar_square_root(which: str) -> None:
    points = published() if which == "published" else generated()
    new_z, old_z, new_re, old_re = errors(points)
    assert len(new_z) >= (10 if which == "published" else 3000), len(new_z)
    eps = np.finfo(float).eps
    # The real part (the damping) is where the square root's error shows: b and sqrt(b^2 - R_g R_zc) nearly
    # cancel there. Worst and mean no worse.
    assert new_re.max() <= old_re.max(), (new_re.max() / eps, old_re.max() / eps)
    assert new_re.mean() <= old_re.mean(), (new_re.mean() / eps, old_re.mean() / eps)
    # The complex value: its worst error (about 2 eps for both) is the rounding of the coefficients both
    # share, before the square root; no worse on average, and at worst within one ulp of the old worst.
    assert new_z.mean() <= old_z.mean(), (new_z.mean() / eps, old_z.mean() / eps)
    assert new_z.max() <= old_z.max() + eps, (new_z.max() / eps, old_z.max() / eps)


def test_batch_scalar_analysis_and_sweep_give_the_same_bits() -> None:
    for a in phugoid.aircraft():
        case = phugoid.Case.aircraft(a["name"])
        mode = case.analyze().phugoid("phillips_quadratic")
        d = case.derivatives
        batch = phugoid.eigenvalues("phillips_quadratic", **{k: np.array([d[k]]) for k in KEYS})[0]
        if mode is None:
            assert np.isnan(batch), a["name"]
            continue
        assert batch == mode.eigenvalue, (a["name"], batch, mode.eigenvalue)
    mof = phugoid.Case.mechanics_of_flight().inputs
    r = phugoid.sweep(phugoid.Case(**mof), ("cm_q", -5.0, -40.0, 9), methods=["phillips_quadratic"])
    for i, cm_q in enumerate(r["cm_q"]):
        mode = phugoid.Case(**dict(mof, cm_q=float(cm_q))).analyze().phugoid("phillips_quadratic")
        assert mode is not None
        got = complex(r["phillips_quadratic_re"][i], r["phillips_quadratic_im"][i])
        assert got == mode.eigenvalue, (cm_q, got, mode.eigenvalue)
