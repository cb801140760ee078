#!/usr/bin/env bash
# The whole test suite, from a fresh machine: install packages, build, run CTest.
#
#   scripts/test.sh                      build/, every test
#   scripts/test.sh --sanitize [all|ci]  under ASan + UBSan in build-sanitize/
#                                        (scripts/test_sanitize.sh; all by default)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
if [ "${1:-}" = "--sanitize" ]; then
  exec bash scripts/test_sanitize.sh "${2:-all}"
fi
bash scripts/build.sh
cd "${RTGEN_BUILD_DIR:-build}"
ctest --output-on-failure --parallel "$(nproc)" --timeout 600
