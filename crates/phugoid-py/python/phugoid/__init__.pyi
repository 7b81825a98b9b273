# Type stub of the package ``phugoid`` (hand-written). The array functions take their inputs as ``**inputs``
# checked against the core's names at run time; this stub spells every one so that type checkers and editors
# know them. tests/python/test_stubs.py checks these parameter lists (names, order, which are required)
# against the core's DERIVATIVE_NAMES and DIMENSIONAL_NAMES, and the Status members against its status names.

import enum
from typing import Any, Final

import numpy as np
import numpy.typing as npt

from ._case import Analysis as Analysis
from ._case import Case as Case
from ._case import DampingSplit as DampingSplit
from ._case import ExactSolution as ExactSolution
from ._case import Mode as Mode
from ._case import Ratios as Ratios
from ._convert import STANDARD_GRAVITY as STANDARD_GRAVITY
from ._response import Response as Response
from ._convert import GridTooLarge as GridTooLarge
from ._handling import levels as levels
from ._sweep import Axis as Axis
from ._sweep import SweepResult as SweepResult
from ._sweep import sweep as sweep
from ._sweep import sweep_parameters as sweep_parameters

__version__: Final[str]
METHODS: tuple[str, ...]
EQUATIONS: dict[str, str]
DERIVATIVE_KEYS: tuple[str, ...]
SENSITIVITY_NAMES: tuple[str, ...]
SENSITIVITY_METHODS: tuple[str, ...]

_In = npt.ArrayLike
_Out = tuple[npt.NDArray[np.complex128], npt.NDArray[np.complex128]] | tuple[
    npt.NDArray[np.complex128], npt.NDArray[np.complex128], npt.NDArray[np.uint8]
]

class Status(enum.IntEnum):
    OSCILLATORY = 0
    REAL = 1
    NOT_APPLICABLE = 2
    INVALID_INPUT = 3
    SOLVER_FAILED = 4

def eigenvalues(
    method: str,
    *,
    rx: _In,
    rz: _In,
    rm: _In,
    rg: _In,
    rx_alpha: _In,
    rz_alpha: _In,
    rm_alpha: _In,
    rm_q: _In,
    cd_over_cl: _In | None = None,
    airspeed: _In | None = None,
    chord: _In | None = None,
    rx_u: _In | None = None,
    rz_u: _In | None = None,
    rm_u: _In | None = None,
    rx_q: _In | None = None,
    rz_q: _In | None = None,
    rz_alpha_dot: _In | None = None,
    rm_alpha_dot: _In | None = None,
    climb_angle: _In | None = None,
    per_second: bool = False,
    return_status: bool = False,
    threads: int | None = None,
) -> Any: ...
def exact(
    *,
    rx: _In,
    rz: _In,
    rm: _In,
    rg: _In,
    rx_alpha: _In,
    rz_alpha: _In,
    rm_alpha: _In,
    rm_q: _In,
    airspeed: _In | None = None,
    chord: _In | None = None,
    rx_u: _In | None = None,
    rz_u: _In | None = None,
    rm_u: _In | None = None,
    rx_q: _In | None = None,
    rz_q: _In | None = None,
    rz_alpha_dot: _In | None = None,
    rm_alpha_dot: _In | None = None,
    climb_angle: _In | None = None,
    mode: str = "phugoid",
    per_second: bool = False,
    return_status: bool = False,
    threads: int | None = None,
    out: _Out | None = None,
) -> Any: ...
def sensitivities(
    method: str = "exact",
    *,
    rx: _In,
    rz: _In,
    rm: _In,
    rg: _In,
    rx_alpha: _In,
    rz_alpha: _In,
    rm_alpha: _In,
    rm_q: _In,
    cd_over_cl: _In | None = None,
    airspeed: _In | None = None,
    chord: _In | None = None,
    rx_u: _In | None = None,
    rz_u: _In | None = None,
    rm_u: _In | None = None,
    rx_q: _In | None = None,
    rz_q: _In | None = None,
    rz_alpha_dot: _In | None = None,
    rm_alpha_dot: _In | None = None,
    climb_angle: _In | None = None,
    mode: str = "phugoid",
    per_second: bool = False,
    return_status: bool = False,
    threads: int | None = None,
) -> npt.NDArray[np.complex128] | tuple[npt.NDArray[np.complex128], Any]: ...
def eigenvalues_dimensional(
    method: str,
    *,
    wing_area: _In,
    chord: _In,
    iyy: _In,
    airspeed: _In,
    cl_alpha: _In,
    cm_alpha: _In,
    cm_q: _In,
    mass: _In | None = None,
    weight: _In | None = None,
    density: _In | None = None,
    altitude: _In | None = None,
    gravity: _In = ...,
    climb_angle: _In | None = None,
    cl: _In | None = None,
    cd: _In | None = None,
    cd_alpha: _In | None = None,
    cd0: _In | None = None,
    oswald: _In | None = None,
    aspect_ratio: _In | None = None,
    cl_q: _In | None = None,
    cd_q: _In | None = None,
    cl_alpha_dot: _In | None = None,
    cm_alpha_dot: _In | None = None,
    cl_u: _In | None = None,
    cd_u: _In | None = None,
    cm_u: _In | None = None,
    thrust: _In | None = None,
    dthrust_dv: _In | None = None,
    thrust_angle: _In | None = None,
    thrust_x_offset: _In | None = None,
    thrust_z_offset: _In | None = None,
    per_second: bool = False,
    return_status: bool = False,
    threads: int | None = None,
) -> Any: ...
def exact_dimensional(
    *,
    wing_area: _In,
    chord: _In,
    iyy: _In,
    airspeed: _In,
    cl_alpha: _In,
    cm_alpha: _In,
    cm_q: _In,
    mass: _In | None = None,
    weight: _In | None = None,
    density: _In | None = None,
    altitude: _In | None = None,
    gravity: _In = ...,
    climb_angle: _In | None = None,
    cl: _In | None = None,
    cd: _In | None = None,
    cd_alpha: _In | None = None,
    cd0: _In | None = None,
    oswald: _In | None = None,
    aspect_ratio: _In | None = None,
    cl_q: _In | None = None,
    cd_q: _In | None = None,
    cl_alpha_dot: _In | None = None,
    cm_alpha_dot: _In | None = None,
    cl_u: _In | None = None,
    cd_u: _In | None = None,
    cm_u: _In | None = None,
    thrust: _In | None = None,
    dthrust_dv: _In | None = None,
    thrust_angle: _In | None = None,
    thrust_x_offset: _In | None = None,
    thrust_z_offset: _In | None = None,
    mode: str = "phugoid",
    per_second: bool = False,
    return_status: bool = False,
    threads: int | None = None,
) -> Any: ...
def derivatives(
    *,
    wing_area: _In,
    chord: _In,
    iyy: _In,
    airspeed: _In,
    cl_alpha: _In,
    cm_alpha: _In,
    cm_q: _In,
    mass: _In | None = None,
    weight: _In | None = None,
    density: _In | None = None,
    altitude: _In | None = None,
    gravity: _In = ...,
    climb_angle: _In | None = None,
    cl: _In | None = None,
    cd: _In | None = None,
    cd_alpha: _In | None = None,
    cd0: _In | None = None,
    oswald: _In | None = None,
    aspect_ratio: _In | None = None,
    cl_q: _In | None = None,
    cd_q: _In | None = None,
    cl_alpha_dot: _In | None = None,
    cm_alpha_dot: _In | None = None,
    cl_u: _In | None = None,
    cd_u: _In | None = None,
    cm_u: _In | None = None,
    thrust: _In | None = None,
    dthrust_dv: _In | None = None,
    thrust_angle: _In | None = None,
    thrust_x_offset: _In | None = None,
    thrust_z_offset: _In | None = None,
    threads: int | None = None,
) -> dict[str, Any]: ...
def buffer_pool(limit: int | None = None) -> tuple[int, int]: ...
def aircraft() -> list[dict[str, str]]: ...
def plot(
    data: Any,
    x: Any = None,
    *,
    methods: Any = None,
    xlabel: str | None = None,
    title: str | None = None,
    path: Any = None,
) -> Any: ...
