#!/usr/bin/env bash
# Quick start, part 2: installs what is missing, builds, and runs every test
# through ctest (unit, module and golden tiers). The output ends with ctest's
# summary. Set GFXSIM_SANITIZE_TESTS=1 to also build with
# -fsanitize=address,undefined into build-asan/ and run the stress tests there.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
status=0
if [[ "${GFXSIM_SANITIZE_TESTS:-0}" == 1 ]]; then
  GFXSIM_BUILD_DIR=$root/build-asan "$root/scripts/build.sh" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DGFXSIM_SANITIZE=ON -DGFXSIM_BUILD_BENCH=OFF
  ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$root/build-asan" -L "unit|sanitize" -j "$(nproc)" --output-on-failure || status=$?
fi
ctest --test-dir "$root/build" -j "$(nproc)" --output-on-failure || status=$?
exit $status
