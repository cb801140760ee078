#!/usr/bin/env bash
# golden_test.sh RTGEN SOURCE_DIR OUT_DIR CASE
#
# Runs the real rtgen binary on one case of tests/golden/cases.txt (from the
# repository root, as the expected files were made) into OUT_DIR/CASE and compares
# every generated file byte for byte with tests/golden/expected/CASE/. A missing,
# extra or differing file fails; the first differing file is shown as a unified
# diff. Nothing is masked: the banners hold the rtgen version and the inputs'
# paths, both fixed by the commit.
set -euo pipefail
RTGEN=$1
SRC=$2
OUT=$3
CASE=$4
EXPECTED=$SRC/tests/golden/expected/$CASE
ACTUAL=$OUT/$CASE
REGENERATE="scripts/update_golden.sh $CASE   (then review: git diff tests/golden/expected/$CASE)"

args=$(awk -v name="$CASE" '!/^#/ && $1 == name { $1 = ""; print substr($0, 2) }' "$SRC/tests/golden/cases.txt")
if [ -z "$args" ]; then
  echo "golden: no case '$CASE' in tests/golden/cases.txt" >&2
  exit 1
fi
rm -rf "$ACTUAL"
mkdir -p "$ACTUAL"
cd "$SRC"
# shellcheck disable=SC2086
if ! "$RTGEN" $args -o "$ACTUAL" >"$OUT/$CASE.log" 2>&1; then
  echo "golden $CASE: rtgen $args failed:" >&2
  cat "$OUT/$CASE.log" >&2
  exit 1
fi

list() { find "$1" -type f -printf '%P\n' | LC_ALL=C sort; }
failed=0
missing=$(LC_ALL=C comm -23 <(list "$EXPECTED") <(list "$ACTUAL"))
extra=$(LC_ALL=C comm -13 <(list "$EXPECTED") <(list "$ACTUAL"))
if [ -n "$missing" ]; then
  echo "golden $CASE: expected but not generated:" $missing
  failed=1
fi
if [ -n "$extra" ]; then
  echo "golden $CASE: generated but not expected:" $extra
  failed=1
fi
first=""
differing=0
for f in $(LC_ALL=C comm -12 <(list "$EXPECTED") <(list "$ACTUAL")); do
  if ! cmp -s "$EXPECTED/$f" "$ACTUAL/$f"; then
    differing=$((differing + 1))
    echo "golden $CASE: differs: $f"
    [ -n "$first" ] || first=$f
  fi
done
if [ -n "$first" ]; then
  echo "--- first difference (at most 40 lines):"
  diff -u "$EXPECTED/$first" "$ACTUAL/$first" | head -n 40 || true
fi
if [ "$failed" -ne 0 ] || [ "$differing" -ne 0 ]; then
  echo "golden $CASE: FAILED ($differing differing files); the output is in $ACTUAL"
  echo "If the change of the output is intended, regenerate and review:"
  echo "  $REGENERATE"
  exit 1
fi
echo "golden $CASE: $(list "$EXPECTED" | wc -l) files identical"
