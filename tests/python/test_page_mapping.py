"""Fresh outputs mapped ahead of the chunks that write them (``PHUGOID_POPULATE``): every way of mapping gives
the same results and the same first error, in fresh processes (where the outputs are fresh memory), serial
(where a helper thread maps chunks ahead of the computing one) and on two threads, into new arrays and into
new ``out=`` arrays."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

# 2x10^5 points: 22 MB of fresh output, above the 8 MiB from which a serial call is helped.
N = 200_000

CHILD = textwrap.dedent(
    """
    import sys
    import numpy as np
    sys.path.insert(0, {tests!r})
    from conftest import generated_airplanes
    import phugoid
    d = generated_airplanes({n}, seed=31)
    out = {{}}
    for threads in (1, 2):
        for mode in ("phugoid", "short_period"):
            ev, vectors = phugoid.exact(**d, mode=mode, threads=threads)
            out[f"ev_{{mode}}_{{threads}}"] = ev
            out[f"vectors_{{mode}}_{{threads}}"] = vectors
            del ev, vectors
            phugoid.buffer_pool(0)
    # Into new out= arrays (fresh memory, which the binding maps chunk by chunk where it is not yet).
    for threads in (1, 2):
        out_arrays = (np.empty({n}, complex), np.empty(({n}, 6), complex), np.empty({n}, np.uint8))
        phugoid.exact(**d, threads=threads, out=out_arrays)
        out[f"out_ev_{{threads}}"], out[f"out_vectors_{{threads}}"] = out_arrays[0], out_arrays[1]
    # A bad point near the end: the first error names it, whoever mapped its pages.
    bad = dict(d)
    bad["rg"] = d["rg"].copy()
    bad["rg"][{n} - 3] = -1.0
    try:
        phugoid.exact(**bad, threads=1)
        out["error"] = np.array("no error")
    except ValueError as e:
        out["error"] = np.array(str(e))
    np.savez({path!r}, **out)
    """
)


def run_child(populate: str, path: Path) -> dict[str, np.ndarray]:
    code = CHILD.format(tests=str(Path(__file__).parent), n=N, path=str(path))
    env = dict(os.environ, PHUGOID_POPULATE=populate)
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    with np.load(path) as f:
        return {k: f[k] for k in f.files}


@pytest.mark.parametrize("populate", ["chunk", "off"])
def test_every_way_of_mapping_gives_the_same_bits(populate: str, tmp_path: Path) -> None:
    helped = run_child("on", tmp_path / "on.npz")
    other = run_child(populate, tmp_path / f"{populate}.npz")
    assert helped.keys() == other.keys()
    for key, value in helped.items():
        if value.dtype.kind == "c":
            assert np.array_equal(value.view(np.uint64), other[key].view(np.uint64)), key
        else:
            assert value == other[key], key
    assert str(helped["error"]).startswith(f"rg[{N - 3}] = -1"), helped["error"]
    # out= gets what the returned arrays hold.
    for threads in (1, 2):
        for part in ("ev", "vectors"):
            assert np.array_equal(
                helped[f"out_{part}_{threads}"].view(np.uint64), helped[f"{part}_phugoid_{threads}"].view(np.uint64)
            )
