"""``phugoid.sensitivities(method=...)`` for the closed forms (``phillips``, ``phillips_level``,
``phillips_full``) against central finite differences of ``phugoid.eigenvalues`` by the same method, and
``per_second`` (for every method) against ``2 V0 / cbar`` times the per-tau result and central differences
of ``phugoid.exact(per_second=True)``; statuses and errors."""

from __future__ import annotations

import numpy as np
import pytest

import phugoid
from conftest import PAPER, PAPER_CD_OVER_CL
from test_sensitivities import _full_points

NAMES = list(phugoid.SENSITIVITY_NAMES)
CLOSED_FORMS = ["phillips", "phillips_level", "phillips_full"]


def test_the_methods_are_exact_and_the_closed_forms() -> None:
    assert phugoid.SENSITIVITY_METHODS == ("exact", *CLOSED_FORMS)


def _central(f, pts: dict[str, np.ndarray], name: str) -> tuple[np.ndarray, np.ndarray]:
    """Richardson-extrapolated central differences of ``f(**pts)`` along ``name`` (error O(h^4)), and h."""
    p = pts[name]
    h = 1e-5 * np.abs(p)

    def central(h: np.ndarray) -> np.ndarray:
        up, down = dict(pts), dict(pts)
        up[name], down[name] = p + h, p - h
        return (f(**up) - f(**down)) / (2 * h)

    return (4 * central(h / 2) - central(h)) / 3, h


@pytest.mark.parametrize("method", CLOSED_FORMS)
def test_closed_forms_match_central_differences_of_their_eigenvalues(method: str) -> None:
    pts = _full_points(30, seed=13)
    pts["cd_over_cl"] = PAPER_CD_OVER_CL * np.random.default_rng(3).uniform(0.8, 1.2, 30)
    g, st = phugoid.sensitivities(method, **pts, return_status=True)
    assert g.shape == (30, 16) and np.all(st == phugoid.Status.OSCILLATORY)
    base = phugoid.eigenvalues(method, **pts)
    assert np.all(np.isfinite(base))
    for j, name in enumerate(NAMES):
        fd, h = _central(lambda **k: phugoid.eigenvalues(method, **k), pts, name)
        # Relative 1e-6, plus the closed form's rounding (about 1e-14 |lambda|) divided by 2h.
        tol = 1e-6 * np.abs(g[:, j]) + 1e-12 * np.abs(base) / h
        assert np.all(np.abs(g[:, j] - fd) <= tol), (method, name, np.max(np.abs(g[:, j] - fd) / tol))
    # What the paper's closed forms neglect has no effect on them; phillips_full sees every term.
    extra = [NAMES.index(k) for k in ("rx_q", "rz_q", "rz_alpha_dot", "rm_alpha_dot", "climb_angle")]
    if method == "phillips_full":
        assert np.all(g[:, extra] != 0)
    else:
        assert np.all(g[:, extra] == 0)


def test_closed_forms_broadcast_and_mark_what_does_not_apply() -> None:
    rm_q = np.array([[-0.03212], [-0.05]])
    rx = np.array([-0.0007, -0.0008, -0.0009])
    g = phugoid.sensitivities("phillips", **{**PAPER, "rm_q": rm_q, "rx": rx})
    assert g.shape == (2, 3, 16)
    one = phugoid.sensitivities("phillips", **{**PAPER, "rm_q": -0.05, "rx": -0.0008})
    np.testing.assert_array_equal(g[1, 1], one)
    # Eq. (38) without C_D/C_L does not apply: NaN, NOT_APPLICABLE.
    g, st = phugoid.sensitivities("phillips_level", **PAPER, return_status=True)
    assert st == phugoid.Status.NOT_APPLICABLE and np.all(np.isnan(g))
    with pytest.raises(ValueError, match=r"cd_over_cl"):
        phugoid.sensitivities("phillips_level", **PAPER, cd_over_cl=np.array([0.1, np.nan]))
    with pytest.raises(ValueError, match=r'mode = "short_period"'):
        phugoid.sensitivities("phillips", **PAPER, mode="short_period")


@pytest.mark.parametrize("method", ["exact", *CLOSED_FORMS])
def test_per_second_is_the_rate_factor_times_the_per_tau_gradient(method: str) -> None:
    pts = _full_points(20, seed=17)
    pts["cd_over_cl"] = np.full(20, PAPER_CD_OVER_CL)
    if method == "exact":
        del pts["cd_over_cl"]
    rng = np.random.default_rng(19)
    v, c = rng.uniform(50.0, 250.0, 20), rng.uniform(1.0, 8.0, 20)
    g = phugoid.sensitivities(method, **pts)
    gs = phugoid.sensitivities(method, **pts, airspeed=v, chord=c, per_second=True)
    np.testing.assert_allclose(gs, g * (2 * v / c)[:, None], rtol=1e-15, atol=0)
    with pytest.raises(ValueError, match=r"per_second"):
        phugoid.sensitivities(method, **pts, per_second=True)
    with pytest.raises(ValueError, match=r"chord"):
        phugoid.sensitivities(method, **pts, airspeed=v, chord=-c, per_second=True)


def test_per_second_matches_central_differences_of_exact_per_second() -> None:
    pts = {**_full_points(15, seed=23), "airspeed": np.full(15, 80.0), "chord": np.full(15, 2.2)}
    gs = phugoid.sensitivities(**pts, per_second=True)
    base = phugoid.exact(**pts, per_second=True)[0]
    for j, name in enumerate(NAMES[:8]):
        fd, h = _central(lambda **k: phugoid.exact(**k, per_second=True)[0], pts, name)
        tol = 1e-6 * np.abs(gs[:, j]) + 1e-12 * np.abs(base) / h
        assert np.all(np.abs(gs[:, j] - fd) <= tol), (name, np.max(np.abs(gs[:, j] - fd) / tol))
