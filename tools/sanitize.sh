#!/usr/bin/env bash
# Builds millimap's unit tests with AddressSanitizer and UndefinedBehaviorSanitizer
# (build-asan/, -fno-sanitize-recover=all) and runs the unit tests there: any report fails the
# run. The unit tests that link libtorch (tests/models but models/features) run in tools/test.sh
# only. The libraries we link but do not build (libtorch, TBB, Embree, OpenCV) are not
# instrumented; what they need is in tools/sanitizers/, each entry with the library and why.
# Usage: tools/sanitize.sh [ctest arguments...]   (CI runs it after tools/test.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/build-settings.sh

millimap_stage install bash tools/install-deps.sh
source tools/build-settings.sh  # ccache may be new now
millimap_stage configure cmake -S . -B build-asan -G Ninja -DMILLIMAP_SANITIZE=ON \
  -DMILLIMAP_WERROR=ON "${millimap_cmake_args[@]}"
# Only the unit tests run here, so only they are built (not the programs or the e2e tests), and
# of those the ones that do not link libtorch (tests/CMakeLists.txt: sanitized_tests).
millimap_stage build cmake --build build-asan --target sanitized_tests
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:suppressions=$PWD/tools/sanitizers/asan.supp"
export LSAN_OPTIONS="suppressions=$PWD/tools/sanitizers/lsan.supp:print_suppressions=0"
ubsan_suppressions="$PWD/tools/sanitizers/ubsan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=${ubsan_suppressions}"
millimap_stage test ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -L unit "$@"
