"""Type stubs of the compiled module ``phugoid._phugoid`` (hand-written; the public API is ``phugoid``).

Every array function takes ``inputs``: a dict of argument name -> float64 numpy array (any shape and strides;
the arrays are broadcast together). The names select the form: the derivatives of Eq. (1)
(``rx, rz, rm, rg, rx_alpha, rz_alpha, rm_alpha, rm_q``, optional ``cd_over_cl``, ``airspeed`` [m/s], ``chord``
[m]) or dimensional SI inputs (see ``DIMENSIONAL_NAMES``), reduced by Eq. (4). Bad values raise ``ValueError``
naming the argument, the value and its index. Eigenvalues are per unit dimensionless time tau (Eq. 3) unless
``per_second``; status codes are ``STATUS_NAMES`` (0 oscillatory, 1 real, 2 not applicable, 3 invalid input,
4 solver failed); only status 0 has a finite eigenvalue.
"""

from typing import Any, Final

import numpy as np
import numpy.typing as npt

Float64Array = npt.NDArray[np.float64]
Complex128Array = npt.NDArray[np.complex128]
StatusArray = npt.NDArray[np.uint8]

#: Method names, exact first: exact, lanchester, classic, bloy, phillips, phillips_level, phillips_quadratic.
METHODS: Final[list[str]]
#: ``(method, equations)`` pairs, e.g. ``("phillips", "Eqs. (34), (20)")``.
EQUATIONS: Final[list[tuple[str, str]]]
#: Status names by code.
STATUS_NAMES: Final[list[str]]
#: ``rx, rz, rm, rg, rx_alpha, rz_alpha, rm_alpha, rm_q``.
DERIVATIVE_NAMES: Final[list[str]]
#: Dimensional argument names (SI): mass, weight, wing_area, chord, iyy, airspeed, density, altitude,
#: gravity, cl, cd, cd_alpha, cd0, oswald, aspect_ratio, cl_alpha, cm_alpha, cm_q, thrust, dthrust_dv,
#: thrust_angle, thrust_x_offset, thrust_z_offset.
DIMENSIONAL_NAMES: Final[list[str]]
EXTRA_NAMES: Final[list[str]]
DIMENSIONAL_DERIVATIVE_NAMES: Final[list[str]]
#: Control derivatives per rad of elevator (``[control]``: cl_de, cd_de, cm_de), for ``Case.response``.
CONTROL_NAMES: Final[list[str]]
#: The derivatives of ``sensitivities``' last axis: DERIVATIVE_NAMES, then EXTRA_NAMES.
SENSITIVITY_NAMES: Final[list[str]]
#: The methods ``sensitivities`` takes: "exact", then the closed forms with sensitivities.
SENSITIVITY_METHODS: Final[list[str]]
#: Points per parallel task.
CHUNK: Final[int]

def eigenvalues(
    method: str,
    inputs: dict[str, Float64Array],
    per_second: bool = False,
    threads: int | None = None,
) -> tuple[Complex128Array, StatusArray]:
    """The phugoid eigenvalue by ``method`` (upper half-plane; NaN+NaNj unless status 0) and the status,
    both of the broadcast shape. Runs without the GIL, on ``threads`` rayon threads (None: all cores)."""

def exact(
    inputs: dict[str, Float64Array],
    mode: str = "phugoid",
    per_second: bool = False,
    threads: int | None = None,
    out: tuple[Complex128Array, Complex128Array, StatusArray] | None = None,
) -> tuple[Complex128Array, Complex128Array, StatusArray]:
    """The exact eigenvalue of the phugoid (or ``mode="short_period"``) of Eq. (1), its eigenvector
    ``(..., 6)`` (v, alpha, q, xi, zeta, theta; unit 2-norm, zeta real > 0), and the status; with ``out``,
    written into (and returned as) the caller's three C-contiguous writeable arrays."""

def sensitivities(
    inputs: dict[str, Float64Array],
    method: str = "exact",
    mode: str = "phugoid",
    per_second: bool = False,
    threads: int | None = None,
) -> tuple[Complex128Array, StatusArray]:
    """``d lambda / d R`` of the phugoid (or, exact only, ``mode="short_period"``) by ``method`` (one of
    SENSITIVITY_METHODS), ``(..., 16)`` in the order of SENSITIVITY_NAMES (NaN at a double root or where the
    method does not apply, status 2), per unit tau or with ``per_second`` in 1/s, and the status."""

def buffer_pool(limit: int | None = None) -> tuple[int, int]:
    """Set (with ``limit``) and read the bytes of freed large outputs kept for reuse: ``(limit, held)``."""

def derivatives(inputs: dict[str, Float64Array], threads: int | None = None) -> Float64Array:
    """Eq. (4) for dimensional inputs: ``(..., 17)`` holding the eight derivatives, the full model's eight
    terms (``EXTRA_NAMES``) and C_D/C_L."""

def levels(
    phugoid_re: Float64Array,
    phugoid_im: Float64Array,
    short_period_re: Float64Array,
    short_period_im: Float64Array,
    short_period_smaller: Float64Array,
    n_alpha: Float64Array | None,
    category: str,
    aircraft_class: str | None = None,
) -> tuple[Any, Any]:
    """The core's level columns (``handling::levels``), 1-D contiguous inputs in 1/s: uint8 codes 1-4, 0 not
    judged."""

def case_criteria(data: bytes, source: str) -> tuple[str | None, str | None]:
    """A case file's ``[condition] category`` and ``[aircraft] class`` (names or None)."""

def analyze(
    inputs: dict[str, Float64Array],
    case: str | None = None,
    category: str | None = None,
    aircraft_class: str | None = None,
) -> dict[str, Any]:
    """The core's ``Analysis`` of one airplane (0-d inputs): keys ``derivatives``, ``cd_over_cl``, ``scales``,
    ``exact`` (``eigenvalues``, ``phugoid``, ``short_period``), ``approximations`` (method -> mode dict, or the
    reason it does not apply), ``ratios`` (Eqs. 35-37, or a reason), ``natural_frequency`` (Eq. 33),
    ``natural_frequency_per_s`` (Eq. 39), ``damping`` (per tau), ``damping_form``, ``damping_per_s``. A mode dict
    has ``oscillatory``, ``divergent``, ``eigenvalue``, ``roots``, ``eigenvector``, ``undamped_frequency``,
    ``damped_frequency``, ``damping_ratio``, ``time_to_half``, ``time_to_double`` and, with scales,
    ``eigenvalue_per_s``, ``period_s``, ``damped_frequency_per_s``, ``undamped_frequency_per_s``,
    ``time_to_half_s``, ``time_to_double_s``."""

def load_case(
    path: str | None = None,
    avl_st: str | None = None,
    avl_mass: str | None = None,
    overrides: list[tuple[str, float]] = ...,
    aircraft: str | None = None,
) -> dict[str, Any]:
    """A case read and merged by the core (case file or published airplane, AVL files, overrides):
    ``inputs``, ``case``, ``provenance``; ``ValueError`` for an unknown airplane."""

def model(inputs: dict[str, Float64Array]) -> dict[str, Any]:
    """The validated model of one airplane: ``derivatives``, ``cd_over_cl``, ``scales``."""

def example(name: str) -> dict[str, float]:
    """Keyword inputs of a built-in example: ``"paper"`` or ``"mechanics_of_flight"``."""

def response(
    inputs: dict[str, np.ndarray],
    t: np.ndarray | None = None,
    initial: dict[str, float] | None = None,
    mode: str | None = None,
    amplitude: float | None = None,
    elevator: float | None = None,
    thrust: float | None = None,
    methods: list[str] | None = None,
    duration: float | None = None,
    samples: int | None = None,
) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    """The core's time response of one airplane: its columns by name and ``{path, initial_state, units,
    omitted}``."""

def aircraft_list() -> list[dict[str, str]]:
    """The published airplanes: ``name``, ``airplane``, ``condition``, ``source`` of each."""

def closest_name(name: str, candidates: list[str]) -> str | None:
    """The candidate ``name`` is a typo of, by the core's rule (the CLI's "did you mean"), or ``None``."""

def sweep(
    case: dict[str, Float64Array] | None = None,
    axes: list[tuple[str, float, float, int, bool]] = ...,
    figure: int | None = None,
    methods: list[str] | None = None,
    crossings: bool = False,
    threads: int | None = None,
) -> dict[str, Any]:
    """The core's sweep: ``columns`` (name -> float64 array), ``units``, ``descriptions``, ``flags``,
    ``status`` (method -> uint8 codes), ``failures``, ``crossings``, ``header``, ``shape``, ``parameters``,
    ``title``."""

def sweep_parameters() -> list[tuple[str, str, str]]:
    """``(name, unit, description)`` of every sweep parameter."""
