"""``phugoid.sensitivities``: the exact d lambda / d R over arrays, against central finite differences of
``phugoid.exact`` and against an independent construction from scipy's (LAPACK's) left and right
eigenvectors of the full model's generalized problem written out here; its shape, order, statuses and
errors."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg

import phugoid
from phugoid import _phugoid
from conftest import PAPER

NAMES = list(phugoid.SENSITIVITY_NAMES)


def _full_points(n: int, seed: int) -> dict[str, np.ndarray]:
    """``n`` full-model airplanes around the paper's: every one of the sixteen derivatives nonzero, climbs
    and descents to 15 deg."""
    rng = np.random.default_rng(seed)
    out = {k: v * rng.uniform(0.7, 1.3, n) for k, v in PAPER.items()}
    out["rm"] = rng.uniform(-1e-5, 1e-5, n)
    out.update(
        rx_u=-rng.uniform(1e-4, 3e-4, n),
        rz_u=-rng.uniform(1e-4, 4e-4, n),
        rm_u=rng.uniform(-5e-6, 5e-6, n),
        rx_q=-rng.uniform(5e-5, 2e-4, n),
        rz_q=-rng.uniform(2e-3, 6e-3, n),
        rz_alpha_dot=-rng.uniform(1e-3, 3e-3, n),
        rm_alpha_dot=-rng.uniform(1e-3, 5e-3, n),
        climb_angle=np.radians(rng.uniform(-15.0, 15.0, n)),
    )
    return out


def _pencil(p: dict[str, float]) -> tuple[np.ndarray, np.ndarray, dict[str, tuple[np.ndarray, np.ndarray]]]:
    """The full model on (v, alpha, q, theta) as ``A x = lambda E x`` (docs/full-model.md), and ``(dA/dR,
    dE/dR)`` of each derivative, written out from the model's equations:

    v'                        = R_x v + R_x,alpha alpha + R_x,q q       - R_g cos(g) theta
    (1 - R_z,alphadot) alpha' = R_z v + R_z,alpha alpha + (1 + R_z,q) q - R_g sin(g) theta
    q' - R_M,alphadot alpha'  = R_M v + R_M,alpha alpha + R_M,q q
    theta'                    = q
    with R_x = rx + rx_u, R_z = rz + rz_u, R_M = rm + rm_u."""
    s, c = np.sin(p["climb_angle"]), np.cos(p["climb_angle"])
    a = np.array(
        [
            [p["rx"] + p["rx_u"], p["rx_alpha"], p["rx_q"], -p["rg"] * c],
            [p["rz"] + p["rz_u"], p["rz_alpha"], 1.0 + p["rz_q"], -p["rg"] * s],
            [p["rm"] + p["rm_u"], p["rm_alpha"], p["rm_q"], 0.0],
            [0.0, 0.0, 1.0, 0.0],
        ]
    )
    e = np.eye(4)
    e[1, 1] = 1.0 - p["rz_alpha_dot"]
    e[2, 1] = -p["rm_alpha_dot"]

    def entry(*cells: tuple[int, int, float], mass: tuple[int, int, float] | None = None):
        da, de = np.zeros((4, 4)), np.zeros((4, 4))
        for i, j, x in cells:
            da[i, j] = x
        if mass is not None:
            de[mass[0], mass[1]] = mass[2]
        return da, de

    d = {
        "rx": entry((0, 0, 1.0)),
        "rz": entry((1, 0, 1.0)),
        "rm": entry((2, 0, 1.0)),
        "rg": entry((0, 3, -c), (1, 3, -s)),
        "rx_alpha": entry((0, 1, 1.0)),
        "rz_alpha": entry((1, 1, 1.0)),
        "rm_alpha": entry((2, 1, 1.0)),
        "rm_q": entry((2, 2, 1.0)),
        "rx_u": entry((0, 0, 1.0)),
        "rz_u": entry((1, 0, 1.0)),
        "rm_u": entry((2, 0, 1.0)),
        "rx_q": entry((0, 2, 1.0)),
        "rz_q": entry((1, 2, 1.0)),
        "rz_alpha_dot": entry(mass=(1, 1, -1.0)),
        "rm_alpha_dot": entry(mass=(2, 1, -1.0)),
        "climb_angle": entry((0, 3, p["rg"] * s), (1, 3, -p["rg"] * c)),
    }
    return a, e, d


def _lapack_gradient(p: dict[str, float], mode: str) -> np.ndarray:
    """d lambda / d R of the mode's upper root from scipy.linalg.eig's left and right eigenvectors:
    ``w^H (dA - lambda dE) v / (w^H E v)``."""
    a, e, d = _pencil(p)
    lam, vl, vr = scipy.linalg.eig(a, e, left=True, right=True)
    upper = [k for k in range(4) if lam[k].imag > 0]
    assert len(upper) == 2
    k = min(upper, key=lambda k: abs(lam[k])) if mode == "phugoid" else max(upper, key=lambda k: abs(lam[k]))
    w, v, l = vl[:, k], vr[:, k], lam[k]
    denom = w.conj() @ e @ v
    return np.array([w.conj() @ (d[n][0] - l * d[n][1]) @ v / denom for n in NAMES])


def test_names_are_the_core_order() -> None:
    assert NAMES == [*_phugoid.DERIVATIVE_NAMES, *_phugoid.EXTRA_NAMES]
    assert NAMES[:8] == ["rx", "rz", "rm", "rg", "rx_alpha", "rz_alpha", "rm_alpha", "rm_q"]


@pytest.mark.parametrize("mode", ["phugoid", "short_period"])
def test_matches_scipy_left_and_right_eigenvectors(mode: str) -> None:
    pts = _full_points(40, seed=5)
    g = phugoid.sensitivities(**pts, mode=mode)
    assert g.shape == (40, 16) and g.dtype == np.complex128
    for i in range(40):
        want = _lapack_gradient({k: float(v[i]) for k, v in pts.items()}, mode)
        np.testing.assert_allclose(g[i], want, rtol=1e-9, atol=1e-12 * np.abs(want).max())
    # The paper's model (no full-model terms given): the same construction with them zero.
    g = phugoid.sensitivities(**PAPER, mode=mode)
    zero = dict.fromkeys(_phugoid.EXTRA_NAMES, 0.0)
    want = _lapack_gradient({**PAPER, **zero}, mode)
    np.testing.assert_allclose(g, want, rtol=1e-9, atol=1e-12 * np.abs(want).max())


@pytest.mark.parametrize("mode", ["phugoid", "short_period"])
def test_matches_central_differences_of_exact(mode: str) -> None:
    pts = _full_points(25, seed=9)
    g = phugoid.sensitivities(**pts, mode=mode)
    base = phugoid.exact(**pts, mode=mode)[0]
    for j, name in enumerate(NAMES):
        p = pts[name]
        h = 1e-5 * np.abs(p)

        def central(h: np.ndarray) -> np.ndarray:
            up, down = dict(pts), dict(pts)
            up[name], down[name] = p + h, p - h
            return (phugoid.exact(**up, mode=mode)[0] - phugoid.exact(**down, mode=mode)[0]) / (2 * h)

        # Richardson extrapolation of the central differences at h and h/2 (error O(h^4)).
        fd = (4 * central(h / 2) - central(h)) / 3
        # Relative 1e-6, plus the solve's rounding (about 1e-13 |lambda|) divided by 2h.
        tol = 1e-6 * np.abs(g[:, j]) + 1e-12 * np.abs(base) / h
        assert np.all(np.abs(g[:, j] - fd) <= tol), (name, np.max(np.abs(g[:, j] - fd) / tol))


def test_broadcasts_and_marks_double_roots_and_bad_input() -> None:
    rm_q = np.array([[-0.03212], [-0.05]])
    rx = np.array([-0.0007, -0.0008, -0.0009])
    g, st = phugoid.sensitivities(**{**PAPER, "rm_q": rm_q, "rx": rx}, return_status=True)
    assert g.shape == (2, 3, 16) and st.shape == (2, 3)
    assert np.all(st == phugoid.Status.OSCILLATORY)
    one = phugoid.sensitivities(**{**PAPER, "rm_q": -0.05, "rx": -0.0008})
    np.testing.assert_array_equal(g[1, 1], one)
    # rm_q bisected to where the phugoid turns real, to the last double: no derivative there.
    lo, hi = -0.03212, -0.03212

    def osc(x: float) -> bool:
        return phugoid.exact(**{**PAPER, "rm_q": x}, return_status=True)[2] == phugoid.Status.OSCILLATORY

    while osc(hi):
        hi *= 2.0
    while np.abs(np.float64(hi).view(np.int64) - np.float64(lo).view(np.int64)) > 1:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if osc(mid) else (lo, mid)
    g, st = phugoid.sensitivities(**{**PAPER, "rm_q": lo}, return_status=True)
    assert st == phugoid.Status.NOT_APPLICABLE and np.all(np.isnan(g))
    g, st = phugoid.sensitivities(**{**PAPER, "rm_q": lo}, mode="short_period", return_status=True)
    # The short period there is a simple pair (real at this pitch damping): finite.
    assert st in (phugoid.Status.OSCILLATORY, phugoid.Status.REAL) and np.all(np.isfinite(g))
    with pytest.raises(ValueError, match=r"rg"):
        phugoid.sensitivities(**{**PAPER, "rg": np.array([0.00278, -1.0])})
    with pytest.raises(ValueError, match=r"method = 'bloy'"):
        phugoid.sensitivities("bloy", **PAPER)
    with pytest.raises(ValueError, match=r'mode = "dutch_roll"'):
        phugoid.sensitivities(**PAPER, mode="dutch_roll")


def test_analysis_sensitivities_of_a_dimensional_derivative_table_with_the_approximations() -> None:
    """The F-4C's ``[dimensional_derivatives]`` table (the full model): every key of the table, the exact
    d lambda / d x_q (1/s per m/s) against central differences of the exact phugoid with ``x_q`` overridden,
    and what ``phillips`` (Eq. 34) and ``phillips_full`` predict beside it."""
    base = phugoid.Case.aircraft("f-4c-approach")
    s = base.analyze().sensitivities
    assert set(s) == {"phugoid", "short_period", "approximations"}
    assert set(s["phugoid"]) == {k for k in _phugoid.DIMENSIONAL_DERIVATIVE_NAMES}
    # No C_D/C_L: Eq. (38) does not apply.
    assert set(s["approximations"]) == {"phillips", "phillips_full"}
    x_q = -14.216200553672952  # the case file's value

    def root(v: float) -> complex:
        return phugoid.Case.aircraft("f-4c-approach", **{"dimensional_derivatives.x_q": v}).analyze().exact.phugoid.eigenvalue_per_s

    h = 1e-5 * abs(x_q)
    central = lambda h: (root(x_q + h) - root(x_q - h)) / (2 * h)  # noqa: E731
    fd = (4 * central(h / 2) - central(h)) / 3
    exact = complex(*s["phugoid"]["x_q"]["eigenvalue_per_s"])
    assert abs(exact - fd) <= 1e-6 * abs(exact) + 1e-12 * abs(root(x_q)) / h
    assert s["phugoid"]["x_q"]["value"] == x_q
    assert "damping_ratio" in s["approximations"]["phillips"]["phugoid"]["x_q"]
    # x_q (R_x,q) enters phillips_full's ratios only.
    assert s["approximations"]["phillips"]["phugoid"]["x_q"]["eigenvalue"] == [0.0, 0.0]
    assert s["approximations"]["phillips_full"]["phugoid"]["x_q"]["eigenvalue"] != [0.0, 0.0]
