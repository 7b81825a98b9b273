#!/usr/bin/env python3
"""phugoid (Rust, through Python) against numpy on the same inputs, in one process.

    python benches/python_vs_numpy.py                 # 10^5 and 10^6 points
    python benches/python_vs_numpy.py --sizes 1e5 1e6 1e7
    cargo run --release --example generate_airplanes      # writes target/airplanes.npy
    python benches/python_vs_numpy.py --airplanes target/airplanes.npy

Airplanes: by default the paper's airplane with every derivative scaled log-uniformly in [1/2, 2]; with
``--airplanes FILE`` the Rust benches' generated airplanes (``phugoid_suite::generate``: general aviation to
transports, low static margin, statically unstable, divergent, raw derivative sets), repeated to fill N.

Baselines, written here with numpy:
- the exact solution: batched ``numpy.linalg.eig`` on the (N, 6, 6) matrices of Eq. (1), with eigenvectors,
  and ``numpy.linalg.eigvals`` (values only), in batches of 10^6 matrices (memory); building the matrices
  and identifying the phugoid are not counted, so the baseline is numpy's best case;
- the approximation: Eq. (34) with the ratios of Eqs. (35)-(37) as numpy array expressions.

Against ``phugoid.exact`` (eigenvalue + eigenvector of the phugoid), the same into reused ``out=`` arrays,
``phugoid.eigenvalues("exact")`` and ``phugoid.eigenvalues("phillips")`` (Eq. 34), each with ``threads=1``
and ``threads=2``. Every timing is the
best of a few repeats (wall clock, ``time.perf_counter``); ratios are numpy time / phugoid time, and the
thread scaling is time(threads=1) / time(threads=2). A correctness check (relative difference of the
phugoid eigenvalue against numpy's) is printed with the figures.

Wall-clock figures need an otherwise idle machine. CPU time (``time.process_time``, all threads of the
process) is printed beside them: on a loaded machine the CPU-time ratios still compare the work done, and
CPU(threads=1) / CPU(threads=2) near 1 means the second thread adds no overhead (wall time would halve on two
free cores).

A virtual machine's speed can drift over the minutes between numpy's timings and phugoid's. So the
single-threaded ratio against ``eig`` is also taken in ``--rounds`` rounds of one ``eig`` run followed at
once by the best of three ``phugoid.exact(threads=1)`` calls (and three with ``out=``): each round's ratio
compares two timings a second apart, and the spread of the rounds shows how far the machine drifted.
"""

from __future__ import annotations

import argparse
import os
import platform
import time

import numpy as np

import phugoid

PAPER = dict(
    rx=-0.00071, rz=-0.00556, rm=0.0, rg=0.00278, rx_alpha=0.00030, rz_alpha=-0.03151, rm_alpha=-0.00220,
    rm_q=-0.03212,
)
BATCH = 1_000_000


def airplanes(n: int, seed: int = 1) -> dict[str, np.ndarray]:
    """The paper's airplane with every derivative scaled log-uniformly in [1/2, 2] (R_M in +-1e-4)."""
    rng = np.random.default_rng(seed)
    out = {}
    for k, v in PAPER.items():
        out[k] = rng.uniform(-1e-4, 1e-4, n) if k == "rm" else v * np.exp(rng.uniform(-np.log(2), np.log(2), n))
    return out


def load_airplanes(path: str, n: int) -> dict[str, np.ndarray]:
    """The first ``n`` airplanes of a ``generate_airplanes`` file (repeated when it has fewer), as columns."""
    a = np.load(path)
    rows = np.resize(np.arange(len(a)), n)
    return {k: np.ascontiguousarray(a[rows, j]) for j, k in enumerate(PAPER)}


def matrices(d: dict[str, np.ndarray], s: slice) -> np.ndarray:
    """Eq. (1) for points ``s``."""
    n = len(d["rx"][s])
    a = np.zeros((n, 6, 6))
    a[:, 0, 0], a[:, 0, 1], a[:, 0, 5] = d["rx"][s], d["rx_alpha"][s], -d["rg"][s]
    a[:, 1, 0], a[:, 1, 1], a[:, 1, 2] = d["rz"][s], d["rz_alpha"][s], 1.0
    a[:, 2, 0], a[:, 2, 1], a[:, 2, 2] = d["rm"][s], d["rm_alpha"][s], d["rm_q"][s]
    a[:, 3, 0] = a[:, 4, 1] = a[:, 5, 2] = 1.0
    a[:, 4, 5] = -1.0
    return a


def numpy_eig(d: dict[str, np.ndarray], vectors: bool) -> tuple[tuple[float, float], np.ndarray]:
    """(wall, CPU) seconds spent in numpy.linalg.eig / eigvals (batches of BATCH), and the phugoid root."""
    n = len(d["rx"])
    spent = 0.0
    cpu = 0.0
    phugoid_root = np.empty(n, dtype=np.complex128)
    for start in range(0, n, BATCH):
        s = slice(start, min(n, start + BATCH))
        a = matrices(d, s)
        t, c = time.perf_counter(), time.process_time()
        if vectors:
            w, _ = np.linalg.eig(a)
        else:
            w = np.linalg.eigvals(a)
        spent += time.perf_counter() - t
        cpu += time.process_time() - c
        # Not timed: the phugoid is the upper root of smaller magnitude among the four dynamic roots.
        w = np.take_along_axis(w, np.argsort(np.abs(w), axis=1), axis=1)[:, 2:]
        up = np.where(w.imag > 0, w, np.inf)
        phugoid_root[s] = np.take_along_axis(up, np.argmin(np.abs(up), axis=1)[:, None], axis=1)[:, 0]
    return (spent, cpu), phugoid_root


def numpy_eq34(d: dict[str, np.ndarray]) -> np.ndarray:
    """Eq. (34) with Eqs. (35)-(37), as numpy expressions (upper half-plane root)."""
    den = d["rm_alpha"] - d["rz_alpha"] * d["rm_q"]
    rs = d["rm_alpha"] / den
    rd = d["rx_alpha"] * d["rm_q"] / den
    rp = d["rg"] * rs * (d["rz_alpha"] + d["rm_q"]) / den
    x = d["rx"] / d["rz"] + rd
    half = 0.5 * d["rz"]
    disc = -(4.0 * d["rg"] / d["rz"]) * rs - x * x
    with np.errstate(invalid="ignore"):
        return np.where(disc > 0, half * (x - rp) + 1j * np.abs(half) * np.sqrt(disc), np.nan)


FIRST_CALLS: list[float] = []


def best(f, repeats: int) -> tuple[tuple[float, float], object]:
    """((best wall, best CPU) seconds, result) over ``repeats`` calls (the first call's wall time is kept
    in ``FIRST_CALLS``)."""
    out, t_best, c_best = None, float("inf"), float("inf")
    for k in range(repeats):
        out = None
        t, c = time.perf_counter(), time.process_time()
        out = f()
        wall = time.perf_counter() - t
        if k == 0:
            FIRST_CALLS.append(wall)
        t_best = min(t_best, wall)
        c_best = min(c_best, time.process_time() - c)
    return (t_best, c_best), out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", nargs="+", type=float, default=[1e5, 1e6])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--rounds", type=int, default=3, help="interleaved rounds of eig and exact (t=1)")
    ap.add_argument("--airplanes", help="a .npy file of generated airplanes (cargo run --example generate_airplanes)")
    args = ap.parse_args()
    print(f"# phugoid {phugoid.__version__}, numpy {np.__version__}, Python {platform.python_version()}, "
          f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}, "
          f"airplanes: {args.airplanes or 'paper airplane scaled in [1/2, 2]'}")
    for size in args.sizes:
        n = int(size)
        # numpy's eig at 10^7 points takes minutes: one run (its batches of 10^6 reuse warm memory anyway);
        # phugoid's first call writes fresh memory, whose first touch on this virtual machine costs more than
        # the computation; later calls reuse the freed outputs' buffers (phugoid.buffer_pool, up to its
        # limit: not at 10^7): best of the repeats, with the first calls printed too.
        reps_np = max(1, args.repeats if n <= 1_000_000 else 1)
        reps = max(1, args.repeats)
        d = load_airplanes(args.airplanes, n) if args.airplanes else airplanes(n)
        print(f"\n## N = {n:.0e} points (best of {reps_np} for numpy, {reps} for phugoid)")
        runs = [numpy_eig(d, True) for _ in range(reps_np)]
        t_eig = (min(r[0][0] for r in runs), min(r[0][1] for r in runs))
        np_root = runs[0][1]
        vals = [numpy_eig(d, False)[0] for _ in range(reps_np)]
        t_vals = (min(v[0] for v in vals), min(v[1] for v in vals))
        t_np34, np34 = best(lambda: numpy_eq34(d), reps_np)
        rows = []
        FIRST_CALLS.clear()
        # Outputs allocated once and reused (``out=``): the solver's own cost, without mapping fresh memory.
        bufs = (np.empty(n, complex), np.empty((n, 6), complex), np.empty(n, np.uint8))
        bufs[1].fill(0)
        outs = []
        for threads in (1, 2):
            t_ex, (ev, _vec) = best(lambda: phugoid.exact(**d, threads=threads), reps)
            t_exv, _ = best(lambda: phugoid.eigenvalues("exact", **d, threads=threads), reps)
            t_ph, ph = best(lambda: phugoid.eigenvalues("phillips", **d, threads=threads), reps)
            rows.append((threads, t_ex, t_exv, t_ph))
            t_out, _ = best(lambda: phugoid.exact(**d, threads=threads, out=bufs), reps)
            outs.append((threads, t_out))
        err_exact = np.nanmax(np.abs(ev - np_root) / np.abs(np_root))
        err_34 = np.nanmax(np.abs(ph - np34) / np.abs(np34))
        def ns(t: tuple[float, float]) -> str:
            return f"{t[0] / n * 1e9:8.1f} ns/pt wall {t[1] / n * 1e9:8.1f} ns/pt CPU"

        def ratio(base: tuple[float, float], t: tuple[float, float]) -> str:
            return f"x{base[0] / t[0]:7.2f} wall x{base[1] / t[1]:7.2f} CPU"

        print(f"numpy.linalg.eig (vectors)       {ns(t_eig)}")
        print(f"numpy.linalg.eigvals             {ns(t_vals)}")
        print(f"numpy Eq. (34) expressions       {ns(t_np34)}")
        for threads, t_ex, t_exv, t_ph in rows:
            print(f"phugoid.exact t={threads}                {ns(t_ex)}  {ratio(t_eig, t_ex)} vs eig")
            print(f"phugoid.eigenvalues exact t={threads}    {ns(t_exv)}  {ratio(t_vals, t_exv)} vs eigvals")
            print(f"phugoid.eigenvalues phillips t={threads} {ns(t_ph)}  {ratio(t_np34, t_ph)} vs numpy Eq. (34)")
        for threads, t_out in outs:
            print(f"phugoid.exact out= t={threads}          {ns(t_out)}  {ratio(t_eig, t_out)} vs eig")
        (_, e1, v1, p1), (_, e2, v2, p2) = rows
        print(
            f"thread scaling, wall t1/t2: exact {e1[0] / e2[0]:.2f}, exact values {v1[0] / v2[0]:.2f}, "
            f"phillips {p1[0] / p2[0]:.2f};  CPU t1/t2: {e1[1] / e2[1]:.2f}, {v1[1] / v2[1]:.2f}, {p1[1] / p2[1]:.2f}"
        )
        print(f"check: max rel. diff. vs numpy: exact {err_exact:.1e}, Eq. (34) {err_34:.1e}")
        print("first calls (wall ns/pt, exact / values / phillips, t=1 then t=2): "
              + " ".join(f"{t / n * 1e9:.1f}" for t in FIRST_CALLS))
        if args.rounds > 0 and n <= 1_000_000:
            interleaved(d, n, bufs, args.rounds)


def interleaved(d: dict[str, np.ndarray], n: int, bufs: tuple[np.ndarray, ...], rounds: int) -> None:
    """Rounds of one numpy ``eig`` run, then at once the best of three ``phugoid.exact(threads=1)`` calls
    and three with ``out=``: the single-threaded ratio from timings a second apart (module docs)."""
    plain, into = [], []
    for _ in range(rounds):
        (eig_wall, _), _ = numpy_eig(d, True)
        (t_ex, _), _ = best(lambda: phugoid.exact(**d, threads=1), 3)
        (t_out, _), _ = best(lambda: phugoid.exact(**d, threads=1, out=bufs), 3)
        plain.append((eig_wall, t_ex))
        into.append((eig_wall, t_out))
    for label, pairs in (("exact t=1", plain), ("exact out= t=1", into)):
        cells = ", ".join(f"{e / t:.0f}x ({e / n * 1e9:.0f} / {t / n * 1e9:.1f} ns)" for e, t in pairs)
        print(f"interleaved, eig / phugoid.{label}, wall, by round: {cells}")


if __name__ == "__main__":
    main()
