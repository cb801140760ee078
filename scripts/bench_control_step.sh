#!/usr/bin/env bash
# Control-step benchmark (issue 4): one 6-DOF computed-torque step on the PUMA 560,
# the generated model against Orocos KDL (bench/control_step.hpp); and one tick of
# a generated control law through its robot glue (bench/control_law.hpp: cell43's
# RAmoveToLH, model part + torque part).
#
#   bash scripts/bench_control_step.sh
#
# Builds bench_control_step (and the rtgen that generates the model) in build-bench/
# (Ninja; the model and both steps are compiled at -O2), then measures:
#   - ns per step: Google Benchmark, CPU time, median of 5 randomly interleaved
#     repetitions, both variants in the same run;
#   - instructions per step: callgrind on `bench_control_step --steps=N --variant=V`
#     and `bench_control_law --steps=N`, collecting only inside the step function
#     (--toggle-collect), divided by N;
#   - .text of the generated puma560_model.o: host `g++ -std=c++17 -O2 -c`, and
#     arm-none-eabi-g++ for a Cortex-M7 (-mcpu=cortex-m7 -mthumb -mfloat-abi=hard
#     -mfpu=fpv5-d16 -O2 -fno-exceptions -fno-rtti), when installed.
# Prints a markdown summary and writes it to build-bench/bench_control_step.md.
#
# Environment (all optional):
#   RTGEN_BENCH_BUILD_DIR  build directory (default build-bench)
#   RTGEN_BENCH_STEPS      steps per callgrind run (default 10000)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT"
BUILD=${RTGEN_BENCH_BUILD_DIR:-$ROOT/build-bench}
case $BUILD in /*) ;; *) BUILD=$ROOT/$BUILD ;; esac
STEPS=${RTGEN_BENCH_STEPS:-10000}
CXX=${CXX:-g++}
WORK=$BUILD/bench_control_step
EMBEDDED="-std=c++17 -O2 -fno-exceptions -fno-rtti -Wall -Wextra -Wpedantic -Wconversion -Werror"
CORTEX_M7="-mcpu=cortex-m7 -mthumb -mfloat-abi=hard -mfpu=fpv5-d16"

for tool in cmake ninja "$CXX" size valgrind callgrind_annotate python3; do
  command -v "$tool" >/dev/null || { echo "bench_control_step: '$tool' not found" >&2; exit 1; }
done

cmake -S . -B "$BUILD" -G Ninja >/dev/null
cmake --build "$BUILD" --target bench_control_step bench_control_law >/dev/null
BENCH=$BUILD/bench/bench_control_step
LAW_BENCH=$BUILD/bench/bench_control_law
mkdir -p "$WORK"

# Time: both variants, interleaved repetitions, JSON for the medians.
"$BENCH" --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true \
  --benchmark_report_aggregates_only=true --benchmark_format=json --benchmark_out="$WORK/time.json" \
  --benchmark_out_format=json >"$WORK/time.log"
read -r GEN_NS KDL_NS < <(python3 - "$WORK/time.json" <<'PY'
import json, sys
runs = json.load(open(sys.argv[1]))["benchmarks"]
median = {r["run_name"]: r["cpu_time"] for r in runs if r.get("aggregate_name") == "median"}
print(f'{median["BM_ControlStepGenerated"]:.0f} {median["BM_ControlStepKdl"]:.0f}')
PY
)
AGREEMENT=$(head -n 1 "$WORK/time.log")
"$LAW_BENCH" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true --benchmark_format=json \
  --benchmark_out="$WORK/law_time.json" --benchmark_out_format=json >"$WORK/law_time.log"
LAW_NS=$(python3 - "$WORK/law_time.json" <<'PY'
import json, sys
runs = json.load(open(sys.argv[1]))["benchmarks"]
print(f'{[r["cpu_time"] for r in runs if r.get("aggregate_name") == "median"][0]:.0f}')
PY
)

# Instructions: callgrind inside the step only.
instructions() {  # variant, toggle pattern[, program]
  valgrind --tool=callgrind --callgrind-out-file="$WORK/callgrind.$1" --toggle-collect="$2" \
    "${3:-$BENCH}" --steps="$STEPS" --variant="$1" >/dev/null 2>&1
  local total
  total=$(callgrind_annotate "$WORK/callgrind.$1" | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
  echo $((total / STEPS))
}
GEN_IR=$(instructions generated '*generated_control_step*')
KDL_IR=$(instructions kdl '*KdlControlStep::step*')
LAW_IR=$(instructions law '*generated_law_tick*' "$LAW_BENCH")

# Code size of the generated model.
MODEL=$(find "$BUILD" -path '*generated_models/puma560/puma560_model.cpp' | head -n 1)
text_of() { size "$1" | awk 'NR == 2 {print $1}'; }
# shellcheck disable=SC2086
"$CXX" $EMBEDDED -c "$MODEL" -o "$WORK/puma560_model.host.o"
HOST_TEXT=$(text_of "$WORK/puma560_model.host.o")
M7_TEXT="n/a (arm-none-eabi-g++ not installed)"
if command -v arm-none-eabi-g++ >/dev/null && command -v arm-none-eabi-size >/dev/null; then
  # shellcheck disable=SC2086
  arm-none-eabi-g++ $EMBEDDED $CORTEX_M7 -c "$MODEL" -o "$WORK/puma560_model.m7.o"
  M7_TEXT=$(arm-none-eabi-size "$WORK/puma560_model.m7.o" | awk 'NR == 2 {print $1}')
fi

SPEEDUP_NS=$(python3 -c "print(f'{$KDL_NS / $GEN_NS:.1f}')")
SPEEDUP_IR=$(python3 -c "print(f'{$KDL_IR / $GEN_IR:.1f}')")
{
  echo "## PUMA 560 computed-torque step ($(nproc) CPUs, load $(cut -d' ' -f1 /proc/loadavg))"
  echo
  echo "| variant | ns / step (CPU, median of 5) | instructions / step (callgrind) |"
  echo "|---|---|---|"
  echo "| generated model | $GEN_NS | $GEN_IR |"
  echo "| Orocos KDL | $KDL_NS | $KDL_IR |"
  echo "| ratio KDL / generated | ${SPEEDUP_NS}x | ${SPEEDUP_IR}x |"
  echo "| generated law tick (cell43 RAmoveToLH: model + torque part, robot glue) | $LAW_NS | $LAW_IR |"
  echo
  echo "puma560_model.o .text: host x86-64 -O2 $HOST_TEXT bytes; Cortex-M7 -O2 $M7_TEXT bytes."
  echo "$AGREEMENT"
} | tee "$WORK/../bench_control_step.md"
