#!/usr/bin/env bash
# Runs each libFuzzer target for SECONDS (default 300) with ASan+UBSan, in
# build-fuzz/ (clang-14). New corpus entries land in build-fuzz/corpus/<target>;
# crashes in build-fuzz/artifacts/. Seeds: tests/fuzz/corpus/* and plans/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-300}
bash scripts/setup.sh
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DRTGEN_FUZZ=ON >/dev/null
cmake --build build-fuzz --target plan_parser_fuzz spec_loader_fuzz trace_reader_fuzz cell_layout_fuzz
mkdir -p build-fuzz/artifacts
for target in plan_parser spec_loader trace_reader cell_layout; do
  corpus=build-fuzz/corpus/$target
  mkdir -p "$corpus"
  seeds=tests/fuzz/corpus/plan
  [ "$target" = spec_loader ] && seeds=tests/fuzz/corpus/spec
  [ "$target" = trace_reader ] && seeds=tests/fuzz/corpus/trace
  extra=plans
  [ "$target" = cell_layout ] && seeds=tests/fuzz/corpus/cell extra=hil_sim/cells
  echo "fuzzing $target for ${seconds}s"
  "build-fuzz/tests/${target}_fuzz" "$corpus" "$seeds" "$extra" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -max_len=65536 \
    -artifact_prefix=build-fuzz/artifacts/ -print_final_stats=1 2>&1 | tail -n 12
done
