"""``phugoid.sweep`` (the core's sweep engine, as the CLI runs it) and ``phugoid.plot``."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import phugoid

MOF = phugoid.Case.mechanics_of_flight().inputs


def test_figure_1_against_eq11_and_the_array_api() -> None:
    r = phugoid.sweep(figure=1)
    assert r.parameters == ("cm_alpha",) and r.shape == (201,)
    assert r.units["exact_re"] == "1/tau" and r.units["cm_alpha"] == "1/rad"
    cm = r["cm_alpha"]
    assert cm[0] == pytest.approx(-0.01) or cm[0] == pytest.approx(-0.001)
    # Eq. (11) does not depend on C_M,alpha: R_g [-(C_D/C_L) + i sqrt(2 - (C_D/C_L)^2)], R_g = g cbar / 2 V0^2.
    rg = MOF["gravity"] * MOF["chord"] / (2 * MOF["airspeed"] ** 2)
    cdcl = MOF["cd"] / MOF["cl"]
    np.testing.assert_allclose(r["classic_re"], -rg * cdcl, rtol=1e-12)
    np.testing.assert_allclose(r["classic_im"], rg * np.sqrt(2 - cdcl**2), rtol=1e-12)
    # Eq. (38) column = the array function at the same C_M,alpha.
    kw = {k: v for k, v in MOF.items() if k != "cm_alpha"}
    eq38 = phugoid.eigenvalues_dimensional("phillips_level", **kw, cm_alpha=cm)
    np.testing.assert_allclose(r["phillips_level_re"], eq38.real, rtol=1e-12)
    np.testing.assert_allclose(r["phillips_level_im"], eq38.imag, rtol=1e-12)
    # The exact phugoid where the pair is oscillatory; statuses say where it is real.
    ex = phugoid.eigenvalues_dimensional("exact", **kw, cm_alpha=cm)
    osc = r.status["exact"] == phugoid.Status.OSCILLATORY
    assert osc.sum() > 150 and (~osc).sum() > 0, "Fig. 1 reaches the low-stability region"
    np.testing.assert_allclose(r["exact_re"][osc], ex.real[osc], rtol=1e-9)
    assert np.all(np.isnan(r["exact_re"][~osc]))
    assert set(r.status) == {"exact", "classic", "phillips_level"}


def test_grid_of_two_axes_and_methods() -> None:
    r = phugoid.sweep(
        phugoid.Case.mechanics_of_flight(),
        ("cm_alpha", -0.1, -2.0, 7, "log"),
        phugoid.Axis("cm_q", -5.0, -25.0, 4),
        methods=["phillips"],
    )
    assert r.shape == (7, 4) and r["cm_alpha"].shape == (28,)
    g = r.grid("cm_alpha")
    assert np.all(g[:, 0] == g[:, 3]) and g[0, 0] == pytest.approx(-0.1)
    np.testing.assert_allclose(np.diff(np.log(-g[:, 0])), np.log(20) / 6, rtol=1e-12)
    assert set(r.status) == {"exact", "phillips"}
    want = phugoid.eigenvalues_dimensional(
        "phillips", **{k: v for k, v in MOF.items() if k not in ("cm_alpha", "cm_q")},
        cm_alpha=r["cm_alpha"], cm_q=r["cm_q"],
    )
    np.testing.assert_allclose(r["phillips_im"], want.imag, rtol=1e-12)


def test_crossings_on_an_airspeed_sweep() -> None:
    r = phugoid.sweep(None, ("airspeed", 20.0, 80.0, 31), crossings=True)
    exact = [c for c in r.crossings if c["method"] == "exact" and c["event"] == "divergence"]
    assert len(exact) == 1
    c = exact[0]
    assert c["between"][0] <= c["value"] <= c["between"][1]
    # Below the crossing the phugoid grows (phase damping), above it decays.
    kw = {k: v for k, v in MOF.items() if k != "airspeed"}
    lo = phugoid.eigenvalues_dimensional("exact", **kw, airspeed=c["value"] - 1.0)
    hi = phugoid.eigenvalues_dimensional("exact", **kw, airspeed=c["value"] + 1.0)
    assert lo.real > 0 > hi.real


def test_sweep_errors() -> None:
    with pytest.raises(ValueError, match=r'parameter = "cm_alfa": unknown \(did you mean "cm_alpha"\?\)'):
        phugoid.sweep(None, ("cm_alfa", -1, -2, 3))
    with pytest.raises(ValueError, match="steps = 0"):
        phugoid.sweep(None, ("cm_alpha", -1, -2, 0))
    with pytest.raises(ValueError, match="log"):
        phugoid.sweep(None, ("cm_alpha", -1, 1, 5, "log"))
    with pytest.raises(ValueError, match="figure = 4: expected 1, 2 or 3"):
        phugoid.sweep(figure=4)
    with pytest.raises(ValueError, match="at least one axis"):
        phugoid.sweep()
    with pytest.raises(ValueError, match="give no case or axes"):
        phugoid.sweep(None, ("cm_q", -1, -2, 3), figure=1)
    with pytest.raises(ValueError, match=r"^mass = -1"):
        phugoid.sweep(dict(MOF, mass=-1), ("cm_q", -1, -2, 3))
    with pytest.raises(ValueError, match="points"):
        phugoid.sweep(None, ("cm_q", -1, -2, 2000), ("cm_alpha", -1, -2, 2000))


def test_to_pandas() -> None:
    pd = pytest.importorskip("pandas")
    df = phugoid.sweep(None, ("cm_alpha", -0.01, -1.0, 20, "log"), as_frame=True)
    assert isinstance(df, pd.DataFrame) and len(df) == 20
    assert str(df["exact_status"].iloc[-1]) == "oscillatory"
    assert df.attrs["units"]["exact_period_s"] == "s"


def test_plot(tmp_path: Path) -> None:
    pytest.importorskip("matplotlib")
    r = phugoid.sweep(figure=3)
    fig = phugoid.plot(r, path=tmp_path / "fig3.svg")
    assert (tmp_path / "fig3.svg").stat().st_size > 1000
    assert len(fig.axes) == 2
    x = np.linspace(-0.05, -2.0, 20)
    kw = {k: v for k, v in MOF.items() if k != "cm_alpha"}
    lines = {m: phugoid.eigenvalues_dimensional(m, **kw, cm_alpha=x) for m in ("exact", "phillips")}
    phugoid.plot(lines, x, xlabel="C_M,alpha", path=tmp_path / "p.png")
    assert (tmp_path / "p.png").stat().st_size > 1000
