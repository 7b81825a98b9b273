"""`phugoid batch` CSV -> CSV and Parquet -> Parquet: wall time and peak memory against pyarrow on the same
files, in one run.

For each row count: a generated derivative table (a block of 4096 distinct seeded airplanes, repeated;
names differ) is evaluated by the release binary (`phugoid batch IN -o OUT`), then pyarrow reads the same
input CSV and writes the program's own output table (read back beforehand, not timed) as CSV: the cost of
reading and writing these tables with Apache Arrow's C++ CSV reader and writer, which is the anchor. Peak
memory is the largest `VmHWM` of `/proc/PID/status` seen while the process runs. Each time is the best run's
wall with its CPU seconds (user + system, every thread) beside it: on a shared machine the CPU is the steadier
comparison.

With `--formats parquet`: the same table written as Parquet by pyarrow (`pyarrow.parquet.write_table`,
pyarrow's defaults), `phugoid batch IN.parquet -o OUT.parquet`, against pyarrow reading the same input
(`read_table`) and writing the program's own output table (read back beforehand, not timed) with the CLI's
settings: Snappy, dictionary encoding for the columns the program's output dictionary-encodes (none here: the
carried `name` column is all distinct, which the program writes PLAIN).

    python3 benches/batch_csv.py [--rows 1e6,2e6] [--pyarrow-max-rows 2e6] [--repeat 2] [--formats csv,parquet]
        [--binary target/release/phugoid] [--dir target/batch-bench] [--limit-mb N]

`--limit-mb N` runs the binary under an address-space limit (RLIMIT_AS) of N MiB: a run that would need more
memory fails. pyarrow is only needed for the comparison (rows up to `--pyarrow-max-rows`).
"""

import argparse
import os
import random
import resource
import subprocess
import sys
import time

HEADER = "name,rx,rz,rm,rg,rx_alpha,rz_alpha,rm_alpha,rm_q,cd_over_cl"
BASE = [-0.00071, -0.00556, 0.0, 0.00278, 0.00030, -0.03151, -0.0022, -0.03212]


def block(seed=2026, n=4096):
    """Distinct airplanes: the paper's derivatives each scaled within a factor 3, a small thrust moment,
    every tenth statically unstable (real roots), C_D/C_L given."""
    rng = random.Random(seed)
    rows = []
    for i in range(n):
        v = [b * rng.uniform(0.3, 3.0) for b in BASE]
        v[2] = rng.uniform(-2e-5, 2e-5)
        if i % 10 == 0:
            v[6] = rng.uniform(0.0, 2e-4)
        rows.append(",".join(repr(x) for x in v) + "," + repr(rng.uniform(0.03, 0.3)))
    return rows


def generate(path, rows):
    if os.path.exists(path):
        return
    b = block()
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(HEADER + "\n")
        step = 100_000
        for start in range(0, rows, step):
            end = min(rows, start + step)
            f.write("".join(f"a{i},{b[i % len(b)]}\n" for i in range(start, end)))
    os.replace(tmp, path)


def run_measured(argv, limit_mb=None):
    """Run argv; return (wall seconds, peak RSS in MiB, CPU seconds of every thread)."""
    def limit():
        if limit_mb:
            n = limit_mb << 20
            resource.setrlimit(resource.RLIMIT_AS, (n, n))

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    p = subprocess.Popen(argv, stdout=subprocess.DEVNULL, preexec_fn=limit)
    status = f"/proc/{p.pid}/status"
    peak = 0
    while True:
        try:
            with open(status) as f:
                for line in f:
                    if line.startswith("VmHWM:"):
                        peak = max(peak, int(line.split()[1]))
        except OSError:
            pass
        if p.poll() is not None:
            break
        time.sleep(0.005)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)
    if p.returncode != 0:
        sys.exit(f"{' '.join(argv)}: exit {p.returncode}")
    return wall, peak / 1024, cpu


def pyarrow_time(fmt, inp, out_table, tmp, dictionary=None):
    import pyarrow.csv as pc
    import pyarrow.parquet as pq

    start, cpu = time.perf_counter(), time.process_time()
    if fmt == "csv":
        pc.read_csv(inp)
        pc.write_csv(out_table, tmp)
    else:
        pq.read_table(inp)
        pq.write_table(out_table, tmp, compression="snappy", use_dictionary=dictionary)
    return time.perf_counter() - start, time.process_time() - cpu


def read_output(fmt, path):
    import pyarrow.csv as pc
    import pyarrow.parquet as pq

    return pc.read_csv(path) if fmt == "csv" else pq.read_table(path)


def dictionary_columns(path):
    """The columns the program's Parquet output dictionary-encodes (in its first row group): pyarrow is
    given the same."""
    import pyarrow.parquet as pq

    meta = pq.ParquetFile(path).metadata
    group = meta.row_group(0)
    return [group.column(j).path_in_schema for j in range(meta.num_columns) if group.column(j).has_dictionary_page]


def generate_parquet(path, csv_path):
    import pyarrow.csv as pc
    import pyarrow.parquet as pq

    if not os.path.exists(path):
        pq.write_table(pc.read_csv(csv_path), path + ".tmp")
        os.replace(path + ".tmp", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rows", default="1e6,2e6")
    ap.add_argument("--pyarrow-max-rows", default="2e6")
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--binary", default="target/release/phugoid")
    ap.add_argument("--dir", default="target/batch-bench")
    ap.add_argument("--limit-mb", type=int, default=None)
    ap.add_argument("--keep", action="store_true", help="keep the generated files")
    ap.add_argument("--formats", default="csv", help="comma-separated: csv (CSV -> CSV), parquet (Parquet -> Parquet)")
    a = ap.parse_args()
    os.makedirs(a.dir, exist_ok=True)
    pa_max = int(float(a.pyarrow_max_rows))
    print(f"load average {os.getloadavg()[0]:.1f}, {os.cpu_count()} CPUs; best of {a.repeat}")
    print("wall of the best run, its CPU seconds (every thread) in parentheses")
    print("| format | rows | input | output | phugoid batch | peak RSS | pyarrow read + write | ratio wall (CPU) |")
    print("|---|---|---|---|---|---|---|---|")
    for rows in [int(float(r)) for r in a.rows.split(",")]:
        for fmt in a.formats.split(","):
            csv_in = os.path.join(a.dir, f"in-{rows}.csv")
            generate(csv_in, rows)
            inp = csv_in
            if fmt == "parquet":
                inp = os.path.join(a.dir, f"in-{rows}.parquet")
                generate_parquet(inp, csv_in)
            out = os.path.join(a.dir, f"out-{rows}.{fmt}")
            runs = []
            for _ in range(a.repeat):
                # A new file each run, as pyarrow's: replacing the last run's output would add the deletion
                # of its blocks (the rename over it) to the time.
                if os.path.exists(out):
                    os.remove(out)
                runs.append(run_measured([a.binary, "batch", inp, "-o", out], a.limit_mb))
            wall, _, cpu = min(runs)
            rss = max(r for _, r, _ in runs)
            mb = lambda p: os.path.getsize(p) / 1e6
            pa_cell, ratio = "-", "-"
            if rows <= pa_max:
                table = read_output(fmt, out)
                tmp = os.path.join(a.dir, f"pyarrow-{rows}.{fmt}")
                dictionary = dictionary_columns(out) if fmt == "parquet" else None
                t, t_cpu = min(pyarrow_time(fmt, inp, table, tmp, dictionary) for _ in range(a.repeat))
                del table
                os.remove(tmp)
                pa_cell, ratio = f"{t:.2f} s ({t_cpu:.2f})", f"{wall / t:.2f} ({cpu / t_cpu:.2f})"
            print(
                f"| {fmt} | {rows:.0e} | {mb(inp):.0f} MB | {mb(out):.0f} MB | {wall:.2f} s ({cpu:.2f}), {rows / wall / 1e3:.0f} k rows/s "
                f"| {rss:.0f} MiB | {pa_cell} | {ratio} |",
                flush=True,
            )
            if not a.keep:
                os.remove(out)
                if inp != csv_in:
                    os.remove(inp)
        if not a.keep:
            os.remove(csv_in)

if __name__ == "__main__":
    main()
