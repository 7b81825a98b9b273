#!/usr/bin/env bash
# Writes the project's sweeps (CSV tables and figures) with a phugoid binary into a directory, so that two
# builds can be compared file by file: benches/sweep_outputs.sh BIN DIR; then benches/sweep_compare.py DIR1 DIR2.
set -euo pipefail
bin=$(realpath "$1"); out=$2
mkdir -p "$out"; out=$(realpath "$out")
seeds=$(realpath "$(dirname "$0")/../crates/phugoid-cli/fuzz/seeds/case_file")
mof=(--case "$seeds/mof.toml"); polar=(--case "$seeds/polar.toml")
# run NAME[.EXT] ARGS...: the sweep written to DIR/NAME.csv, or to DIR/NAME.EXT where an extension is given.
run() { local name=$1; shift; [[ $name == *.* ]] || name=$name.csv; "$bin" sweep -q "$@" -o "$out/$name"; }
for f in 1 2 3; do run figure$f --figure "$f" --plot "$out/figure$f.svg"; done
# The bare sweep (sweep.csv and sweep.svg), its message with the directory written as DIR.
( cd "$out" && "$bin" sweep | sed "s|$out|DIR|g" > "$out/bare.txt" )
run paper_rm_alpha --example paper --param rm_alpha --from -2 --to -0.0005 --steps 4001
run mof_cm_alpha --param cm_alpha --from -0.0005 --to -3 --steps 3001 --log
run mof_grid --param airspeed --from 20 --to 120 --steps 211 --param cm_alpha --from -0.001 --to -2 --steps 203 --log
run trimmed "${polar[@]}" --param airspeed --from 20 --to 150 --steps 2601 --plot "$out/trimmed.svg"
run trimmed_grid "${polar[@]}" --param airspeed --from 20 --to 150 --steps 301 --param iyy --from 500 --to 50000 --steps 101 --log
run full_model "${mof[@]}" --set cm_alpha_dot=-6 --set cl_q=5 --set climb_angle=0.05 --param cm_alpha --from -0.001 --to -2 --steps 2001 --log
run full_grid "${mof[@]}" --set cm_alpha_dot=-6 --set cl_q=5 --set cl_alpha_dot=1.5 --param airspeed --from 25 --to 110 --steps 151 --param climb_angle --from -0.2 --to 0.2 --steps 151
run speed_terms "${mof[@]}" --set cm_u=0.02 --set cd_u=0.01 --param cm_q --from -40 --to -0.5 --steps 1501
run handling_b --category B --param airspeed --from 20 --to 140 --steps 1201
run exact_only --methods exact --param dthrust_dv --from -40 --to 20 --steps 1501
run jsonl.jsonl --format jsonl --param cm_q --from -60 --to -1 --steps 501
run thrust_grid --param dthrust_dv --from -30 --to 30 --steps 121 --param cm_alpha --from -0.0005 --to -1.5 --steps 333
run grid.parquet --param airspeed --from 30 --to 90 --steps 101 --param cm_alpha --from -0.01 --to -10 --steps 99 --log
