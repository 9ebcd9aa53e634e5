#!/usr/bin/env bash
# Installs the dependencies, builds millimap with its tests, and runs the whole test suite.
# Usage: tools/test.sh [ctest arguments...], e.g. tools/test.sh -L unit
# Under CI (CI=true) warnings are errors.
set -euo pipefail
cd "$(dirname "$0")/.."

bash tools/install-deps.sh
werror=OFF
if [ "${CI:-}" = "true" ]; then werror=ON; fi
cmake -S . -B build -G Ninja -DMILLIMAP_WERROR=${werror}
cmake --build build
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
