"""`phugoid sweep` of 10^6 points against pyarrow writing the program's own output table, in one run.

The sweep is benches/sweep.rs's large grid (airspeed 30-90 m/s x C_M,alpha -0.01 to -10, 1000 x 1000,
the Mechanics of Flight airplane). For each method set (all methods; `--methods exact`):
- `phugoid sweep ... -o FILE.csv` (the release binary, wall time of the whole process: evaluation,
  formatting and writing, the temporary file renamed over FILE), and the same to standard output
  redirected to /dev/null (no file written);
- the output read back with `pyarrow.csv.read_csv` (not timed), then `pyarrow.csv.write_csv` of that table
  to a file in the same directory (timed: Apache Arrow's C++ CSV writer writing the same table).
With `--formats parquet`: `phugoid sweep ... -o FILE.parquet` against `pyarrow.parquet.write_table` of the
program's own table (read back with `pyarrow.parquet.read_table`, not timed) with the CLI's settings:
Snappy, dictionary encoding for the status columns only, statistics (pyarrow's default row groups of up to
2^20 rows; `--pyarrow-default` also times pyarrow's own defaults, dictionaries on every column). There is no Parquet to standard output, so that column is `-`.
Best of `--repeat` runs each, alternated; each timed run writes a new file (the previous output removed first,
not timed). Target (issue 17): the sweep within 1.5x pyarrow's writing.

python3 benches/sweep_vs_pyarrow.py [--bin target/release/phugoid] [--steps 1000] [--dir target/bench]
    [--formats csv,parquet] [--methods all,exact]
"""
import argparse
import os
import resource
import subprocess
import time
from pathlib import Path

import pyarrow as pa
import pyarrow.csv as pacsv
import pyarrow.parquet as pq


def sweep_args(steps, methods):
    args = [
        "sweep", "-q",
        "--param", "airspeed", "--from", "30", "--to", "90", "--steps", str(steps),
        "--param", "cm_alpha", "--from", "-0.01", "--to", "-10", "--steps", str(steps), "--log",
    ]
    if methods:
        args += ["--methods", methods]
    return args


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def timed(cmd, stdout=None):
    """Wall and CPU seconds (user + system, every thread) of one run of `cmd`."""
    c, t = children_cpu(), time.perf_counter()
    subprocess.run(cmd, check=True, stdout=stdout)
    return time.perf_counter() - t, children_cpu() - c


def best(a, b):
    return (min(a[0], b[0]), min(a[1], b[1]))


def read_table(path):
    with open(path) as f:
        comments = 0
        for line in f:
            if not line.startswith("#"):
                break
            comments += 1
    return pacsv.read_csv(path, read_options=pacsv.ReadOptions(skip_rows=comments))


def pyarrow_parquet(table, path, default):
    """pyarrow writing `table` as Parquet: the CLI's settings, or pyarrow's defaults."""
    if default:
        pq.write_table(table, path)
    else:
        status = [n for n in table.column_names if n.endswith("_status")]
        pq.write_table(table, path, compression="snappy", use_dictionary=status)


def main():
    p = argparse.ArgumentParser()
    # `--binary` as in batch_csv.py; `--bin` kept for the commands already written down.
    p.add_argument("--binary", "--bin", dest="bin", default="target/release/phugoid")
    p.add_argument("--steps", type=int, default=1000)
    p.add_argument("--dir", default="target/bench")
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--formats", default="csv", help="comma-separated: csv, parquet")
    p.add_argument("--methods", default="all,exact", help="comma-separated method sets: all, exact, ...")
    p.add_argument("--pyarrow-default", action="store_true", help="also time pyarrow's default Parquet settings")
    a = p.parse_args()
    out = Path(a.dir)
    out.mkdir(parents=True, exist_ok=True)
    print(f"pyarrow {pa.__version__}, cpu_count {pa.cpu_count()}, load {os.getloadavg()[0]:.1f}")
    print("wall seconds (CPU seconds, every thread), best of each")
    print("| format | methods | points | MB | sweep -o file | sweep > /dev/null | pyarrow write | ratio file | ratio /dev/null |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    for fmt in a.formats.split(","):
        for methods in a.methods.split(","):
            methods = "" if methods == "all" else methods
            args = [a.bin] + sweep_args(a.steps, methods)
            target = out / f"sweep_{methods or 'all'}.{fmt}"
            copy = out / f"pyarrow_{methods or 'all'}.{fmt}"
            subprocess.run(args + ["-o", str(target)], check=True)
            table = read_table(target) if fmt == "csv" else pq.read_table(target)
            size = target.stat().st_size / 1e6
            inf = (1e9, 1e9)
            b = {"file": inf, "null": inf, "arrow": inf, "default": inf}
            for _ in range(a.repeat):
                # Each timed run writes a new file, as pyarrow's first run does: replacing an existing
                # output would add the file system's freeing of the old file's blocks to one side only.
                target.unlink()
                b["file"] = best(b["file"], timed(args + ["-o", str(target)]))
                if fmt == "csv":
                    with open(os.devnull, "wb") as null:
                        b["null"] = best(b["null"], timed(args, stdout=null))
                writers = {"arrow": lambda: pacsv.write_csv(table, copy)}
                if fmt == "parquet":
                    writers = {"arrow": lambda: pyarrow_parquet(table, copy, False)}
                    if a.pyarrow_default:
                        writers["default"] = lambda: pyarrow_parquet(table, copy, True)
                for key, write in writers.items():
                    copy.unlink(missing_ok=True)
                    c, t = time.process_time(), time.perf_counter()
                    write()
                    b[key] = best(b[key], (time.perf_counter() - t, time.process_time() - c))
            f = lambda k: "-" if b[k] == inf else f"{b[k][0]:.2f} s ({b[k][1]:.2f})"
            r = lambda k: "-" if b[k] == inf else f"{b[k][0] / b['arrow'][0]:.2f} ({b[k][1] / b['arrow'][1]:.2f})"
            print(
                f"| {fmt} | {methods or 'all'} | {table.num_rows} | {size:.0f} | {f('file')} | {f('null')} "
                f"| {f('arrow')} | {r('file')} | {r('null')} |",
                flush=True,
            )
            if b["default"] != inf:
                print(f"| pyarrow's default Parquet settings: {f('default')}, {copy.stat().st_size / 1e6:.0f} MB |")
            del table
            copy.unlink()
            target.unlink()

if __name__ == "__main__":
    main()
