"""The numbers printed in the paper's Results section, through the Python API.

The printed values are copied from the paper; each computed one must round to it (within 5e-7). Where the
printed inputs (three significant figures) cannot give back a printed digit, the test says by how much, as the
core's own tests do (tests/paper_results.rs).
"""

from __future__ import annotations

import numpy as np
import pytest

import phugoid
from conftest import PAPER, PAPER_AIRSPEED, PAPER_CD_OVER_CL, PAPER_CHORD, PRINTED

EXACT_EIGENVALUE = complex(-0.000258, 0.003242)
EXACT_VECTOR = np.array(
    [
        0.002081 + 0.000370j,
        -0.000115 - 0.000025j,
        0.000008 + 0.000001j,
        0.062661 - 0.646781j,
        0.760090,
        0.000081 - 0.002489j,
    ]
)
#: Eqs. (20) and (38).
PHILLIPS_EIGENVALUE = complex(-0.000257, 0.003233)
PHILLIPS_VECTOR = np.array(
    [
        0.002077 + 0.000370j,
        -0.000115 - 0.000025j,
        0.000008 + 0.000001j,
        0.062894 - 0.647399j,
        0.759545,
        0.000081 - 0.002481j,
    ]
)
#: Printed as "Eqs. (6) and (7)"; it is Eqs. (11)-(12) with the printed C_D/C_L (see the core's tests).
THIRD_EIGENVALUE = complex(-0.000354, 0.003916)
THIRD_VECTOR = np.array(
    [
        0.002233 + 0.000407j,
        0.0,
        0.000012 + 0.000002j,
        0.051940 - 0.575005j,
        0.816490,
        0.000289 - 0.003197j,
    ]
)


def assert_printed(computed: complex | np.ndarray, printed: complex | np.ndarray) -> None:
    c = np.asarray(computed)
    p = np.asarray(printed)
    assert np.all(np.abs(c.real - p.real) <= PRINTED), (c, p)
    assert np.all(np.abs(c.imag - p.imag) <= PRINTED), (c, p)


def test_exact_eigenvalue_through_the_array_api() -> None:
    ev = phugoid.eigenvalues("exact", **PAPER)
    assert isinstance(ev, np.complex128)
    assert_printed(ev, EXACT_EIGENVALUE)
    ev2, vec = phugoid.exact(**PAPER)
    assert ev2 == ev
    assert vec.shape == (6,)


def test_exact_eigenvector_misses_two_digits_by_the_input_rounding() -> None:
    _, vec = phugoid.exact(**PAPER)
    diff = vec - EXACT_VECTOR
    bad = [(i, part) for i in range(6) for part, x in (("re", diff[i].real), ("im", diff[i].imag)) if abs(x) > PRINTED]
    # Re(Delta xi) 0.062695 against 0.062661 and Delta zeta 0.760087 against 0.760090: the two components that
    # carry the division by the small eigenvalue; the paper computed from unrounded derivatives.
    assert bad == [(3, "re"), (4, "re")]
    assert 3.3e-5 < diff[3].real < 3.5e-5
    assert -3.5e-6 < diff[4].real < -2.5e-6


def test_exact_solution_inside_the_printed_rounding_gives_every_digit() -> None:
    # Inputs within half a unit of each printed digit (the core's tests found them with numpy.linalg.eig).
    within = dict(
        rx=-0.000709611,
        rz=-0.005560479,
        rm=0.0,
        rg=0.002780216,
        rx_alpha=0.000301997,
        rz_alpha=-0.031508692,
        rm_alpha=-0.002199699,
        rm_q=-0.032115843,
    )
    for k, v in within.items():
        assert abs(v - PAPER[k]) <= 5e-6
    ev, vec = phugoid.exact(**within)
    assert_printed(ev, EXACT_EIGENVALUE)
    assert_printed(vec, EXACT_VECTOR)


def test_eq38_and_eq20_to_every_printed_digit() -> None:
    ev = phugoid.eigenvalues("phillips_level", **PAPER, cd_over_cl=PAPER_CD_OVER_CL)
    assert_printed(ev, PHILLIPS_EIGENVALUE)
    analysis = phugoid.Case(**PAPER, cd_over_cl=PAPER_CD_OVER_CL).analyze()
    mode = analysis.phugoid("phillips_level")
    assert mode is not None
    assert_printed(mode.eigenvalue, PHILLIPS_EIGENVALUE)
    assert_printed(mode.eigenvector, PHILLIPS_VECTOR)


def test_third_solution_is_eq11_eq12() -> None:
    ev = phugoid.eigenvalues("classic", **PAPER, cd_over_cl=PAPER_CD_OVER_CL)
    assert_printed(ev, THIRD_EIGENVALUE)
    mode = phugoid.Case(**PAPER, cd_over_cl=PAPER_CD_OVER_CL).analyze().phugoid("classic")
    assert_printed(mode.eigenvector, THIRD_VECTOR)
    # Eq. (6) itself from the rounded R_x = -0.00071 gives -0.000355 +- 0.003915i.
    assert_printed(phugoid.eigenvalues("bloy", **PAPER), complex(-0.000355, 0.003915))


def test_analysis_of_the_paper_case() -> None:
    case = phugoid.Case.paper()
    assert case.cd_over_cl == pytest.approx(PAPER_CD_OVER_CL, rel=1e-15)
    assert case.scales == {"airspeed": PAPER_AIRSPEED, "chord": PAPER_CHORD}
    a = case.analyze()
    assert_printed(a.exact.phugoid.eigenvalue, EXACT_EIGENVALUE)
    # Eq. (3): 1/s = per tau * 2 V0 / cbar; period = 2 pi / omega_d.
    factor = 2 * PAPER_AIRSPEED / PAPER_CHORD
    ph = a.exact.phugoid
    assert ph.eigenvalue_per_s == pytest.approx(ph.eigenvalue * factor, rel=1e-14)
    assert ph.period_s == pytest.approx(2 * np.pi / (ph.eigenvalue.imag * factor), rel=1e-12)
    assert ph.damping_ratio == pytest.approx(-ph.eigenvalue.real / abs(ph.eigenvalue), rel=1e-12)
    assert ph.time_to_half_s == pytest.approx(np.log(2) / (-ph.eigenvalue.real * factor), rel=1e-12)
    assert ph.time_to_double_s is None
    assert 29 < ph.period_s < 31
    # The ratios of Eqs. (35)-(37), written out.
    d = PAPER
    den = d["rm_alpha"] - d["rz_alpha"] * d["rm_q"]
    rs = d["rm_alpha"] / den
    assert a.ratios.stability == pytest.approx(rs, rel=1e-14)
    assert a.ratios.pitch_damping == pytest.approx(d["rx_alpha"] * d["rm_q"] / den, rel=1e-14)
    assert a.ratios.phase_divergence == pytest.approx(
        d["rg"] * rs * (d["rz_alpha"] + d["rm_q"]) / den, rel=1e-14
    )
    # Eq. (38) split (level flight): drag R_g C_D/C_L, pitch R_g R_d, phase -R_g R_p, per tau.
    assert a.damping_form == "Eq. (38)"
    assert a.damping.drag == pytest.approx(d["rg"] * PAPER_CD_OVER_CL, rel=1e-14)
    assert a.damping.pitch == pytest.approx(d["rg"] * a.ratios.pitch_damping, rel=1e-14)
    assert a.damping.phase == pytest.approx(-d["rg"] * a.ratios.phase_divergence, rel=1e-14)
    assert a.damping_per_s.total == pytest.approx(a.damping.total * factor, rel=1e-12)
    # Eq. (33) and Eq. (39).
    rza = -d["rz"] * d["rm_alpha"] / den
    assert a.natural_frequency == pytest.approx(np.sqrt(d["rg"] * rza), rel=1e-14)
    assert a.natural_frequency_per_s == pytest.approx(factor * d["rg"] * np.sqrt(2 * rs), rel=1e-12)
    # Every approximation applies to the paper's case.
    assert set(a.approximations) == set(phugoid.METHODS) - {"exact"}
    assert a.not_applicable == {}


def test_mechanics_of_flight_reduces_to_the_printed_derivatives() -> None:
    case = phugoid.Case.mechanics_of_flight()
    assert case.form == "dimensional"
    got = case.derivatives
    for k, v in PAPER.items():
        if k == "rz":
            # -0.0055663 is printed -0.00556: truncated, not rounded (0.63 units of the last digit).
            assert -0.70e-5 < got[k] - v < -0.60e-5, got[k]
        else:
            # Printed to three significant figures (R_M = 0 exactly): within half a unit of the last digit.
            assert abs(got[k] - v) <= 5e-6, (k, got[k], v)
    # The same through the array function of Eq. (4).
    arr = phugoid.derivatives(**case.inputs)
    for k in PAPER:
        assert arr[k] == got[k]
