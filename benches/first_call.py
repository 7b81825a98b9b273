#!/usr/bin/env python3
"""First calls against warm calls of ``phugoid.exact``, each run in a fresh Python process.

    python benches/first_call.py                         # 10^5, 10^6, 10^7 points, 3 fresh processes each
    python benches/first_call.py --sizes 1e6 --runs 5 --policies auto advise off
    python benches/first_call.py --sizes 1e6 --runs 7 --policies auto --populate on off

A fresh process's first call writes its outputs into memory the operating system has never mapped: every
page faults once (and, with transparent huge pages advised, may wait for the kernel to compact memory into
2 MiB blocks). Later calls of the same size reuse freed output buffers (the package's buffer pool, up to
256 MiB) or get recycled pages. Each child process builds the inputs (not timed), then times
``phugoid.exact(..., threads=T)`` once (the first call) and three more times (warm: the best of the three);
the ratio first / warm is what a user of a one-shot script pays extra.

``--populate on off`` sets ``PHUGOID_POPULATE`` in the children (``on``, the default: each chunk's part of a
fresh output mapped in one ``MADV_POPULATE_WRITE`` just before the chunk writes it; ``off``: a page fault per
page), interleaved with the policies.

``--policies`` sets ``PHUGOID_HUGE_PAGES`` in the children (``auto``: the package's rule from the kernel's
THP ``defrag`` setting; ``advise``: always ``MADV_HUGEPAGE``; ``off``: never). Runs of the policies are
interleaved so that the machine's state (free memory, its fragmentation) is shared between them. The THP
settings and the free 2 MiB-or-larger blocks (``/proc/buddyinfo``) are printed with the figures, since they
decide what an advised fault costs.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import textwrap

CHILD = textwrap.dedent(
    """
    import json, sys, time
    import numpy as np
    sys.path.insert(0, {benches!r})
    from python_vs_numpy import airplanes
    import phugoid
    n, threads = {n}, {threads}
    d = airplanes(n)
    def timed():
        t0, c0 = time.perf_counter(), time.process_time()
        r = phugoid.exact(**d, threads=threads)
        return time.perf_counter() - t0, time.process_time() - c0
    first = timed()
    warm = [timed() for _ in range(3)]
    print(json.dumps({{"first": first[0], "first_cpu": first[1], "warm": min(w[0] for w in warm),
                      "warm_cpu": min(w[1] for w in warm)}}))
    """
)


def thp(name: str) -> str:
    try:
        with open(f"/sys/kernel/mm/transparent_hugepage/{name}") as f:
            return f.read().strip()
    except OSError:
        return "n/a"


def free_huge_blocks_mib() -> float:
    """Free memory in blocks of order >= 9 (2 MiB with 4 KiB pages), all zones, from /proc/buddyinfo."""
    try:
        with open("/proc/buddyinfo") as f:
            lines = f.read().splitlines()
    except OSError:
        return float("nan")
    pages = 0
    for line in lines:
        counts = [int(c) for c in line.split()[4:]]
        pages += sum(c << order for order, c in enumerate(counts) if order >= 9)
    return pages * 4 / 1024


def run_child(n: int, threads: int, policy: str, populate: str) -> dict[str, float]:
    env = dict(os.environ, PHUGOID_HUGE_PAGES=policy, PHUGOID_POPULATE=populate, OPENBLAS_NUM_THREADS="1")
    code = CHILD.format(benches=os.path.dirname(os.path.abspath(__file__)), n=n, threads=threads)
    out = subprocess.run([sys.executable, "-c", code], env=env, check=True, capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", nargs="+", type=float, default=[1e5, 1e6, 1e7])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--policies", nargs="+", default=["auto", "advise", "off"])
    ap.add_argument("--populate", nargs="+", default=["on"], choices=["on", "off"])
    args = ap.parse_args()
    print(f"THP enabled: {thp('enabled')}\nTHP defrag:  {thp('defrag')}")
    print(f"free memory in >= 2 MiB blocks at start: {free_huge_blocks_mib():.0f} MiB")
    print(f"threads={args.threads}; ns per point; first = first call of a fresh process (each run), warm = best of 3")
    print("later calls and of the runs; wall clock, then the process's CPU time (user + system: a compaction")
    print("stall is system time, so CPU time tells it apart from the machine's other load)")
    print(f"{'points':>9} {'policy':>11} {'first wall (runs)':>26} {'warm':>6} {'ratio':>6}"
          f" {'first CPU (runs)':>26} {'warm':>6} {'ratio':>6}")
    for size in args.sizes:
        n = int(size)
        settings = [(p, q) for p in args.policies for q in args.populate]
        results: dict[tuple[str, str], list[dict[str, float]]] = {s: [] for s in settings}
        for _ in range(args.runs):
            for s in settings:
                results[s].append(run_child(n, args.threads, *s))
        for s in settings:
            cells = []
            for key in ("first", "first_cpu"):
                firsts = [r[key] / n * 1e9 for r in results[s]]
                warm = min(r[key.replace("first", "warm")] for r in results[s]) / n * 1e9
                median = sorted(firsts)[len(firsts) // 2]
                runs = ", ".join(f"{f:.0f}" for f in firsts)
                cells.append(f"{runs:>26} {warm:>6.1f} {median / warm:>5.2f}x")
            label = s[0] if len(args.populate) == 1 else f"{s[0]}/{s[1]}"
            print(f"{n:>9} {label:>11} " + " ".join(cells))
    print(f"free memory in >= 2 MiB blocks at end: {free_huge_blocks_mib():.0f} MiB")


if __name__ == "__main__":
    main()
