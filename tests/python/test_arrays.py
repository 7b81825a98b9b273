"""Array handling of the vectorized functions: broadcasting, dtypes, strides, empty arrays, bad values,
threads, results in 1/s, and the dimensional forms (Eq. 4 written out here with numpy)."""

from __future__ import annotations

import numpy as np
import pytest

import phugoid
from conftest import PAPER, PAPER_CD_OVER_CL, generated_airplanes

MOF = phugoid.Case.mechanics_of_flight().inputs


def scalar_ev(method: str, **kw) -> complex:
    return complex(phugoid.eigenvalues(method, **kw))


# --- broadcasting ---------------------------------------------------------------------------------------


def test_broadcasting_follows_numpy() -> None:
    rm_alpha = np.linspace(-0.004, -0.001, 3)[:, None]
    rm_q = np.linspace(-0.05, -0.02, 4)
    kw = dict(PAPER, rm_alpha=rm_alpha, rm_q=rm_q)
    for method in ("exact", "phillips", "bloy"):
        ev = phugoid.eigenvalues(method, **kw)
        assert ev.shape == (3, 4) and ev.dtype == np.complex128
        for i in range(3):
            for j in range(4):
                one = scalar_ev(method, **dict(PAPER, rm_alpha=rm_alpha[i, 0], rm_q=rm_q[j]))
                assert ev[i, j] == one
    ev, vec = phugoid.exact(**kw)
    assert vec.shape == (3, 4, 6)
    _, v1 = phugoid.exact(**dict(PAPER, rm_alpha=rm_alpha[2, 0], rm_q=rm_q[1]))
    np.testing.assert_array_equal(vec[2, 1], v1)


def test_non_broadcasting_shapes_name_the_arguments() -> None:
    with pytest.raises(ValueError, match=r"rz has shape \(4,\).*\(3,\).*rx"):
        phugoid.eigenvalues("exact", **dict(PAPER, rx=np.full(3, -0.0007), rz=np.full(4, -0.0055)))
    with pytest.raises(ValueError, match="does not broadcast"):
        phugoid.exact(**dict(PAPER, rm_q=np.zeros((2, 3)) - 0.03, rg=np.full((3, 2), 0.00278)))


def test_scalars_give_numpy_scalars_and_lists_are_arrays() -> None:
    ev = phugoid.eigenvalues("phillips", **PAPER)
    assert isinstance(ev, np.complex128)
    ev, st = phugoid.eigenvalues("phillips", **PAPER, return_status=True)
    assert isinstance(st, np.uint8) and st == phugoid.Status.OSCILLATORY
    ev = phugoid.eigenvalues("phillips", **dict(PAPER, rm_q=[-0.03, -0.032, -0.04]))
    assert ev.shape == (3,)
    ev = phugoid.eigenvalues("phillips", **dict(PAPER, rm_q=(-0.03,)))
    assert ev.shape == (1,)


# --- dtypes and strides --------------------------------------------------------------------------------


def test_integer_and_float32_inputs_are_converted() -> None:
    d = generated_airplanes(50, seed=3)
    f32 = {k: v.astype(np.float32) for k, v in d.items()}
    as64 = {k: v.astype(np.float64) for k, v in f32.items()}
    np.testing.assert_array_equal(phugoid.eigenvalues("exact", **f32), phugoid.eigenvalues("exact", **as64))
    # Integers (R_M = 0 as an int, an int array too).
    a = phugoid.eigenvalues("exact", **dict(PAPER, rm=0))
    b = phugoid.eigenvalues("exact", **dict(PAPER, rm=np.zeros(3, dtype=np.int32)))
    assert np.all(b == a)
    c = phugoid.eigenvalues("exact", **dict(PAPER, rm=np.zeros(2, dtype=np.uint8)))
    assert np.all(c == a)
    # float16 and longdouble are floats too.
    phugoid.eigenvalues("phillips", **dict(PAPER, rm_q=np.float16(-0.032)))
    phugoid.eigenvalues("phillips", **dict(PAPER, rm_q=np.longdouble(-0.032)))


def test_non_contiguous_arrays() -> None:
    d = generated_airplanes(400, seed=9)
    base = phugoid.exact(**d)
    strided = {k: np.repeat(v, 2)[::2] for k, v in d.items()}
    assert not strided["rx"].flags.c_contiguous
    got = phugoid.exact(**strided)
    np.testing.assert_array_equal(got[0], base[0])
    np.testing.assert_array_equal(got[1], base[1])
    # A transposed (Fortran-ordered) 2-D grid and a broadcast view with zero strides.
    grid = {k: v.reshape(20, 20).T for k, v in d.items()}
    ev = phugoid.eigenvalues("exact", **grid)
    np.testing.assert_array_equal(ev, base[0].reshape(20, 20).T)
    view = np.broadcast_to(np.float64(-0.03212), (5, 7))
    ev = phugoid.eigenvalues("phillips", **dict(PAPER, rm_q=view))
    assert ev.shape == (5, 7) and np.all(ev == scalar_ev("phillips", **PAPER))


def test_empty_arrays() -> None:
    e = np.array([])
    ev = phugoid.eigenvalues("phillips", **dict(PAPER, rx=e))
    assert ev.shape == (0,) and ev.dtype == np.complex128
    ev, vec, st = phugoid.exact(**dict(PAPER, rm_q=np.zeros((0, 3))), return_status=True)
    assert ev.shape == (0, 3) and vec.shape == (0, 3, 6) and st.shape == (0, 3)
    ev = phugoid.eigenvalues_dimensional("exact", **dict(MOF, airspeed=np.zeros((2, 0))))
    assert ev.shape == (2, 0)


# --- bad values -----------------------------------------------------------------------------------------


def test_nan_and_inf_name_the_argument_value_and_index() -> None:
    rx = np.full(5, -0.00071)
    rx[2] = np.nan
    with pytest.raises(ValueError, match=r"^rx\[2\] = NaN: expected a finite number$"):
        phugoid.eigenvalues("exact", **dict(PAPER, rx=rx))
    rm_q = np.full((2, 3), -0.032)
    rm_q[1, 2] = np.inf
    with pytest.raises(ValueError, match=r"^rm_q\[1, 2\] = inf"):
        phugoid.exact(**dict(PAPER, rm_q=rm_q))
    with pytest.raises(ValueError, match=r"^rg = 0: expected a finite number > 0$"):
        phugoid.eigenvalues("phillips", **dict(PAPER, rg=0.0))
    with pytest.raises(ValueError, match=r"^cd_over_cl\[1\] = NaN"):
        phugoid.eigenvalues("classic", **PAPER, cd_over_cl=[0.1, np.nan])
    # The index is the argument's own, also when it is broadcast against a larger grid.
    rg = np.array([0.00278, -1.0])
    with pytest.raises(ValueError, match=r"^rg\[1\] = -1: expected a finite number > 0"):
        phugoid.eigenvalues("exact", **dict(PAPER, rg=rg, rm_q=np.full((4, 1), -0.03)))


def test_none_objects_strings_complex_and_booleans_are_value_errors() -> None:
    with pytest.raises(ValueError, match=r"^rx = None: expected a number"):
        phugoid.eigenvalues("exact", **dict(PAPER, rx=None))
    with pytest.raises(ValueError, match=r"^rz\[1\] = None: expected a real number"):
        phugoid.eigenvalues("exact", **dict(PAPER, rz=[-0.0055, None, -0.0056]))
    with pytest.raises(ValueError, match=r"^rz\[0\] = 'a'"):
        phugoid.eigenvalues("exact", **dict(PAPER, rz=np.array(["a", 1.0], dtype=object)))
    with pytest.raises(ValueError, match=r"^rz = '0.1'"):
        phugoid.eigenvalues("exact", **dict(PAPER, rz="0.1"))
    with pytest.raises(ValueError, match=r"^rz\[0\] = np.str_\('0.1'\)|^rz\[0\] = '0.1'"):
        phugoid.eigenvalues("exact", **dict(PAPER, rz=np.array(["0.1"])))
    with pytest.raises(ValueError, match=r"^rz.*complex"):
        phugoid.eigenvalues("exact", **dict(PAPER, rz=np.array([1j])))
    with pytest.raises(ValueError, match=r"^rm: expected real numbers, got booleans"):
        phugoid.eigenvalues("exact", **dict(PAPER, rm=False))
    with pytest.raises(ValueError, match=r"^rm_q: not an array of numbers"):
        phugoid.eigenvalues("exact", **dict(PAPER, rm_q=[[1.0, 2.0], [3.0]]))
    # An object array of real numbers is converted.
    obj = np.array([-0.032, -0.03], dtype=object)
    ev = phugoid.eigenvalues("exact", **dict(PAPER, rm_q=obj))
    np.testing.assert_array_equal(ev, phugoid.eigenvalues("exact", **dict(PAPER, rm_q=[-0.032, -0.03])))


def test_method_and_thread_arguments() -> None:
    with pytest.raises(ValueError, match=r'method = "philips": expected one of exact, lanchester'):
        phugoid.eigenvalues("philips", **PAPER)
    with pytest.raises(ValueError, match="method = 3"):
        phugoid.eigenvalues(3, **PAPER)  # type: ignore[arg-type]
    for bad in (0, -1, 1.5, True):
        with pytest.raises(ValueError, match="threads"):
            phugoid.eigenvalues("exact", **PAPER, threads=bad)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="mode"):
        phugoid.exact(**PAPER, mode="dutch_roll")
    with pytest.raises(TypeError):
        phugoid.eigenvalues("exact", rx=1.0)  # type: ignore[call-arg]


def test_results_do_not_depend_on_the_thread_count() -> None:
    d = generated_airplanes(20_000, seed=21)  # ten chunks
    for method in ("exact", "phillips", "phillips_quadratic"):
        one = phugoid.eigenvalues(method, **d, threads=1)
        two = phugoid.eigenvalues(method, **d, threads=2)
        default = phugoid.eigenvalues(method, **d)
        assert one.tobytes() == two.tobytes() == default.tobytes()
    a = phugoid.exact(**d, threads=1)[1]
    b = phugoid.exact(**d, threads=2)[1]
    assert a.tobytes() == b.tobytes()
    # The first bad point is reported whatever the scheduling.
    d["rz"][[15_000, 3_000]] = np.nan
    for t in (1, 2):
        with pytest.raises(ValueError, match=r"^rz\[3000\]"):
            phugoid.exact(**d, threads=t)


# --- seconds and the dimensional form ------------------------------------------------------------------


def test_per_second_is_eq3() -> None:
    v0, c = 54.864, 1.709
    per_tau = phugoid.eigenvalues("exact", **PAPER)
    per_s = phugoid.eigenvalues("exact", **PAPER, airspeed=v0, chord=c, per_second=True)
    assert per_s == pytest.approx(per_tau * 2 * v0 / c, rel=1e-15)
    with pytest.raises(ValueError, match="per_second=True needs the reference scales"):
        phugoid.eigenvalues("exact", **PAPER, per_second=True)
    with pytest.raises(ValueError, match="airspeed and chord go together"):
        phugoid.eigenvalues("exact", **PAPER, airspeed=v0)
    with pytest.raises(ValueError, match=r"^chord = -1: expected a finite number > 0"):
        phugoid.eigenvalues("exact", **PAPER, airspeed=v0, chord=-1.0)


def eq4(mass, wing_area, chord, iyy, airspeed, density, cl, cd, cl_alpha, cd_alpha, cm_alpha, cm_q, gravity):
    """Eq. (4) without thrust, written out."""
    k = density * wing_area * chord / (2 * mass)
    km = density * wing_area * chord**3 / (8 * iyy)
    return dict(
        rx=-k * cd,
        rz=-k * cl,
        rm=0.0 * k,
        rg=gravity * chord / (2 * airspeed**2),
        rx_alpha=k * (cl - cd_alpha) / 2,
        rz_alpha=k * (-cl_alpha - cd) / 2,
        rm_alpha=km * cm_alpha,
        rm_q=km * cm_q,
    )


def test_dimensional_form_is_eq4_then_the_derivative_form() -> None:
    rng = np.random.default_rng(4)
    n = 300
    kw = {k: v * rng.uniform(0.6, 1.6, n) for k, v in MOF.items() if k != "gravity"}
    kw["gravity"] = 9.80665
    d = phugoid.derivatives(**kw)
    want = eq4(**kw)
    for k, v in want.items():
        np.testing.assert_allclose(d[k], v, rtol=1e-13, atol=1e-300)
    np.testing.assert_allclose(d["cd_over_cl"], kw["cd"] / kw["cl"], rtol=1e-15)
    for method in phugoid.METHODS:
        a = phugoid.eigenvalues_dimensional(method, **kw)
        b = phugoid.eigenvalues(method, **d)
        np.testing.assert_array_equal(a, b)
    ev, vec = phugoid.exact_dimensional(**kw)
    ev2, vec2 = phugoid.exact(**{k: d[k] for k in phugoid._phugoid.DERIVATIVE_NAMES})
    np.testing.assert_array_equal(ev, ev2)
    np.testing.assert_array_equal(vec, vec2)
    per_s = phugoid.eigenvalues_dimensional("exact", **kw, per_second=True)
    np.testing.assert_allclose(per_s, ev * 2 * kw["airspeed"] / kw["chord"], rtol=1e-14)


def test_dimensional_alternatives_weight_altitude_polar_thrust() -> None:
    g = MOF["gravity"]
    base = phugoid.eigenvalues_dimensional("exact", **MOF)
    w = dict(MOF)
    w["weight"] = w.pop("mass") * g
    assert phugoid.eigenvalues_dimensional("exact", **w) == pytest.approx(base, rel=1e-14)
    # Sea level of the standard atmosphere is 1.225 kg/m^3 (the example's 0.002377 slug/ft^3 = 1.22506).
    alt = dict(MOF)
    del alt["density"]
    ev = phugoid.eigenvalues_dimensional("exact", **alt, altitude=np.array([0.0, 3000.0]))
    rho = dict(MOF, density=1.225)
    assert ev[0] == pytest.approx(phugoid.eigenvalues_dimensional("exact", **rho), rel=1e-4)
    assert ev[1] != ev[0]
    # A drag polar, trimmed: C_L = W / (q A_w), C_D = C_D0 + C_L^2 / (pi e A), C_D,alpha = 2 C_L,alpha C_L / (pi e A).
    polar = {k: v for k, v in MOF.items() if k not in ("cl", "cd", "cd_alpha")}
    cd0, e, ar = 0.025, 0.8, 6.0
    d = phugoid.derivatives(**polar, cd0=cd0, oswald=e, aspect_ratio=ar)
    q = 0.5 * MOF["density"] * MOF["airspeed"] ** 2
    cl = MOF["mass"] * g / (q * MOF["wing_area"])
    cd = cd0 + cl**2 / (np.pi * e * ar)
    cda = 2 * MOF["cl_alpha"] * cl / (np.pi * e * ar)
    want = eq4(**dict(polar, cl=cl, cd=cd, cd_alpha=cda))
    for k, v in want.items():
        assert d[k] == pytest.approx(v, rel=1e-13, abs=1e-300)
    # Thrust offset: R_M of Eq. (4) (thrust 1500 N, 0.3 m below the CG, aligned).
    d = phugoid.derivatives(**MOF, thrust=1500.0, thrust_z_offset=0.3)
    rho, s, c, v = MOF["density"], MOF["wing_area"], MOF["chord"], MOF["airspeed"]
    rm = rho * s * c**3 / (4 * MOF["iyy"]) * (-1500.0 / (0.5 * rho * v**2 * s)) * 0.3 / c
    assert d["rm"] == pytest.approx(rm, rel=1e-13)


def test_dimensional_bad_values_and_combinations() -> None:
    with pytest.raises(ValueError, match=r"^mass\[1\] = -1: expected a finite number > 0"):
        phugoid.eigenvalues_dimensional("exact", **dict(MOF, mass=[1000.0, -1.0]))
    with pytest.raises(ValueError, match=r"^density = 0: expected a finite number > 0"):
        phugoid.eigenvalues_dimensional("exact", **dict(MOF, density=0))
    with pytest.raises(ValueError, match=r"^cl = -0.1: expected a finite number > 0"):
        phugoid.exact_dimensional(**dict(MOF, cl=-0.1))
    with pytest.raises(ValueError, match=r"^altitude = 30000: expected a geopotential altitude"):
        phugoid.eigenvalues_dimensional("exact", **{k: v for k, v in MOF.items() if k != "density"}, altitude=3e4)
    with pytest.raises(ValueError, match="give mass or weight, not both"):
        phugoid.eigenvalues_dimensional("exact", **MOF, weight=1e4)
    with pytest.raises(ValueError, match="missing argument: mass or weight"):
        phugoid.eigenvalues_dimensional("exact", **{k: v for k, v in MOF.items() if k != "mass"})
    with pytest.raises(ValueError, match=r"^oswald = 0: expected a finite number > 0"):
        phugoid.derivatives(
            **{k: v for k, v in MOF.items() if k not in ("cd", "cd_alpha")}, cd0=0.02, oswald=0.0, aspect_ratio=7.0
        )
    with pytest.raises(ValueError, match="not both"):
        phugoid.derivatives(**MOF, cd0=0.02, oswald=0.8, aspect_ratio=7.0)


def test_a_grid_too_large_for_memory_is_refused_with_its_size() -> None:
    a = np.zeros((1, 10**6)) - 0.032
    b = np.zeros((10**6, 1)) - 0.0022
    with pytest.raises(phugoid.GridTooLarge, match=r"broadcast shape \(1000000, 1000000\) is 1e\+12 points"):
        phugoid.exact(**dict(PAPER, rm_q=a, rm_alpha=b))
    with pytest.raises(ValueError, match="GiB"):
        phugoid.eigenvalues("phillips", **dict(PAPER, rm_q=a, rm_alpha=b))
    with pytest.raises(MemoryError):
        phugoid.derivatives(**dict(MOF, cm_q=a, cm_alpha=b))


def test_nan_cd_over_cl_is_an_error_even_where_unused() -> None:
    with pytest.raises(ValueError, match=r"^cd_over_cl = NaN: expected a finite number"):
        phugoid.eigenvalues("exact", **PAPER, cd_over_cl=np.nan)
    with pytest.raises(ValueError, match=r"^cd_over_cl\[1\] = inf"):
        phugoid.eigenvalues("bloy", **PAPER, cd_over_cl=[0.1, np.inf])


def test_exact_into_out_arrays_is_the_same_as_fresh_outputs() -> None:
    d = generated_airplanes(3000)
    ev, vec, st = phugoid.exact(**d, return_status=True)
    n = len(d["rx"])
    out = (np.full(n, 7.0 + 7.0j), np.full((n, 6), 7.0 + 7.0j), np.full(n, 9, np.uint8))
    got = phugoid.exact(**d, return_status=True, out=out)
    assert all(g is o for g, o in zip(got, out)), "out= arrays are returned as they are"
    np.testing.assert_array_equal(out[0], ev)
    np.testing.assert_array_equal(out[1], vec)
    np.testing.assert_array_equal(out[2], st)
    # Without the status array; with threads; on a broadcast grid.
    e2, v2 = np.empty(n, complex), np.empty((n, 6), complex)
    phugoid.exact(**d, out=(e2, v2), threads=2)
    np.testing.assert_array_equal(e2, ev)
    np.testing.assert_array_equal(v2, vec)
    rm_q = np.linspace(-0.05, -0.02, 4)[:, None]
    ref, rvec = phugoid.exact(**dict(PAPER, rm_q=rm_q, rx=np.full(3, -0.00071)))
    g = (np.empty((4, 3), complex), np.empty((4, 3, 6), complex))
    phugoid.exact(**dict(PAPER, rm_q=rm_q, rx=np.full(3, -0.00071)), out=g)
    np.testing.assert_array_equal(g[0], ref)
    np.testing.assert_array_equal(g[1], rvec)


def test_bad_out_arrays_are_value_errors() -> None:
    rx = np.full(5, -0.00071)
    d = dict(PAPER, rx=rx)
    good = (np.empty(5, complex), np.empty((5, 6), complex))
    with pytest.raises(ValueError, match=r"^out: expected a tuple"):
        phugoid.exact(**d, out=[good[0], good[1]])
    with pytest.raises(ValueError, match=r"^out\[0\]: expected a numpy array of dtype complex128, got dtype float64"):
        phugoid.exact(**d, out=(np.empty(5), good[1]))
    with pytest.raises(ValueError, match=r"^out\[1\] has shape \(5, 5\): expected \(5, 6\)"):
        phugoid.exact(**d, out=(good[0], np.empty((5, 5), complex)))
    with pytest.raises(ValueError, match=r"^out\[0\] has shape \(4,\): expected \(5,\)"):
        phugoid.exact(**d, out=(np.empty(4, complex), good[1]))
    with pytest.raises(ValueError, match=r"^out\[1\]: expected a C-contiguous array"):
        phugoid.exact(**d, out=(good[0], np.empty((6, 5), complex).T))
    locked = np.empty(5, complex)
    locked.flags.writeable = False
    with pytest.raises(ValueError, match=r"^out\[0\]: "):
        phugoid.exact(**d, out=(locked, good[1]))
    with pytest.raises(ValueError, match=r"^out\[2\]: expected a numpy array of dtype uint8"):
        phugoid.exact(**d, out=(good[0], good[1], np.empty(5, np.int64)))
    # Overlapping out arrays are refused (they would be written as two outputs at once).
    same = np.empty((5, 6), complex)
    with pytest.raises(ValueError, match=r"^out\[1\]: "):
        phugoid.exact(**d, out=(same.ravel()[:5], same))
