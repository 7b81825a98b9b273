#!/usr/bin/env python3
"""``phugoid.sensitivities`` (exact d lambda / d R, sixteen per point) against ``phugoid.exact`` (eigenvalue
and eigenvector) on the same points, in one process.

    python benches/sensitivities.py                  # 10^6 points
    python benches/sensitivities.py --sizes 1e5 1e6 --repeats 5

Points: the paper's airplane with every derivative scaled log-uniformly in [1/2, 2] (R_M in +-1e-4), once
as Eq. (1) (the eight derivatives) and once as the full model (the eight new terms too, climbs and descents
to 15 deg). Each timing is the best of a few repeats (wall clock, ``time.perf_counter``; CPU time of the
process beside it), with ``threads=1`` and ``threads=2``; the ratio is time(sensitivities) / time(exact),
the issue's target being at most 3. Both calls return new arrays (the output buffer pool reuses the freed
results' buffers after the first call). A spot check against central differences of ``phugoid.exact`` is
printed with the figures.

Beside them, in the same run: what the output's memory writes alone cost (``numpy.ndarray.fill`` of a
buffer of the output's size, 256 bytes per point for the sixteen complex values and 112 for ``exact``'s
eigenvalue and eigenvector, once into a buffer written before, as the pool's reused buffers are, and once
into fresh memory), and ``sensitivities("phillips_full")`` (the closed form's sixteen derivatives on duals)
against ``eigenvalues("phillips_full")``.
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


def airplanes(n: int, full: bool, seed: int = 1) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    out = {}
    for k, v in PAPER.items():
        out[k] = rng.uniform(-1e-4, 1e-4, n) if k == "rm" else v * np.exp(rng.uniform(-np.log(2), np.log(2), n))
    if full:
        out.update(
            rx_u=-rng.uniform(1e-4, 3e-4, n),
            rz_u=-rng.uniform(1e-4, 4e-4, n),
            rm_u=rng.uniform(-5e-6, 5e-6, n),
            rx_q=-rng.uniform(5e-5, 2e-4, n),
            rz_q=-rng.uniform(2e-3, 6e-3, n),
            rz_alpha_dot=-rng.uniform(1e-3, 3e-3, n),
            rm_alpha_dot=-rng.uniform(1e-3, 5e-3, n),
            climb_angle=np.radians(rng.uniform(-15.0, 15.0, n)),
        )
    return out


def best(f, repeats: int) -> tuple[tuple[float, float], object]:
    out, t_best, c_best = None, float("inf"), float("inf")
    for _ in range(repeats):
        out = None
        t, c = time.perf_counter(), time.process_time()
        out = f()
        t_best = min(t_best, time.perf_counter() - t)
        c_best = min(c_best, time.process_time() - c)
    return (t_best, c_best), out


def spot_check(d: dict[str, np.ndarray], g: np.ndarray, k: int = 200) -> float:
    """Max relative difference of d lambda / d rm_q against a central difference of phugoid.exact on the
    first ``k`` points."""
    sub = {name: v[:k] for name, v in d.items()}
    j = phugoid.SENSITIVITY_NAMES.index("rm_q")
    h = 1e-6 * np.abs(sub["rm_q"])
    up, down = dict(sub), dict(sub)
    up["rm_q"], down["rm_q"] = sub["rm_q"] + h, sub["rm_q"] - h
    fd = (phugoid.exact(**up)[0] - phugoid.exact(**down)[0]) / (2 * h)
    return float(np.nanmax(np.abs(g[:k, j] - fd) / np.abs(fd)))


def memory_writes(n: int, bytes_per_point: int, repeats: int) -> tuple[float, float]:
    """ns per point to fill ``bytes_per_point`` per point: into a buffer written before, and fresh."""
    buf = np.zeros(n * bytes_per_point // 8)
    (t_reused, _), _ = best(lambda: buf.fill(1.0), repeats)
    (t_fresh, _), _ = best(lambda: np.empty(n * bytes_per_point // 8).fill(1.0), repeats)
    return t_reused / n * 1e9, t_fresh / n * 1e9


def same_state(f, state: str, repeats: int) -> float:
    """Best wall time of ``f`` with the output buffer pool emptied first, so that no other function's
    buffers are held: ``"reused"`` after one call (each later call reuses its own freed buffers),
    ``"fresh"`` with the pool off (every call's outputs come from the allocator)."""
    limit, _ = phugoid.buffer_pool()
    phugoid.buffer_pool(0)
    if state == "reused":
        phugoid.buffer_pool(limit)
        r = f()
        del r
    t_best = float("inf")
    for _ in range(repeats):
        t = time.perf_counter()
        r = f()
        t_best = min(t_best, time.perf_counter() - t)
        del r
    phugoid.buffer_pool(0)
    phugoid.buffer_pool(limit)
    return t_best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", nargs="+", type=float, default=[1e6])
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    print(f"# phugoid {phugoid.__version__}, numpy {np.__version__}, Python {platform.python_version()}, "
          f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    for size in args.sizes:
        n = int(size)
        for full in (False, True):
            d = airplanes(n, full)
            print(f"\n## N = {n:.0e} points, {'full model' if full else 'Eq. (1)'} (best of {args.repeats})")
            for threads in (1, 2):
                t_ex, _ = best(lambda: phugoid.exact(**d, threads=threads), args.repeats)
                t_se, g = best(lambda: phugoid.sensitivities(**d, threads=threads), args.repeats)
                print(
                    f"threads={threads}: exact {t_ex[0] / n * 1e9:7.1f} ns/pt wall {t_ex[1] / n * 1e9:7.1f} CPU; "
                    f"sensitivities {t_se[0] / n * 1e9:7.1f} ns/pt wall {t_se[1] / n * 1e9:7.1f} CPU; "
                    f"ratio {t_se[0] / t_ex[0]:.2f} wall {t_se[1] / t_ex[1]:.2f} CPU"
                )
            # The same, with both functions' outputs in the same memory state (the rows above depend on which
            # buffers the pool happens to hold from the other function's calls).
            for state in ("reused", "fresh"):
                for threads in (1, 2):
                    t_ex = same_state(lambda: phugoid.exact(**d, threads=threads), state, args.repeats)
                    t_se = same_state(lambda: phugoid.sensitivities(**d, threads=threads), state, args.repeats)
                    print(f"{state} output memory, threads={threads}: exact {t_ex / n * 1e9:7.1f} ns/pt; "
                          f"sensitivities {t_se / n * 1e9:7.1f} ns/pt; ratio {t_se / t_ex:.2f}")
            print(f"check: d lambda/d rm_q vs central differences, max rel. diff. {spot_check(d, g):.1e}")
            del g
            for label, size in (("sensitivities", 256), ("exact", 112)):
                reused, fresh = memory_writes(n, size, args.repeats)
                print(f"memory writes alone, {size} B/pt ({label}'s output), 1 thread: {reused:7.1f} ns/pt into a "
                      f"written buffer, {fresh:7.1f} ns/pt into fresh memory")
            d["cd_over_cl"] = np.full(n, 0.050 / 0.393)
            t_ev, _ = best(lambda: phugoid.eigenvalues("phillips_full", **d, threads=1), args.repeats)
            t_pf, _ = best(lambda: phugoid.sensitivities("phillips_full", **d, threads=1), args.repeats)
            print(f"phillips_full, threads=1: eigenvalues {t_ev[0] / n * 1e9:7.1f} ns/pt; sensitivities "
                  f"{t_pf[0] / n * 1e9:7.1f} ns/pt")


if __name__ == "__main__":
    main()
