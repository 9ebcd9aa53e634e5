#!/usr/bin/env bash
# Builds millimap's unit tests with AddressSanitizer and UndefinedBehaviorSanitizer
# (build-asan/, -fno-sanitize-recover=all) and runs the unit tests there: any report fails the
# run. The libraries we link but do not build (libtorch, TBB, Embree, OpenCV) are not
# instrumented; what they need is in tools/sanitizers/, each entry with the library and why.
# Usage: tools/sanitize.sh [ctest arguments...]   (CI runs it after tools/test.sh)
set -euo pipefail
cd "$(dirname "$0")/.."

bash tools/install-deps.sh
cmake -S . -B build-asan -G Ninja -DMILLIMAP_SANITIZE=ON -DMILLIMAP_WERROR=ON
# Only the unit tests run here, so only they are built (not the programs or the e2e tests).
cmake --build build-asan --target unit_tests
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:suppressions=$PWD/tools/sanitizers/asan.supp"
export LSAN_OPTIONS="suppressions=$PWD/tools/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$PWD/tools/sanitizers/ubsan.supp"
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -L unit "$@"
