"""One airplane: :class:`Case` (keyword arguments in SI units, or a CLI case file) and its :class:`Analysis`.

Everything numeric comes from the Rust core through ``_phugoid.model`` and ``_phugoid.analyze`` (the core's
report, the object of ``phugoid analyze --format json``), and case files are read by the core's reader
(``_phugoid.read_case``, the CLI's); the classes here hold the results and print them.
"""

from __future__ import annotations

import copy
import dataclasses
import functools
import os
from dataclasses import dataclass, field
from typing import Any, Mapping

import numpy as np

from . import _phugoid
from ._convert import REQUIRED, _suggest, as_float_array
from ._response import Response

#: Keyword arguments of the derivative form: the eight derivatives of Eq. (1), C_D/C_L, and the reference
#: scales V0 (m/s) and cbar (m) of Eq. (3).
DERIVATIVE_ARGS: tuple[str, ...] = (
    *_phugoid.DERIVATIVE_NAMES,
    "cd_over_cl",
    "airspeed",
    "chord",
    *_phugoid.EXTRA_NAMES,
)
#: Keyword arguments of the dimensional form (SI).
DIMENSIONAL_ARGS: tuple[str, ...] = tuple(_phugoid.DIMENSIONAL_NAMES)
#: Keyword arguments of the dimensional stability derivatives (``[dimensional_derivatives]``, SI).
DIMENSIONAL_DERIVATIVE_ARGS: tuple[str, ...] = tuple(_phugoid.DIMENSIONAL_DERIVATIVE_NAMES)
#: Keyword arguments of ``[control]`` (per rad of elevator), read by :meth:`Case.response`.
CONTROL_ARGS: tuple[str, ...] = tuple(_phugoid.CONTROL_NAMES)

def _complex(z: Any) -> complex:
    """``[re, im]`` of the report as a complex number."""
    return complex(z[0], z[1])


@dataclass(frozen=True)
class Mode:
    """A mode of Eq. (1) by one method: its roots, what they mean, and the same in seconds.

    Dimensionless values are per unit ``tau = 2 V0 t / cbar`` (Eq. 3); the ``*_s`` and ``*_per_s`` fields are
    in seconds and 1/s and are ``None`` when the reference scales (V0, cbar) are unknown. Damping ratio
    ``-(l1 + l2) / (2 sqrt(l1 l2))`` carries its sign (negative when divergent).
    """

    #: Method name (see :data:`phugoid.METHODS`), or ``"exact"`` / ``"exact short period"``.
    method: str
    #: The governing root: the upper-half-plane one of a complex pair, the larger real root otherwise.
    eigenvalue: complex
    #: Both roots.
    roots: tuple[complex, complex]
    #: Eigenvector of ``eigenvalue`` (v, alpha, q, xi, zeta, theta), unit 2-norm, Delta zeta real > 0; None
    #: where the method gives none.
    eigenvector: np.ndarray | None
    #: A complex pair?
    oscillatory: bool
    #: Growing (``Re > 0``)?
    divergent: bool
    #: Undamped natural frequency per unit tau, ``sqrt(|l1 l2|)``.
    undamped_frequency: float
    #: Damped frequency per unit tau (``Im``; 0 when not oscillatory).
    damped_frequency: float
    #: Damping ratio with its sign; None for real roots of opposite signs.
    damping_ratio: float | None
    #: ``ln 2 / |Re|`` in tau, when convergent.
    time_to_half: float | None
    #: ``ln 2 / Re`` in tau, when divergent.
    time_to_double: float | None
    #: The eigenvalue in 1/s.
    eigenvalue_per_s: complex | None = None
    #: Period ``2 pi / omega_d`` in s.
    period_s: float | None = None
    #: Damped frequency in rad/s.
    damped_frequency_per_s: float | None = None
    #: Undamped natural frequency in rad/s.
    undamped_frequency_per_s: float | None = None
    #: Time to half amplitude in s.
    time_to_half_s: float | None = None
    #: Time to double amplitude in s.
    time_to_double_s: float | None = None

    _raw: dict[str, Any] = field(default_factory=dict, compare=False, repr=False)

    @classmethod
    def _from(cls, method: str, d: Mapping[str, Any]) -> "Mode":
        vec = d.get("eigenvector")
        ev_s = d.get("eigenvalue_per_s")
        return cls(
            method=method,
            eigenvalue=_complex(d["eigenvalue"]),
            roots=tuple(_complex(z) for z in d["roots"]),  # type: ignore[arg-type]
            eigenvector=None if vec is None else np.array([_complex(z) for z in vec], dtype=np.complex128),
            oscillatory=bool(d["oscillatory"]),
            divergent=bool(d["divergent"]),
            undamped_frequency=d["undamped_frequency"],
            damped_frequency=d["damped_frequency"],
            damping_ratio=d.get("damping_ratio"),
            time_to_half=d.get("time_to_half"),
            time_to_double=d.get("time_to_double"),
            eigenvalue_per_s=None if ev_s is None else _complex(ev_s),
            period_s=d.get("period_s"),
            damped_frequency_per_s=d.get("damped_frequency_per_s"),
            undamped_frequency_per_s=d.get("undamped_frequency_per_s"),
            time_to_half_s=d.get("time_to_half_s"),
            time_to_double_s=d.get("time_to_double_s"),
            _raw=dict(d),
        )

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: a mode of the core's report, as in ``phugoid analyze --format json``: complex numbers
        as ``[re, im]``, the eigenvector as six ``[re, im]`` (or None)."""
        return copy.deepcopy(self._raw)

    def __repr__(self) -> str:
        kind = "oscillatory" if self.oscillatory else "not oscillatory"
        if self.divergent:
            kind += ", divergent"
        parts = [f"{self.method}: lambda = {_fmt_complex(self.eigenvalue)} per tau ({kind})"]
        if self.period_s is not None:
            parts.append(f"period {self.period_s:.2f} s")
        if self.damping_ratio is not None:
            parts.append(f"damping ratio {self.damping_ratio:.4f}")
        if self.time_to_half_s is not None:
            parts.append(f"half amplitude in {self.time_to_half_s:.1f} s")
        if self.time_to_double_s is not None:
            parts.append(f"double amplitude in {self.time_to_double_s:.1f} s")
        return f"Mode({', '.join(parts)})"


def _fmt_complex(z: complex, digits: int = 6) -> str:
    sign = "+" if z.imag >= 0 else "-"
    return f"{z.real:.{digits}f}{sign}{abs(z.imag):.{digits}f}i"


@dataclass(frozen=True)
class Ratios:
    """The phugoid ratios of Eqs. (35)-(37), dimensionless."""

    #: Stability ratio ``R_s = R_M,alpha / (R_M,alpha - R_z,alpha R_M,q)``, Eq. (35); -> 1 as C_M,alpha -> -inf.
    stability: float
    #: Pitch-damping ratio ``R_d = R_x,alpha R_M,q / (R_M,alpha - R_z,alpha R_M,q)``, Eq. (36).
    pitch_damping: float
    #: Phase-divergence ratio ``R_p = R_g R_s (R_z,alpha + R_M,q) / (R_M,alpha - R_z,alpha R_M,q)``, Eq. (37).
    phase_divergence: float

    def to_dict(self) -> dict[str, float]:
        """``{stability, pitch_damping, phase_divergence}``."""
        return {
            "stability": self.stability,
            "pitch_damping": self.pitch_damping,
            "phase_divergence": self.phase_divergence,
        }


@dataclass(frozen=True)
class DampingSplit:
    """Phugoid damping ``-Re(lambda)`` split by origin: drag (Eq. 40), pitch (Eq. 42) and phase (Eq. 47).

    Per unit tau in :attr:`Analysis.damping`, in 1/s in :attr:`Analysis.damping_per_s`. Positive damps.
    """

    #: Drag damping (Eq. 40: ``(g/V0) C_D/C_L`` in 1/s for level flight).
    drag: float
    #: Pitch damping (Eq. 42: ``(g/V0) R_d``).
    pitch: float
    #: Phase damping (Eq. 47: ``-(g/V0) R_p``), negative drives the phugoid divergent.
    phase: float
    #: The sum.
    total: float

    def to_dict(self) -> dict[str, float]:
        """``{drag, pitch, phase, total}``."""
        return {"drag": self.drag, "pitch": self.pitch, "phase": self.phase, "total": self.total}


@dataclass(frozen=True)
class ExactSolution:
    """The exact solution of Eq. (1): all six eigenvalues (two rigid-body zeros, the phugoid pair, the
    short-period pair; per unit tau), and the two modes."""

    #: ``[rigid, rigid, phugoid, phugoid, short period, short period]``, per unit tau.
    eigenvalues: np.ndarray
    #: The phugoid (the pair with the lower undamped natural frequency).
    phugoid: Mode
    #: The short period.
    short_period: Mode


@dataclass(frozen=True, repr=False)
class Analysis:
    """Everything about one airplane's phugoid (the result of :meth:`Case.analyze`).

    Attributes hold the exact solution of Eq. (1), every approximation that applies (by method name), why the
    others do not, the ratios of Eqs. (35)-(37), the natural frequency of Eqs. (33)/(39) and the damping split
    (Eq. 38 form when C_D/C_L is known, Eq. 34 form otherwise).
    """

    #: The eight derivatives of Eq. (1) (Eq. 4 for a dimensional case).
    derivatives: dict[str, float]
    #: C_D/C_L, or None.
    cd_over_cl: float | None
    #: ``{"airspeed": V0 m/s, "chord": cbar m}``, or None.
    scales: dict[str, float] | None
    #: The exact solution.
    exact: ExactSolution
    #: The approximations that apply, by method name (see :data:`phugoid.METHODS`).
    approximations: dict[str, Mode]
    #: Why the other methods do not apply, by method name.
    not_applicable: dict[str, str]
    #: Eqs. (35)-(37) (a full-model case: ``phillips_full``'s Eqs. 35'-37'), or None where
    #: ``R_M,alpha - R_z,alpha R_M,q = 0``.
    ratios: Ratios | None
    #: Eq. (33): dimensionless undamped natural frequency ``sqrt(R_g R_za)`` (a full-model case:
    #: ``phillips_full``'s Eq. 33'), or None; ``to_dict()["natural_frequency_equations"]`` names it.
    natural_frequency: float | None
    #: Eq. (39): ``sqrt(2) (g / V0) sqrt(R_s)`` in rad/s (a full-model case: Eq. 33' times ``2 V0 / cbar``),
    #: or None.
    natural_frequency_per_s: float | None
    #: Damping split per unit tau, or None.
    damping: DampingSplit | None
    #: Damping split in 1/s (Eqs. 40, 42, 47), or None without scales.
    damping_per_s: DampingSplit | None
    #: ``"Eq. (38)"`` or ``"Eq. (34)"``: which form the damping split uses (a full-model case: ``"Eq. (34)"``,
    #: with ``phillips_full``'s ratios).
    damping_form: str
    _raw: dict[str, Any] = field(default_factory=dict, compare=False)
    #: Makes the HTML report of the analysed case (``_phugoid.report_html`` with its arguments bound).
    _report: Any = field(default=None, compare=False)

    def to_html(self, path: str | os.PathLike[str] | None = None) -> str:
        """The report of ``phugoid report`` as one self-contained HTML page (inline CSS and SVG, no script,
        no request): the case and its source, derivatives, the exact modes and every approximation with its
        error, the handling-qualities charts, the s-plane, the mode shapes, the time responses of both
        modes, the sensitivity ranking and the paper's three sweeps for this airplane. Written to ``path``
        when one is given; the text is returned either way."""
        if self._report is None:
            raise ValueError("this Analysis was not made by Case.analyze: it has no case to report on")
        html: str = self._report(document=True)
        if path is not None:
            with open(path, "w", encoding="utf-8") as f:
                f.write(html)
        return html

    def _repr_html_(self) -> str | None:
        """What a Jupyter notebook shows: the tables and charts of :meth:`to_html`, as one ``<div>``."""
        if self._report is None:
            return None
        html: str = self._report(document=False)
        return html

    @classmethod
    def _from(cls, d: Mapping[str, Any]) -> "Analysis":
        """From the core's report (``_phugoid.analyze``)."""
        modes = d["modes"]
        approx = {k: Mode._from(k, v) for k, v in modes.items() if k != "exact"}

        def split(x: Any) -> DampingSplit | None:
            return DampingSplit(**x) if isinstance(x, dict) else None

        s = d["scales"]
        return cls(
            derivatives=dict(d["derivatives"]),
            cd_over_cl=d["cd_over_cl"],
            scales=None if s is None else {"airspeed": s["airspeed_m_s"], "chord": s["chord_m"]},
            exact=ExactSolution(
                eigenvalues=np.array([_complex(z) for z in d["eigenvalues"]], dtype=np.complex128),
                phugoid=Mode._from("exact", modes["exact"]),
                short_period=Mode._from("exact short period", d["short_period"]),
            ),
            approximations=approx,
            not_applicable=dict(d["not_applicable"]),
            ratios=Ratios(**d["ratios"]) if isinstance(d["ratios"], dict) else None,
            natural_frequency=d["natural_frequency"],
            natural_frequency_per_s=d["natural_frequency_per_s"],
            damping=split(d["damping_per_tau"]),
            damping_per_s=split(d.get("damping_per_s")),
            damping_form=d["damping_form"],
            _raw=dict(d),
        )

    def phugoid(self, method: str = "exact") -> Mode | None:
        """The phugoid by ``method`` (``"exact"`` included), or None where the method does not apply."""
        if method == "exact":
            return self.exact.phugoid
        if method not in _phugoid.METHODS:
            raise ValueError(
                f"method = {method!r}: expected one of {', '.join(_phugoid.METHODS)}"
                + _suggest(method, _phugoid.METHODS)
            )
        return self.approximations.get(method)

    @property
    def modes(self) -> dict[str, Mode]:
        """The phugoid of every method that applies, exact first, in the order of :data:`phugoid.METHODS`."""
        out = {"exact": self.exact.phugoid}
        out.update({m: self.approximations[m] for m in _phugoid.METHODS if m in self.approximations})
        return out

    @property
    def handling_qualities(self) -> dict[str, Any] | None:
        """The MIL-F-8785C levels of the exact phugoid and short period: the report's ``handling_qualities``,
        ``{"phugoid": {"level", "damping_ratio", "time_to_double_s", "clause", "rule", "reason", ...},
        "short_period": {"A": {"level", "damping": {...}, "cap": {...}}, "B": ..., "C": ...}, "category",
        "class", "n_alpha", ...}`` (levels 1-4, 4 worse than Level 3; only the chosen category when one is
        given; ``cap`` absent without n/alpha, i.e. for a derivative case). None without the reference
        scales (the criteria are in seconds)."""
        hq = self._raw.get("handling_qualities")
        return None if hq is None else copy.deepcopy(hq)

    @property
    def sensitivities(self) -> dict[str, Any] | None:
        """The exact derivatives of the phugoid and short period with respect to every input of the case,
        each with every other input held: the report's ``sensitivities``, ``{"phugoid": {"<case key>":
        {"value", "eigenvalue" (d lambda/dp per tau, ``[re, im]``), "eigenvalue_per_s", "damping_ratio"
        (d zeta/dp), "damping_ratio_elasticity" ((p/zeta) d zeta/dp), "undamped_frequency_per_s",
        "period_s", "time_to_half_s" or "time_to_double_s"}}, "short_period": {...}}``, keyed by the case
        file's names (``cm_alpha``, ``mass``, ...; ``rx``, ... for a derivative case). Near a double root an
        entry is ``{"unbounded": True, "double_root_distance": ...}``."""
        s = self._raw.get("sensitivities")
        return None if s is None else copy.deepcopy(s)

    def to_dict(self) -> dict[str, Any]:
        """The core's report, JSON-ready: the object ``phugoid analyze --format json`` prints for the same
        case, key for key and bit for bit (``case`` is the file name for :meth:`Case.from_toml`, None for
        keyword arguments). ``derivatives``, ``cd_over_cl``, ``scales`` (``airspeed_m_s``, ``chord_m``),
        ``ratios``, ``damping_per_s`` (when the scales are known), ``damping_per_tau``, ``modes`` keyed by
        method (a method that does not apply is absent; ``not_applicable`` says why), ``short_period``,
        ``natural_frequency`` (Eq. 33), ``natural_frequency_per_s`` (Eq. 39), ``natural_frequency_equations``
        and ``ratios_equations`` (which equations those are: a full-model case's are ``phillips_full``'s),
        ``damping_form``, ``eigenvalues`` (all six, ``[re, im]``)."""
        return copy.deepcopy(self._raw)

    def __repr__(self) -> str:
        d = self.derivatives
        lines = ["Analysis("]
        lines.append(
            "  derivatives: "
            + ", ".join(f"{k}={v:.6g}" for k, v in d.items())
            + (f", cd_over_cl={self.cd_over_cl:.6g}" if self.cd_over_cl is not None else "")
        )
        if self.scales is not None:
            lines.append(
                f"  scales: V0 = {self.scales['airspeed']:.4g} m/s, cbar = {self.scales['chord']:.4g} m"
            )
        exact = self.exact.phugoid.eigenvalue
        head = f"  {'phugoid':<20} {'eigenvalue (per tau)':>26} {'error':>9}"
        if self.scales is not None:
            head += f" {'period s':>9} {'damp. ratio':>11}"
        lines.append(head)
        for name, m in self.modes.items():
            # Distance to the exact root relative to its magnitude, for reading the table only.
            err = "" if name == "exact" else f"{abs(m.eigenvalue - exact) / abs(exact):9.2%}"
            kind = "" if m.oscillatory else "  (not oscillatory)"
            row = f"  {name:<20} {_fmt_complex(m.eigenvalue):>26} {err:>9}"
            if self.scales is not None:
                period = "" if m.period_s is None else f"{m.period_s:9.2f}"
                zeta = "" if m.damping_ratio is None else f"{m.damping_ratio:11.4f}"
                row += f" {period:>9} {zeta:>11}"
            lines.append(row + kind)
        for name, why in self.not_applicable.items():
            lines.append(f"  {name:<20} not applicable: {why}")
        sp = self.exact.short_period
        lines.append(f"  short period (exact): {_fmt_complex(sp.eigenvalue)} per tau")
        if self.ratios is not None:
            r = self.ratios
            lines.append(
                f"  ratios: R_s = {r.stability:.6g} (Eq. 35), R_d = {r.pitch_damping:.6g} (Eq. 36), "
                f"R_p = {r.phase_divergence:.6g} (Eq. 37)"
            )
        split = self.damping_per_s or self.damping
        if split is not None:
            unit = "1/s" if self.damping_per_s is not None else "per tau"
            lines.append(
                f"  damping ({unit}, {self.damping_form}): drag {split.drag:.5g}, pitch {split.pitch:.5g}, "
                f"phase {split.phase:.5g}, total {split.total:.5g}"
            )
        lines.append(")")
        return "\n".join(lines)


def _scalar(name: str, value: Any) -> float:
    arr = as_float_array(name, value)
    if arr.ndim != 0 and arr.size != 1:
        raise ValueError(
            f"{name}: expected one number, got an array of shape {arr.shape} "
            "(Case is one airplane; the array functions phugoid.eigenvalues(...) take arrays)"
        )
    return float(arr.reshape(()))


class Case:
    """One airplane at one flight condition, from keyword arguments in SI units.

    Either the eight dimensionless derivatives of Eq. (1)::

        Case(rx=-0.00071, rz=-0.00556, rm=0.0, rg=0.00278, rx_alpha=0.00030, rz_alpha=-0.03151,
             rm_alpha=-0.00220, rm_q=-0.03212, cd_over_cl=0.050 / 0.393,   # optional, Eqs. 11 and 38
             airspeed=54.864, chord=1.709)                                # optional, for results in s

    or dimensional data, reduced by Eq. (4)::

        Case(mass=1270.0, wing_area=17.19, chord=1.709, iyy=4067.6,        # kg, m^2, m, kg m^2
             airspeed=54.864, density=1.2251,                             # m/s, kg/m^3 (or altitude=m)
             cl=0.393, cd=0.050, cl_alpha=4.40, cd_alpha=0.35,            # (or cd0, oswald, aspect_ratio)
             cm_alpha=-0.68, cm_q=-9.95, gravity=9.80665)                 # per rad; thrust=... optional

    Alternatives: ``weight`` (N) for ``mass``; ``altitude`` (m, ISA) for ``density``; a drag polar ``cd0``,
    ``oswald``, ``aspect_ratio`` for ``cd``, ``cd_alpha`` (C_L from trim unless ``cl`` is given); thrust
    ``thrust`` (N), ``dthrust_dv`` (N s/m), ``thrust_angle`` (rad), ``thrust_x_offset``, ``thrust_z_offset`` (m).

    The inputs are validated at once (``ValueError`` naming the argument and value).
    """

    def __init__(self, **kwargs: Any) -> None:
        allowed = set(DERIVATIVE_ARGS) | set(DIMENSIONAL_ARGS) | set(DIMENSIONAL_DERIVATIVE_ARGS) | set(CONTROL_ARGS)
        for k in kwargs:
            if k not in allowed:
                raise ValueError(
                    f"unknown argument {k!r}{_suggest(k, allowed)}: expected the derivatives "
                    f"({', '.join(DERIVATIVE_ARGS)}), dimensional inputs ({', '.join(DIMENSIONAL_ARGS)}), "
                    f"dimensional stability derivatives ({', '.join(DIMENSIONAL_DERIVATIVE_ARGS)}) "
                    f"or control derivatives ({', '.join(CONTROL_ARGS)})"
                )
        form = "derivatives" if any(k in _phugoid.DERIVATIVE_NAMES for k in kwargs) else "dimensional"
        for k, v in kwargs.items():
            if v is None and k in REQUIRED and not (form == "derivatives" and k in ("airspeed", "chord")):
                raise ValueError(f"{k} = None: expected a number")
        self._inputs: dict[str, float] = {
            k: _scalar(k, v) for k, v in kwargs.items() if v is not None
        }
        self._source: str | None = None
        # The case file's [condition] category and [aircraft] class, for the handling-qualities levels.
        self._criteria: tuple[str | None, str | None] = (None, None)
        self._provenance: dict[str, Any] | None = None
        # What the core's loader read the case from (its report names them and their provenance).
        self._load_args: tuple[Any, ...] | None = None
        self._model = self._call(_phugoid.model)

    def _call(self, fn: Any) -> Any:
        return fn({k: np.asarray(v, dtype=np.float64) for k, v in self._inputs.items()})

    @classmethod
    def from_toml(cls, path: str | os.PathLike[str]) -> "Case":
        """A case from a TOML case file of the CLI (``phugoid analyze CASE.toml``): SI units unless its
        ``[units]`` table says otherwise (``system = "us"``, ``angles = "deg"``). An ``[import]`` table
        (``avl_st``, ``avl_mass``: paths relative to the case file) is read as the CLI reads it, by the core's
        loader: the file's keys over the imported ones, :attr:`provenance` saying where each came from.

        Either ``[derivatives]`` (``rx, rz, rm, rg, rx_alpha, rz_alpha, rm_alpha, rm_q``, optional
        ``cd_over_cl``, and optional ``airspeed`` (m/s) and ``chord`` (m) for results in seconds), or ``[aircraft]`` (``mass`` or ``weight``, ``wing_area``, ``chord``, ``iyy``),
        ``[condition]`` (``airspeed``, ``density`` or ``altitude``, optional ``gravity``), ``[aero]`` (``cl, cd,
        cl_alpha, cd_alpha, cm_alpha, cm_q``, or ``cd0, oswald, aspect_ratio`` for a drag polar) and optional
        ``[thrust]`` (``thrust``, and ``dthrust_dv, angle, x_offset, z_offset`` defaulting to 0). The file is
        read by the CLI's reader: unknown tables or keys, values that are not numbers, TOML syntax errors
        (``file:line:column``), missing or conflicting keys and values out of their domain are ``ValueError``
        with the CLI's message.
        """
        name = os.fspath(path)
        # A missing or unreadable file is Python's own error (FileNotFoundError, ...), as for open().
        with open(name, "rb"):
            pass
        load = (name, None, None, [], None)
        return cls._load(_phugoid.load_case(*load), load)

    @classmethod
    def from_avl(
        cls,
        st_path: str | os.PathLike[str],
        mass: str | os.PathLike[str] | None = None,
        **overrides: float,
    ) -> "Case":
        """A case from an AVL run, as ``phugoid analyze --avl ST --mass MASS --set key=value``: AVL's
        stability-derivative report (the file ``ST`` writes in ``OPER``) and, optionally, its ``.mass``
        file (mass, Iyy by the parallel-axis theorem, and its ``rho`` and ``g`` as defaults), read and
        converted to SI by the core. ``overrides`` give or replace case keys by their Python names
        (``airspeed=20.0``, ``cd=0.03``, ``thrust_angle=0.02``), in SI, over the imported values; AVL's ST report is dimensionless, so ``airspeed`` must be given. :attr:`provenance` says what
        came from AVL and how, what AVL did not give, and the import's notes; :meth:`analyze` reports it
        (``to_dict()["provenance"]``, as the CLI's JSON). A malformed file is a ``ValueError`` naming file,
        line, label and what was expected."""
        pairs = [(k, float(_scalar(k, v))) for k, v in overrides.items()]
        load = (None, os.fspath(st_path), None if mass is None else os.fspath(mass), pairs, None)
        return cls._load(_phugoid.load_case(*load), load)

    @classmethod
    def from_aerosandbox(
        cls,
        airplane: Any,
        op_point: Any,
        mass_props: Any,
        aero: Mapping[str, Any] | None = None,
        **overrides: float | None,
    ) -> "Case":
        """A dimensional case from an AeroSandbox model (``pip install "phugoid[aerosandbox]"``): ``wing_area``
        and ``chord`` from the ``asb.Airplane``'s ``s_ref``, ``c_ref``; ``airspeed`` and ``density`` from the
        ``asb.OperatingPoint``'s velocity and ``atmosphere.density()`` (the density AeroSandbox used, not its
        altitude: its default atmosphere is a smooth fit, not the ISA the core would apply to an altitude);
        ``mass`` and ``iyy`` (about the CG) from ``asb.MassProperties``; ``cl, cd, cl_alpha, cd_alpha,
        cm_alpha, cm_q, cl_q, cd_q`` from ``aero``'s ``CL, CD, CLa, CDa, Cma, Cmq, CLq, CDq`` (AeroSandbox's
        slopes are per radian and its rate derivatives per ``q c_ref / 2V``, as the case's), computed by
        ``asb.AeroBuildup(airplane, op_point, xyz_ref=mass_props.xyz_cg).run_with_stability_derivatives()``
        when ``aero`` is None. ``overrides`` give or replace keys by their Python names in SI
        (``cm_alpha_dot=-5.0``); ``None`` removes an imported key (``density=None, altitude=1000.0``).
        :attr:`provenance` says where each key came from, what AeroSandbox does not give (alpha-dot and speed
        derivatives, thrust) and notes (the operating point's alpha and Cm, lift / weight). The operating
        point must be one steady symmetric point (beta, p, q, r zero) with a velocity > 0 and an
        atmosphere; else, and for the case's own rules, ``ValueError``."""
        from ._aerosandbox import from_aerosandbox

        return from_aerosandbox(cls, airplane, op_point, mass_props, aero, overrides)

    @classmethod
    def _load(cls, loaded: Mapping[str, Any], load: tuple[Any, ...]) -> "Case":
        """A case the core's ``case_file::load`` read and merged (``_phugoid.load_case`` of ``load``)."""
        case = cls(**loaded["inputs"])
        case._load_args = load
        case._source = loaded["case"]
        case._provenance = loaded["provenance"]
        case._criteria = tuple(loaded["criteria"])
        return case

    @classmethod
    def from_toml_str(cls, text: str, source: str = "<string>") -> "Case":
        """As :meth:`from_toml`, from the text of a case file; an ``[import]`` table, whose paths are
        relative to a file, is a ``ValueError`` here."""
        return cls._read(text.encode(), source)

    @classmethod
    def _read(cls, data: bytes, source: str) -> "Case":
        """A case from a case file's bytes, read and checked by the core's reader (the CLI's)."""
        case = cls(**_phugoid.read_case(data, source))
        case._source = source
        case._criteria = _phugoid.case_criteria(data, source)
        return case

    @classmethod
    def paper(cls) -> "Case":
        """The paper's Results example: its printed derivatives, C_D/C_L = 0.050/0.393, V0 = 54.864 m/s and
        cbar = 1.709 m."""
        return cls(**_phugoid.example("paper"))

    @classmethod
    def mechanics_of_flight(cls) -> "Case":
        """The dimensional airplane behind the paper's Results (Phillips, *Mechanics of Flight*: W = 2800 lbf,
        S = 185 ft^2, b = 33 ft, I_yy = 3000 slug ft^2, sea level, 180 ft/s, C_L = 0.393), in SI units."""
        return cls(**_phugoid.example("mechanics_of_flight"))

    @classmethod
    def aircraft(cls, name: str, **overrides: float) -> "Case":
        """A published airplane of the library (:func:`phugoid.aircraft` lists the names), as
        ``phugoid analyze --aircraft NAME --set key=value``: its case file read by the core as
        :meth:`from_toml` reads a file, ``overrides`` (Python names, in the case file's units) over its
        keys. An unknown name is a ``ValueError`` naming the closest."""
        pairs = [(k, float(_scalar(k, v))) for k, v in overrides.items()]
        load = (None, None, None, pairs, name)
        return cls._load(_phugoid.load_case(*load), load)

    @property
    def form(self) -> str:
        """``"derivatives"`` or ``"dimensional"``."""
        return "derivatives" if "rx" in self._inputs else "dimensional"

    @property
    def inputs(self) -> dict[str, float]:
        """The keyword arguments this case was built from (SI)."""
        return dict(self._inputs)

    @property
    def derivatives(self) -> dict[str, float]:
        """The eight derivatives of Eq. (1), by Eq. (4) for a dimensional case."""
        return dict(self._model["derivatives"])

    @property
    def cd_over_cl(self) -> float | None:
        """C_D/C_L (dimensionless), or None when not known."""
        return self._model["cd_over_cl"]

    @property
    def scales(self) -> dict[str, float] | None:
        """The reference scales of Eq. (3), ``{"airspeed": V0 m/s, "chord": cbar m}``, or None."""
        s = self._model["scales"]
        return None if s is None else dict(s)

    def analyze(self, category: str | None = None, aircraft_class: str | None = None) -> Analysis:
        """The exact phugoid and short period of Eq. (1), every approximation, the ratios of Eqs. (35)-(37)
        and the damping split (Eqs. 40-47); see :class:`Analysis`.

        ``category`` (``"A"``, ``"B"``, ``"C"``) and ``aircraft_class`` (``"I"``, ``"II"``, ``"II-C"``,
        ``"II-L"``, ``"III"``, ``"IV"``) choose what :attr:`Analysis.handling_qualities` is judged for (over
        a case file's ``[condition] category`` and ``[aircraft] class``); without a category every one is
        judged. ``ValueError`` for another name."""
        file_category, file_class = self._criteria
        call = functools.partial(
            _phugoid.analyze,
            case=self._source,
            category=category if category is not None else file_category,
            aircraft_class=aircraft_class if aircraft_class is not None else file_class,
        )
        report = self._call(call)
        if self._provenance is not None:
            # The core's provenance of the case, as the CLI's JSON report carries it.
            report["provenance"] = copy.deepcopy(self._provenance)
        html = functools.partial(
            _phugoid.report_html,
            {k: np.asarray(v, dtype=np.float64) for k, v in self._inputs.items()},
            case=self._source,
            category=category if category is not None else file_category,
            aircraft_class=aircraft_class if aircraft_class is not None else file_class,
            load=self._load_args,
        )
        return dataclasses.replace(Analysis._from(report), _report=html)

    @property
    def provenance(self) -> dict[str, Any] | None:
        """Where each key came from when the case is more than a case file (:meth:`from_avl`, an
        ``[import]``): ``keys`` (``key``, ``value`` SI, ``origin``, ``source``), ``not_given`` (``key``,
        ``reason``) and ``notes``; None otherwise."""
        return copy.deepcopy(self._provenance)

    def response(
        self,
        t: Any = None,
        initial: Mapping[str, float] | None = None,
        mode: str | None = None,
        amplitude: float | None = None,
        elevator: float | None = None,
        thrust: float | None = None,
        methods: Any = None,
        duration: float | None = None,
        samples: int | None = None,
    ) -> Response:
        """The exact time response of the linear model and each approximation's phugoid in time.

        ``t``: times in s (a 1-D array, >= 0), or None for the default grid: three phugoid periods (or
        ``duration`` s), sampled finely enough for the short period (or ``samples`` uniform samples).
        ``initial``: deviations at t = 0 by name, ``airspeed`` (m/s), ``alpha``, ``theta`` (rad), ``q``
        (rad/s), ``altitude``, ``distance`` (m). ``mode``: ``"phugoid"`` or ``"short_period"``, its exact
        eigenvector scaled to ``amplitude`` (airspeed in m/s, default 1; alpha in rad, default 1 degree).
        ``elevator`` (rad) and ``thrust`` (N): steps at t = 0 (an elevator step needs the control
        derivatives ``cl_de``, ``cd_de``, ``cm_de`` per rad of a dimensional case). Without any excitation
        the airplane starts 1 m/s fast. ``methods``: approximation names (default: all). Bad values are
        ``ValueError``. See :class:`Response`.
        """
        times = None
        if t is not None:
            times = np.ascontiguousarray(as_float_array("t", t), dtype=np.float64)
            if times.ndim != 1:
                raise ValueError(f"t: expected a 1-D array of times in s, got shape {times.shape}")
        if isinstance(methods, str):
            methods = [m.strip() for m in methods.split(",")]
        columns, info = self._call(
            functools.partial(
                _phugoid.response,
                t=times,
                initial=None if initial is None else {str(k): float(v) for k, v in initial.items()},
                mode=mode,
                amplitude=None if amplitude is None else float(amplitude),
                elevator=None if elevator is None else float(elevator),
                thrust=None if thrust is None else float(thrust),
                methods=None if methods is None else list(methods),
                duration=None if duration is None else float(duration),
                samples=None if samples is None else int(samples),
            )
        )
        return Response(columns, info)

    def to_dict(self) -> dict[str, float]:
        """The inputs as a dict (``Case(**case.to_dict())`` rebuilds the case)."""
        return dict(self._inputs)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Case) and other._inputs == self._inputs

    def __hash__(self) -> int:
        return hash(tuple(sorted(self._inputs.items())))

    def __repr__(self) -> str:
        args = ", ".join(f"{k}={v!r}" for k, v in self._inputs.items())
        return f"Case({args})"

