#!/usr/bin/env bash
# SIL bench figures (README "Performance"): the lock-step real-time factor of the
# §4.3 cell (two PUMA 560 at 1 kHz, ODE + DDS + generated firmware, 3 parts;
# best and median of RUNS runs) and the DDS round trip of the link on loopback
# (median, p99), and one ODE step of the cell (bench_sil_cell_step). Nothing
# here is a pass/fail test.
#
#   scripts/bench_sil.sh [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
build=${RTGEN_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja >/dev/null
cmake --build "$build" --parallel "$(nproc)" --target rtgen_sil_firmware_cell43_par rtgen_sil_cell_process \
  bench_sil_link bench_sil_cell_step >/dev/null
out=$(mktemp -d)
factors=()
for i in $(seq 1 "$runs"); do
  line=$(bash hil_sim/runner/sil_run.sh "$build" cell43_par hil_sim/cells/cell43.yaml 78 --parts 3 \
           --log "$out/run$i.jsonl" --quiet 2> "$out/err$i.txt" | grep '^SIL run')
  echo "$line"
  grep '^firmware:' "$out/err$i.txt" || true
  factors+=("$(sed -E 's/.*: ([0-9.]+)x real time.*/\1/' <<< "$line")")
done
printf '%s\n' "${factors[@]}" | sort -n | awk '{a[NR]=$1} END {printf "lock-step real-time factor over %d runs: best %.1fx, median %.1fx\n", NR, a[NR], a[int((NR+1)/2)]}'
RTGEN_SIL_BENCH_DOMAIN=79 "$build/bench/bench_sil_link" --benchmark_counters_tabular=true
"$build/bench/bench_sil_cell_step"
rm -rf "$out"
