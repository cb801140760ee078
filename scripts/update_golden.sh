#!/usr/bin/env bash
# Regenerates the expected files of the golden tests (tests/golden/cases.txt) on
# purpose, when a change of the emitted code is intended; review the result with
# `git diff tests/golden/expected` and commit it with the change.
#
#   scripts/update_golden.sh [CASE...]      (default: every case)
#
# Environment: RTGEN (default build/generator/rtgen, built if missing).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT"
RTGEN=${RTGEN:-$ROOT/build/generator/rtgen}
if [ ! -x "$RTGEN" ]; then
  cmake --build "$ROOT/build" --target rtgen
fi
CASES=("$@")
if [ ${#CASES[@]} -eq 0 ]; then
  mapfile -t CASES < <(awk '!/^#/ && NF > 1 { print $1 }' tests/golden/cases.txt)
fi
for name in "${CASES[@]}"; do
  args=$(awk -v name="$name" '!/^#/ && $1 == name { $1 = ""; print substr($0, 2) }' tests/golden/cases.txt)
  if [ -z "$args" ]; then
    echo "update_golden: no case '$name' in tests/golden/cases.txt" >&2
    exit 1
  fi
  out=tests/golden/expected/$name
  rm -rf "$out"
  mkdir -p "$out"
  # shellcheck disable=SC2086
  "$RTGEN" $args -o "$out" >/dev/null
  echo "update_golden: $name: $(find "$out" -type f | wc -l) files, $(du -sk "$out" | cut -f1) KiB"
done
git status --short tests/golden/expected
