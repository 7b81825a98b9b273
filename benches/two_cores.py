#!/usr/bin/env python3
"""Two threads against one: ``phugoid.exact``'s scaling beside the machine's own, round by round.

    OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 python benches/two_cores.py --size 1e6 --rounds 8

Each round times ``phugoid.exact(threads=1)`` and ``threads=2`` (best of 3 each, the benchmark airplanes of
``python_vs_numpy.py``, warm calls), then runs the two references of ``benches/two_cores.c`` once (built
into ``target/two_cores`` with gcc): eight chains of fused multiply-adds in registers, and a streaming copy
through memory, each timed on one thread and on two threads doing the same work at once. A virtual
machine's second processor is not always a whole one: where the register loop scales by 2 and the copy by
much less, the processors share what is behind them (the memory system, or the host's other load), and work
that goes through memory, as ``phugoid.exact`` does (177 bytes per point), cannot scale by more than that
machine gives it. The ratios are printed per round because this machine's speed drifts within minutes.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import phugoid

sys.path.insert(0, str(Path(__file__).resolve().parent))
from python_vs_numpy import airplanes  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def reference_program() -> Path:
    """``benches/two_cores.c`` built into ``target/two_cores`` (rebuilt when the source is newer)."""
    src = ROOT / "benches" / "two_cores.c"
    exe = ROOT / "target" / "two_cores"
    if not exe.exists() or exe.stat().st_mtime < src.stat().st_mtime:
        exe.parent.mkdir(exist_ok=True)
        subprocess.run(["gcc", "-O2", "-mavx2", "-mfma", "-pthread", str(src), "-o", str(exe)], check=True)
    return exe


def reference(exe: Path, work: str) -> float:
    """One round of the reference ``work``: its two-thread scaling."""
    out = subprocess.run([str(exe), work, "1"], check=True, capture_output=True, text=True).stdout
    return float(out.split()[-1])


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--size", type=float, default=1e6, help="points per call (default 1e6)")
    p.add_argument("--rounds", type=int, default=8, help="rounds (default 8)")
    args = p.parse_args()
    n = int(args.size)
    exe = reference_program()
    d = airplanes(n)
    phugoid.exact(**d, threads=2)

    def best(threads: int) -> float:
        b = float("inf")
        for _ in range(3):
            t0 = time.perf_counter()
            phugoid.exact(**d, threads=threads)
            b = min(b, time.perf_counter() - t0)
        return b / n * 1e9

    print(f"# phugoid {phugoid.__version__}, {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.1f}, "
          f"{n} points")
    print("| round | exact t=1 ns/pt | t=2 ns/pt | exact scaling | register loop | streaming copy |")
    print("|---:|---:|---:|---:|---:|---:|")
    rows = []
    for r in range(args.rounds):
        one, two = best(1), best(2)
        row = (one / two, reference(exe, "fma"), reference(exe, "stream"))
        rows.append(row)
        print(f"| {r + 1} | {one:.1f} | {two:.1f} | {row[0]:.2f} | {row[1]:.2f} | {row[2]:.2f} |", flush=True)
    med = [statistics.median(c) for c in zip(*rows)]
    print(f"| median | | | {med[0]:.2f} | {med[1]:.2f} | {med[2]:.2f} |")


if __name__ == "__main__":
    main()
