"""The array functions' inputs are the core's names: the type stub spells each one, and must say what the
package accepts at run time; the Status members are the core's status names."""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

import numpy as np
import pytest

import phugoid
from phugoid import _phugoid
from conftest import PAPER

#: Keyword arguments that are options of a call, not inputs.
OPTIONS = {"mode", "per_second", "return_status", "threads", "out"}

DERIVATIVE_INPUTS = [*_phugoid.DERIVATIVE_NAMES, "cd_over_cl", "airspeed", "chord", *_phugoid.EXTRA_NAMES]
EXACT_INPUTS = [*_phugoid.DERIVATIVE_NAMES, "airspeed", "chord", *_phugoid.EXTRA_NAMES]

#: Each array function and the core's names of its inputs.
FUNCTIONS = {
    "eigenvalues": DERIVATIVE_INPUTS,
    "exact": EXACT_INPUTS,
    "sensitivities": DERIVATIVE_INPUTS,
    "eigenvalues_dimensional": list(_phugoid.DIMENSIONAL_NAMES),
    "exact_dimensional": list(_phugoid.DIMENSIONAL_NAMES),
    "derivatives": list(_phugoid.DIMENSIONAL_NAMES),
}


def _stub() -> ast.Module:
    # The stub installed with the package (the wheel's), not the source tree's.
    path = Path(phugoid.__file__).with_name("__init__.pyi")
    assert path.is_file(), f"{path} is not installed"
    return ast.parse(path.read_text())


def _stub_keywords(name: str) -> list[tuple[str, bool]]:
    """``(name, has a default)`` of the keyword-only parameters of stub function ``name``."""
    fns = [f for f in _stub().body if isinstance(f, ast.FunctionDef) and f.name == name]
    assert len(fns) == 1, name
    args = fns[0].args
    return [(a.arg, d is not None) for a, d in zip(args.kwonlyargs, args.kw_defaults)]


def _runtime_keywords(name: str) -> list[tuple[str, bool]]:
    sig = inspect.signature(getattr(phugoid, name))
    return [
        (p.name, p.default is not inspect.Parameter.empty)
        for p in sig.parameters.values()
        if p.kind is inspect.Parameter.KEYWORD_ONLY
    ]


@pytest.mark.parametrize("name", sorted(FUNCTIONS))
def test_stub_parameters_are_the_core_names(name: str) -> None:
    stub = _stub_keywords(name)
    inputs = [k for k, _ in stub if k not in OPTIONS]
    # The same names as the core's lists, each once.
    assert sorted(inputs) == sorted(FUNCTIONS[name]), name
    assert len(set(inputs)) == len(inputs)
    # The same parameters, order and defaults as the signature the package reports at run time.
    assert stub == _runtime_keywords(name), name


def test_stub_status_members_are_the_core_names() -> None:
    classes = [c for c in _stub().body if isinstance(c, ast.ClassDef) and c.name == "Status"]
    assert len(classes) == 1
    members = {}
    for node in classes[0].body:
        assert isinstance(node, ast.Assign) and isinstance(node.value, ast.Constant)
        members[node.targets[0].id] = node.value.value
    core = {name.upper(): code for code, name in enumerate(_phugoid.STATUS_NAMES)}
    assert members == core
    assert {s.name: s.value for s in phugoid.Status} == core
    for s in phugoid.Status:
        assert f"``{s.name}`` ({s.value})" in phugoid.Status.__doc__


def test_every_stub_input_is_accepted() -> None:
    # Every input of the derivative form at once (the scales only convert, C_D/C_L feeds Eq. 11).
    ev = phugoid.eigenvalues("classic", **PAPER, cd_over_cl=0.127, airspeed=54.864, chord=1.709, per_second=True)
    assert np.isfinite(ev)
    # Every dimensional input the stub lists, given the values of a consistent airplane.
    case = phugoid.Case.mechanics_of_flight().inputs
    extra = dict(thrust=0.0, dthrust_dv=0.0, thrust_angle=0.0, thrust_x_offset=0.0, thrust_z_offset=0.0)
    d = phugoid.derivatives(**case, **extra)
    assert set(d) == set(phugoid.DERIVATIVE_KEYS)
    assert d == phugoid.derivatives(**case)


@pytest.mark.parametrize("name", sorted(FUNCTIONS))
def test_unknown_and_missing_inputs(name: str) -> None:
    fn = getattr(phugoid, name)
    args = ("exact",) if name.startswith("eigenvalues") else ()
    given = dict(PAPER) if name in ("eigenvalues", "exact", "sensitivities") else dict(phugoid.Case.mechanics_of_flight().inputs)
    fn(*args, **given)
    wrong, right = ("rm_qq", "rm_q") if "rm_q" in given else ("cm_qq", "cm_q")
    with pytest.raises(ValueError, match=rf"unknown argument '{wrong}' \(did you mean {right}\?\)"):
        fn(*args, **given, **{wrong: 1.0})
    del given[right]
    with pytest.raises(TypeError, match=rf"{name}\(\) missing required keyword argument: '{right}'"):
        fn(*args, **given)
