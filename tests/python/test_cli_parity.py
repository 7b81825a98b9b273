"""The Python result and the CLI's ``phugoid analyze --format json`` agree on the same case file.

Uses the CLI binary when it has been built (``PHUGOID_CLI``, or ``target/release/phugoid`` /
``target/debug/phugoid`` of this checkout); skipped otherwise.
"""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest

import phugoid
from conftest import POLAR_ALTITUDE_THRUST_TOML

ROOT = Path(__file__).resolve().parents[2]


def cli() -> Path | None:
    env = os.environ.get("PHUGOID_CLI")
    if env:
        return Path(env)
    for p in (ROOT / "target" / "release" / "phugoid", ROOT / "target" / "debug" / "phugoid"):
        if p.exists():
            return p
    return None


CASES = {
    "polar_altitude_thrust.toml": POLAR_ALTITUDE_THRUST_TOML,
    "derivatives.toml": """
[derivatives]
rx = -0.00071
rz = -0.00556
rm = 0.0
rg = 0.00278
rx_alpha = 0.00030
rz_alpha = -0.03151
rm_alpha = -0.00220
rm_q = -0.03212
""",
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_python_matches_cli_json(tmp_path: Path, name: str) -> None:
    exe = cli()
    if exe is None:
        pytest.skip("the phugoid CLI is not built (cargo build --release)")
    path = tmp_path / name
    path.write_text(CASES[name])
    out = subprocess.run([str(exe), "analyze", str(path), "--format", "json"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    theirs = json.loads(out.stdout)
    ours = phugoid.Case.from_toml(path).analyze().to_dict()
    assert theirs["derivatives"] == ours["derivatives"]
    assert theirs.get("ratios") == ours["ratios"]
    assert theirs.get("damping_per_s") == ours.get("damping_per_s")
    assert set(theirs["modes"]) == set(ours["modes"])
    for method, mode in theirs["modes"].items():
        for key, value in mode.items():
            assert ours["modes"][method][key] == value, (method, key)


def test_bad_values_give_the_same_field_as_the_cli(tmp_path: Path) -> None:
    exe = cli()
    if exe is None:
        pytest.skip("the phugoid CLI is not built (cargo build --release)")
    path = tmp_path / "bad.toml"
    path.write_text(CASES["polar_altitude_thrust.toml"].replace("iyy = 4067.45", "iyy = -1.0"))
    out = subprocess.run([str(exe), "analyze", str(path)], capture_output=True, text=True)
    assert out.returncode == 2
    with pytest.raises(ValueError) as e:
        phugoid.Case.from_toml(path)
    assert "aircraft.iyy = -1" in str(e.value) and "aircraft.iyy" in out.stderr
