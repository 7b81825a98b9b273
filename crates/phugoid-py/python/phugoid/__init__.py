"""phugoid: the phugoid of a conventional airplane, exact and approximate, vectorized over numpy arrays.

After W. F. Phillips, "Phugoid Approximation for Conventional Airplanes", *Journal of Aircraft* 37(1), 2000;
equation numbers are the paper's. All numerics run in the Rust library ``phugoid-core``; this package converts
arrays, releases the GIL and runs the points in parallel.

Array functions (broadcasting like numpy, any real dtype, NaN+NaNj where a method does not apply or the mode is
not oscillatory, with ``return_status=True`` saying which):

- :func:`eigenvalues` / :func:`eigenvalues_dimensional`: the phugoid eigenvalue by any method;
- :func:`exact` / :func:`exact_dimensional`: the exact eigenvalue and eigenvector of Eq. (1);
- :func:`derivatives`: Eq. (4), dimensional data to the eight dimensionless derivatives;
- :func:`sensitivities`: the exact ``d lambda / d R`` of a mode to each derivative (:data:`SENSITIVITY_NAMES`), or
  what a closed form predicts (:data:`SENSITIVITY_METHODS`).

One airplane: :class:`Case` (keyword arguments or :meth:`Case.from_toml`) and its :meth:`Case.analyze`
(:class:`Analysis`: the exact phugoid and short period, every approximation, the ratios of Eqs. (35)-(37) and
the damping split of Eqs. (40)-(47)).

Sweeps as the CLI's ``phugoid sweep`` runs them (the core's sweep engine, mode tracking, the paper's figures):
:func:`sweep`, returning a :class:`SweepResult` (a dict of numpy columns; ``.to_pandas()``).

Dimensionless eigenvalues are per unit dimensionless time ``tau = 2 V0 t / cbar`` (Eq. 3); ``per_second=True``
converts them to 1/s. Inputs are SI: kg, N, m, m^2, kg m^2, m/s, kg/m^3, m/s^2, rad; coefficient slopes per rad.

Scale-out on Dask: :mod:`phugoid.dask` (``pip install phugoid[dask]``). Plots: :func:`plot`
(``pip install phugoid[plot]``).
"""

from __future__ import annotations

import enum
import inspect
from typing import Any

import numpy as np

from . import _phugoid
from ._case import Analysis, Case, DampingSplit, ExactSolution, Mode, Ratios
from ._handling import levels
from ._response import Response
from ._sweep import Axis, SweepResult, sweep, sweep_parameters
from ._convert import (
    DERIVATIVES as _DERIVATIVES,
    DERIVATIVES_EXACT as _DERIVATIVES_EXACT,
    DIMENSIONAL as _DIMENSIONAL,
    STANDARD_GRAVITY,
    Form as _Form,
    GridTooLarge,
    check_size as _check_size,
    check_method,
    check_threads,
    scalar_or_array as _out,
)

__all__ = [
    "METHODS",
    "EQUATIONS",
    "STANDARD_GRAVITY",
    "Status",
    "GridTooLarge",
    "eigenvalues",
    "exact",
    "buffer_pool",
    "eigenvalues_dimensional",
    "exact_dimensional",
    "derivatives",
    "sensitivities",
    "SENSITIVITY_NAMES",
    "SENSITIVITY_METHODS",
    "levels",
    "Case",
    "Analysis",
    "Mode",
    "ExactSolution",
    "Ratios",
    "DampingSplit",
    "Response",
    "sweep",
    "sweep_parameters",
    "Axis",
    "SweepResult",
    "plot",
    "aircraft",
]

__version__ = "0.1.0"

#: Every method name, exact first, from the core's method table (the equations of each: :data:`EQUATIONS`).
METHODS: tuple[str, ...] = tuple(_phugoid.METHODS)

#: The paper's equations behind each method.
EQUATIONS: dict[str, str] = dict(_phugoid.EQUATIONS)

#: The derivatives :func:`sensitivities` differentiates along, in the order of its last axis (the core's
#: list): Eq. (1)'s ``rx, rz, rm, rg, rx_alpha, rz_alpha, rm_alpha, rm_q``, then the full model's ``rx_u,
#: rz_u, rm_u, rx_q, rz_q, rz_alpha_dot, rm_alpha_dot, climb_angle``.
SENSITIVITY_NAMES: tuple[str, ...] = tuple(_phugoid.SENSITIVITY_NAMES)
#: The methods :func:`sensitivities` takes: ``exact`` and the closed forms whose sensitivities the core
#: differentiates.
SENSITIVITY_METHODS: tuple[str, ...] = tuple(_phugoid.SENSITIVITY_METHODS)


#: Why a point of an array result is (or is not) NaN: one ``uint8`` per point with ``return_status=True``, and
#: the codes of :attr:`SweepResult.status`. The members are the core's one status vocabulary (names and codes
#: as the CLI's CSV and JSON outputs print them, upper-cased here); only ``OSCILLATORY`` points carry a finite
#: eigenvalue, every other code comes with NaN+NaNj.
Status = enum.IntEnum(  # type: ignore[misc]
    "Status", [(name.upper(), code) for code, name in enumerate(_phugoid.STATUS_NAMES)], module=__name__
)
Status.__doc__ = """The status of a point, from the core: ``Status(code).name.lower()`` is the core's name.

- ``OSCILLATORY`` (0): a complex pair; the upper-half-plane eigenvalue is given.
- ``REAL`` (1): the pair is two real roots, no phugoid oscillation (a result, not an error).
- ``NOT_APPLICABLE`` (2): the method does not apply here: C_D/C_L missing (``classic`` Eq. 11,
  ``phillips_level`` Eq. 38), a vanishing denominator (R_M,alpha = 0 in Eq. 6, R_M,alpha - R_z,alpha R_M,q = 0
  in Eqs. 25-28 and 35-37, R_z = 0 in Eq. 34), or R_g R_za < 0 in Eq. (33) (statically unstable).
  ``Case.analyze()`` says which.
- ``INVALID_INPUT`` (3): an input out of its domain at this point. The array functions raise ``ValueError``
  instead; a sweep marks the point (see :attr:`SweepResult.failures`).
- ``SOLVER_FAILED`` (4): the exact eigen-solver did not converge (pathological, though finite, input).
"""


# Bytes per point an array call holds at its peak (inputs expanded to columns, the core's outputs, the
# returned arrays): the size check refuses grids that would not fit before anything is allocated.
def _eigenvalues(method: str, inputs: dict[str, np.ndarray], per_second: bool, threads: Any) -> Any:
    _check_size(inputs, 160)
    return _phugoid.eigenvalues(method, inputs, per_second, threads)


def _exact(
    inputs: dict[str, np.ndarray], mode: str, per_second: bool, threads: Any, out: Any = None
) -> Any:
    if out is None:
        _check_size(inputs, 320)
    return _phugoid.exact(inputs, mode, per_second, threads, out)


def _out_arrays(out: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``out=`` of :func:`exact` checked for type and dtype (shape, contiguity, writeability and overlap with
    the inputs are checked by the extension), with a status array added when not given."""
    if not isinstance(out, tuple) or len(out) not in (2, 3):
        raise ValueError(
            "out: expected a tuple (eigenvalues, eigenvectors) or (eigenvalues, eigenvectors, status) of "
            f"numpy arrays, got {type(out).__name__}"
        )
    arrays = list(out) + ([None] if len(out) == 2 else [])
    for k, (a, dtype) in enumerate(zip(arrays, (np.complex128, np.complex128, np.uint8))):
        if a is None:
            continue
        if not isinstance(a, np.ndarray) or a.dtype != dtype:
            got = f"dtype {a.dtype}" if isinstance(a, np.ndarray) else type(a).__name__
            raise ValueError(f"out[{k}]: expected a numpy array of dtype {np.dtype(dtype).name}, got {got}")
    if arrays[2] is None:
        arrays[2] = np.empty(arrays[0].shape, np.uint8)
    return arrays[0], arrays[1], arrays[2]


def _derivatives(inputs: dict[str, np.ndarray], threads: Any) -> Any:
    _check_size(inputs, 256)
    return _phugoid.derivatives(inputs, threads)


def _eigenvalue_call(
    function: str,
    form: _Form,
    method: str,
    inputs: dict[str, Any],
    per_second: bool,
    return_status: bool,
    threads: Any,
) -> Any:
    """The body of :func:`eigenvalues` and :func:`eigenvalues_dimensional`."""
    method = check_method(method)
    arrays = form.arrays(function, inputs)
    ev, st = _eigenvalues(method, arrays, bool(per_second), check_threads(threads))
    return (_out(ev), _out(st)) if return_status else _out(ev)


def _exact_call(
    function: str,
    form: _Form,
    inputs: dict[str, Any],
    mode: str,
    per_second: bool,
    return_status: bool,
    threads: Any,
    out: Any = None,
) -> Any:
    """The body of :func:`exact` and :func:`exact_dimensional`."""
    given = None if out is None else _out_arrays(out)
    arrays = form.arrays(function, inputs)
    ev, vec, st = _exact(arrays, mode, bool(per_second), check_threads(threads), given)
    if given is not None:
        return (ev, vec, st) if return_status else (ev, vec)
    return (_out(ev), vec, _out(st)) if return_status else (_out(ev), vec)


def _signature(function: Any, form: _Form) -> None:
    """Give ``function(..., **inputs)`` the signature it is called with: its own parameters with ``form``'s
    inputs in place of ``**inputs`` (what ``help()`` and editors show; the stub types them)."""
    sig = inspect.signature(function)
    own = [p for p in sig.parameters.values() if p.kind is not inspect.Parameter.VAR_KEYWORD]
    positional = [p for p in own if p.kind is not inspect.Parameter.KEYWORD_ONLY]
    keywords = [p for p in own if p.kind is inspect.Parameter.KEYWORD_ONLY]
    function.__signature__ = sig.replace(parameters=[*positional, *form.parameters(), *keywords])


def eigenvalues(
    method: str,
    *,
    per_second: bool = False,
    return_status: bool = False,
    threads: int | None = None,
    **inputs: Any,
) -> Any:
    """The phugoid eigenvalue by ``method`` at every broadcast point of the eight derivatives of Eq. (1).

    Parameters
    ----------
    method
        One of :data:`METHODS`; :data:`EQUATIONS` gives the paper's equations of each (``exact``: the
        eigenvalues of Eq. 1). ``classic`` (Eq. 11) and ``phillips_level`` (Eq. 38) need ``cd_over_cl``.
    rx, rz, rm, rg, rx_alpha, rz_alpha, rm_alpha, rm_q
        The dimensionless derivatives R_x, R_z, R_M, R_g, R_x,alpha, R_z,alpha, R_M,alpha, R_M,q of Eq. (1)
        (Eq. 4 gives them from dimensional data; see :func:`derivatives`). Numbers or array-likes of any
        real dtype, broadcast together. ``rg`` must be > 0; all must be finite.
    cd_over_cl
        The drag-to-lift ratio C_D/C_L at equilibrium (dimensionless), used by Eqs. (11) and (38).
    airspeed, chord
        V0 (m/s) and cbar (m), the reference scales of Eq. (3); needed only for ``per_second``.
    per_second
        Return eigenvalues in 1/s (``lambda * 2 V0 / cbar``) instead of per unit tau.
    return_status
        Also return a ``uint8`` array of :class:`Status` codes.
    threads
        Number of threads (a rayon pool of that size); ``None`` uses every core (or ``RAYON_NUM_THREADS``).

    Returns
    -------
    numpy.ndarray of complex128, the broadcast shape
        The phugoid eigenvalue in the upper half-plane (its conjugate is the other root), per unit tau or in
        1/s; NaN+NaNj only where the method does not apply or the phugoid is not oscillatory. A numpy scalar
        when every input is a scalar. With ``return_status``, ``(eigenvalues, status)``.

    Raises
    ------
    ValueError
        Unknown method; an argument that is None, not real numbers, non-finite, or ``rg <= 0`` (the message
        names the argument, its value and its index); shapes that do not broadcast.
    """
    return _eigenvalue_call("eigenvalues", _DERIVATIVES, method, inputs, per_second, return_status, threads)


def exact(
    *,
    mode: str = "phugoid",
    per_second: bool = False,
    return_status: bool = False,
    threads: int | None = None,
    out: tuple[np.ndarray, ...] | None = None,
    **inputs: Any,
) -> Any:
    """The exact phugoid (or short-period) eigenvalue and eigenvector of Eq. (1) at every broadcast point.

    Parameters are those of :func:`eigenvalues` (without ``method`` and ``cd_over_cl``), plus ``mode``:
    ``"phugoid"`` (the pair with the lower undamped natural frequency) or ``"short_period"``.

    Returns
    -------
    (eigenvalues, eigenvectors)
        ``eigenvalues``: complex128 of the broadcast shape, the upper-half-plane root (per unit tau, or 1/s with
        ``per_second``). ``eigenvectors``: complex128 of shape ``(..., 6)`` in the order
        ``(Delta v, Delta alpha, Delta q, Delta xi, Delta zeta, Delta theta)`` (the states of Eq. 1, all
        dimensionless), normalized as the paper prints them: unit 2-norm, the altitude component Delta zeta
        real and positive. NaN where the mode is not oscillatory. With ``return_status``, a third array of
        :class:`Status` codes.

    ``out=(eigenvalues, eigenvectors)`` or ``(eigenvalues, eigenvectors, status)``: C-contiguous, writeable
    arrays of complex128 (the broadcast shape, and that shape plus ``(6,)``) and uint8 (the broadcast shape),
    written in place and returned; for evaluating block after block of a large design space without
    allocating (and, for a new array, mapping) the outputs each time.

    Raises
    ------
    ValueError
        As :func:`eigenvalues`; and for an ``out`` of the wrong type, dtype or shape, not contiguous, not
        writeable, or sharing memory with an input.
    """
    return _exact_call("exact", _DERIVATIVES_EXACT, inputs, mode, per_second, return_status, threads, out)


def sensitivities(
    method: str = "exact",
    *,
    mode: str = "phugoid",
    per_second: bool = False,
    return_status: bool = False,
    threads: int | None = None,
    **inputs: Any,
) -> Any:
    """The derivative of a mode's eigenvalue with respect to each dimensionless derivative, at every
    broadcast point: exact, or what a closed-form approximation of the phugoid predicts.

    ``method="exact"``: ``d lambda / d R = w^T (dA/dR - lambda dE/dR) v / (w^T E v)`` from the left and right
    eigenvectors ``w``, ``v`` of the full model (Eq. 1 when its terms are absent; ``E`` is the mass matrix of
    the alpha-dot terms). ``"phillips"`` (Eq. 34), ``"phillips_level"`` (Eq. 38, needs ``cd_over_cl``) and
    ``"phillips_full"`` (Eq. 34 with the full model's ratios): the closed form differentiated (the phugoid
    only). All analytic, no finite differences; each derivative with every other one (and C_D/C_L) held.

    Parameters are those of :func:`eigenvalues` (the eight derivatives, ``cd_over_cl``, ``airspeed`` and
    ``chord``, the full model's optional terms; no ``out``), plus ``method`` (one of
    :data:`SENSITIVITY_METHODS`), ``mode`` (``"phugoid"`` or, exact only, ``"short_period"``) and
    ``per_second``: the derivatives of the eigenvalue in 1/s, ``(2 V0 / cbar) d lambda / d R`` (needs
    ``airspeed`` and ``chord``), instead of per unit tau.

    Returns
    -------
    gradient
        complex128 of shape ``(..., 16)``: ``d lambda / d R`` of the mode's upper-half-plane root (or the
        larger root of a real pair), the last axis in the order of :data:`SENSITIVITY_NAMES`.
        NaN+NaNj where the mode is at or near a double root (no derivative exists there: status
        ``NOT_APPLICABLE``), where an approximation does not apply (status ``NOT_APPLICABLE``) or the solver
        failed. With ``return_status``, ``(gradient, status)``.

    Raises
    ------
    ValueError
        ``method`` not in :data:`SENSITIVITY_METHODS`, ``mode`` other than ``"phugoid"``/``"short_period"``
        (``"short_period"`` with a closed form), ``per_second`` without the scales, and as :func:`exact` for
        bad inputs.
    """
    if method not in SENSITIVITY_METHODS:
        raise ValueError(f"method = {method!r}: expected one of {', '.join(SENSITIVITY_METHODS)}")
    form = _DERIVATIVES_EXACT if method == "exact" else _DERIVATIVES
    arrays = form.arrays("sensitivities", inputs)
    g, st = _phugoid.sensitivities(arrays, method, mode, bool(per_second), check_threads(threads))
    return (g, _out(st)) if return_status else g


def buffer_pool(limit: int | None = None) -> tuple[int, int]:
    """The reuse of large output buffers: returns ``(limit, held)`` in bytes, after setting ``limit`` if given.

    A large result of :func:`eigenvalues` or :func:`exact` (complex arrays of 1 MiB or more) is fresh memory,
    which the operating system maps and zeroes page by page as it is first written, a large share of the cost
    of an ``exact`` call over many points. When such an array (and every view of it) is freed,
    its buffer is kept, up to ``limit`` bytes in all (default 256 MiB), and the next call that needs a buffer
    of the same size writes into it instead. ``held`` is what is kept now. ``buffer_pool(0)`` frees it all and
    turns reuse off. Results never share memory: a buffer is reused only once nothing refers to it.
    ``out=`` (see :func:`exact`) avoids the allocation explicitly.
    """
    if limit is not None:
        limit = int(limit)
        if limit < 0:
            raise ValueError(f"limit = {limit}: expected a number of bytes >= 0 (or None)")
    lim, held = _phugoid.buffer_pool(limit)
    return int(lim), int(held)


_DIMENSIONAL_DOC = """
    Dimensional inputs (SI), broadcast together; numbers or array-likes of any real dtype:

    - ``mass`` (kg) or ``weight`` (N, ``m = W / g``); ``wing_area`` A_w (m^2); ``chord`` cbar (m);
      ``iyy`` I_yy (kg m^2);
    - ``airspeed`` V0 (m/s); ``density`` rho (kg/m^3) or ``altitude`` (m, geopotential, International
      Standard Atmosphere, -500 m to 20 km); ``gravity`` g (m/s^2, default 9.80665);
    - ``cl``, ``cd``, ``cd_alpha`` (C_L, C_D, C_D,alpha per rad), or a parabolic drag polar ``cd0``, ``oswald``,
      ``aspect_ratio`` (C_D = C_D0 + C_L^2 / (pi e R_A), C_D,alpha from Eq. 44) with C_L from level-flight trim
      (``W = q A_w C_L``) unless ``cl`` is given;
    - ``cl_alpha`` (per rad), ``cm_alpha`` (per rad), ``cm_q`` (per unit ``q cbar / 2 V0``);
    - optional thrust: ``thrust`` F_T (N), ``dthrust_dv`` (N s/m), ``thrust_angle`` (rad), ``thrust_x_offset``,
      ``thrust_z_offset`` (m); missing ones are 0.

    Eq. (4) reduces them to the derivatives of Eq. (1); C_D/C_L is known, so every method applies.
"""


def eigenvalues_dimensional(
    method: str,
    *,
    per_second: bool = False,
    return_status: bool = False,
    threads: int | None = None,
    **inputs: Any,
) -> Any:
    return _eigenvalue_call(
        "eigenvalues_dimensional", _DIMENSIONAL, method, inputs, per_second, return_status, threads
    )


eigenvalues_dimensional.__doc__ = (
    """The phugoid eigenvalue by ``method`` at every broadcast point of dimensional data (Eq. 4, then as
    :func:`eigenvalues`).
"""
    + _DIMENSIONAL_DOC
    + """
    Returns the eigenvalue per unit tau (``tau = 2 V0 t / cbar``, Eq. 3), or in 1/s with ``per_second=True``;
    ``return_status`` and ``threads`` as in :func:`eigenvalues`. A bad value (mass <= 0, NaN, C_L <= 0, ...)
    is a ``ValueError`` naming the argument, its value and its index.
"""
)


def exact_dimensional(
    *,
    mode: str = "phugoid",
    per_second: bool = False,
    return_status: bool = False,
    threads: int | None = None,
    **inputs: Any,
) -> Any:
    return _exact_call("exact_dimensional", _DIMENSIONAL, inputs, mode, per_second, return_status, threads)


exact_dimensional.__doc__ = (
    """The exact phugoid (or ``mode="short_period"``) eigenvalue and eigenvector of Eq. (1) at every broadcast
    point of dimensional data (Eq. 4, then as :func:`exact`).
"""
    + _DIMENSIONAL_DOC
    + """
    Returns ``(eigenvalues, eigenvectors)`` as :func:`exact`: eigenvalues per unit tau (1/s with
    ``per_second``), eigenvectors ``(..., 6)`` in the order v, alpha, q, xi, zeta, theta, unit 2-norm with
    Delta zeta real and positive.
"""
)


#: The keys of :func:`derivatives`' result, in order.
DERIVATIVE_KEYS: tuple[str, ...] = (*_phugoid.DERIVATIVE_NAMES, *_phugoid.EXTRA_NAMES, "cd_over_cl")


def derivatives(*, threads: int | None = None, **inputs: Any) -> dict[str, Any]:
    out = _derivatives(_DIMENSIONAL.arrays("derivatives", inputs), check_threads(threads))
    # Contiguous columns, so that passing them back into eigenvalues() needs no copy.
    return {k: _out(np.ascontiguousarray(out[..., j])) for j, k in enumerate(DERIVATIVE_KEYS)}


derivatives.__doc__ = (
    """Eq. (4): the dimensionless derivatives of Eq. (1) at every broadcast point of dimensional data.
"""
    + _DIMENSIONAL_DOC
    + """
    With ``k = rho A_w cbar / 2m`` and ``k_M = rho A_w cbar^3 / 8 I_yy``: ``R_x = k (-C_D + ...)``,
    ``R_z = k (-C_L - ...)``, ``R_g = g cbar / 2 V0^2``, ``R_x,alpha = k (C_L - C_D,alpha) / 2``,
    ``R_z,alpha = -k (C_L,alpha + C_D) / 2``, ``R_M,alpha = k_M C_M,alpha``, ``R_M,q = k_M C_M,q`` (thrust terms
    as in the paper).

    The full model's terms (``docs/full-model.md``), from its coefficients where given (zero otherwise):
    ``R_x,u = (k/2)(-C_D,u)``, ``R_z,u = (k/2)(-C_L,u)``, ``R_M,u = k_M C_m,u``, ``R_x,q = (k/2)(-C_D,q)``,
    ``R_z,q = (k/2)(-C_L,q)``, ``R_z,alphadot = (k/2)(-C_L,alphadot)``, ``R_M,alphadot = k_M C_m,alphadot``
    and the climb angle (rad).

    Returns a dict ``{rx, rz, rm, rg, rx_alpha, rz_alpha, rm_alpha, rm_q, rx_u, rz_u, rm_u, rx_q, rz_q,
    rz_alpha_dot, rm_alpha_dot, climb_angle, cd_over_cl}`` (:data:`DERIVATIVE_KEYS`) of float64 arrays of the
    broadcast shape (all dimensionless but the climb angle), ready to pass to :func:`eigenvalues` as
    ``**kwargs``.
"""
)


def aircraft() -> list[dict[str, str]]:
    """The library of published airplanes (``phugoid aircraft`` of the CLI): for each, ``name`` (for
    :meth:`Case.aircraft`), ``airplane``, ``condition`` (the flight condition) and ``source`` (report or book,
    table, page). Each is a case file of the repository's ``aircraft/`` directory whose header gives the
    published phugoid and short period."""
    return [dict(d) for d in _phugoid.aircraft_list()]


def plot(
    data: Any,
    x: Any = None,
    *,
    methods: Any = None,
    xlabel: str | None = None,
    title: str | None = None,
    path: Any = None,
) -> Any:
    """Plot phugoid eigenvalues against a parameter: real part (damping) and imaginary part (frequency),
    one line per method (needs matplotlib: ``pip install phugoid[plot]``).

    ``data`` is a one-axis :class:`SweepResult` (its parameter is the x axis, ``<method>_re``/``_im`` the
    lines; units per tau, Eq. 3), or a dict ``{method: complex array}`` with ``x`` the parameter values
    (e.g. from :func:`eigenvalues`). ``methods`` restricts the lines; ``path`` saves the figure (SVG, PNG,
    PDF by extension). Returns the matplotlib ``Figure``.
    """
    from ._plot import plot as _plot

    return _plot(data, x, methods=methods, xlabel=xlabel, title=title, path=path)


for _function, _form in (
    (eigenvalues, _DERIVATIVES),
    (exact, _DERIVATIVES_EXACT),
    (sensitivities, _DERIVATIVES),
    (eigenvalues_dimensional, _DIMENSIONAL),
    (exact_dimensional, _DIMENSIONAL),
    (derivatives, _DIMENSIONAL),
):
    _signature(_function, _form)
del _function, _form
