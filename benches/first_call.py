#!/usr/bin/env python3
"""First calls against warm calls of ``phugoid.exact``, each run in a fresh Python process.

    python benches/first_call.py                         # 10^5, 10^6, 10^7 points, 3 fresh processes each
    python benches/first_call.py --sizes 1e6 --runs 5 --policies auto advise off
    python benches/first_call.py --sizes 1e6 --runs 7 --policies auto --populate on chunk off

A fresh process's first call writes its outputs into memory the operating system has never mapped: every
page faults once (and, with transparent huge pages advised, may wait for the kernel to compact memory into
2 MiB blocks). Later calls of the same size reuse freed output buffers (the package's buffer pool, up to
256 MiB) or get recycled pages. Each child process builds the inputs (not timed), then times
``phugoid.exact(..., threads=T)`` once (the first call) and three more times (warm: the best of the three);
the ratio first / warm is what a user of a one-shot script pays extra.

``--populate on chunk off`` sets ``PHUGOID_POPULATE`` in the children (``on``, the default: each chunk's part
of a fresh output mapped in one ``MADV_POPULATE_WRITE`` just before the chunk writes it, and, in a serial call
with a large fresh output on a machine with a second processor, by a helper thread ahead of the computing
one, whichever takes a chunk first; ``chunk``: each chunk mapping its own part only; ``off``: a page
fault per page), interleaved with the policies. With the helper, a first call's CPU time exceeds its wall
time: the mapping it overlaps is the helper's.

``--out`` times calls into ``out=`` arrays made by ``numpy.empty`` in the child (fresh memory, reused by
the warm calls) instead of new result arrays.

The operating system's floor is printed beside them: a fresh process maps a fresh region of the call's
output size (113 bytes per point: the eigenvalue, the eigenvector and the status) with the same
``MADV_POPULATE_WRITE`` and nothing else. Its time per point is what a first call pays on top of a warm one
however fast the computation is: a first call within 2x of a warm one needs this floor below a warm call.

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
    n, threads, into = {n}, {threads}, {into}
    d = airplanes(n)
    # With --out, new numpy.empty arrays (fresh memory), made before the clock starts and reused.
    out = (np.empty(n, complex), np.empty((n, 6), complex), np.empty(n, np.uint8)) if into else None
    def timed():
        t0, c0 = time.perf_counter(), time.process_time()
        r = phugoid.exact(**d, threads=threads, out=out)
        return time.perf_counter() - t0, time.process_time() - c0
    first = timed()
    warm = [timed() for _ in range(3)]
    print(json.dumps({{"first": first[0], "first_cpu": first[1], "warm": min(w[0] for w in warm),
                      "warm_cpu": min(w[1] for w in warm)}}))
    """
)


FLOOR = textwrap.dedent(
    """
    import ctypes, json, mmap, time
    import numpy as np
    n = {n}
    nbytes = n * (16 + 96 + 1)
    region = mmap.mmap(-1, nbytes, flags=mmap.MAP_PRIVATE | mmap.MAP_ANONYMOUS)
    addr = ctypes.addressof(ctypes.c_char.from_buffer(region))
    libc = ctypes.CDLL(None, use_errno=True)
    libc.madvise.argtypes = [ctypes.c_void_p, ctypes.c_size_t, ctypes.c_int]
    MADV_POPULATE_WRITE = 23
    t0, c0 = time.perf_counter(), time.process_time()
    if libc.madvise(addr, nbytes, MADV_POPULATE_WRITE) != 0:
        # A kernel without it (before Linux 5.14): one fault per page, as the package then pays.
        np.frombuffer(region, dtype=np.uint8)[::4096] = 1
    print(json.dumps({{"floor": time.perf_counter() - t0, "floor_cpu": time.process_time() - c0}}))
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


def run_child(n: int, threads: int, policy: str, populate: str, into: bool) -> dict[str, float]:
    env = dict(os.environ, PHUGOID_HUGE_PAGES=policy, PHUGOID_POPULATE=populate, OPENBLAS_NUM_THREADS="1")
    code = CHILD.format(benches=os.path.dirname(os.path.abspath(__file__)), n=n, threads=threads, into=into)
    out = subprocess.run([sys.executable, "-c", code], env=env, check=True, capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def run_floor(n: int) -> dict[str, float]:
    """The operating system's cost of mapping a fresh output of ``n`` points, in a fresh process."""
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    out = subprocess.run([sys.executable, "-c", FLOOR.format(n=n)], env=env, check=True, capture_output=True,
                         text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", nargs="+", type=float, default=[1e5, 1e6, 1e7])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--policies", nargs="+", default=["auto", "advise", "off"])
    ap.add_argument("--populate", nargs="+", default=["on"], choices=["on", "chunk", "off"])
    ap.add_argument("--out", action="store_true", help="call into new numpy.empty out= arrays")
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
        floors: list[dict[str, float]] = []
        for _ in range(args.runs):
            for s in settings:
                results[s].append(run_child(n, args.threads, *s, args.out))
            floors.append(run_floor(n))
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
        warm = min(r["warm"] for rs in results.values() for r in rs) / n * 1e9
        cells = []
        for key in ("floor", "floor_cpu"):
            values = [f[key] / n * 1e9 for f in floors]
            median = sorted(values)[len(values) // 2]
            runs = ", ".join(f"{v:.0f}" for v in values)
            cells.append(f"{runs:>26} {'':>6} {median / warm:>5.2f}x")
        # The floor against the fastest warm call: a first call costs at least 1 + this ratio.
        print(f"{n:>9} {'OS floor':>11} " + " ".join(cells))
    print(f"free memory in >= 2 MiB blocks at end: {free_huge_blocks_mib():.0f} MiB")


if __name__ == "__main__":
    main()
