#!/usr/bin/env bash
# Installs the dependencies, builds millimap with its tests, and runs the whole test suite.
# Usage: tools/test.sh [ctest arguments...], e.g. tools/test.sh -L unit
# Under CI (CI=true) warnings are errors and the build has no debug info. Each stage prints its
# wall time and the free disk.
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/build-settings.sh

millimap_stage install bash tools/install-deps.sh
source tools/build-settings.sh  # ccache may be new now
werror=OFF
build_type=()
if [ "${CI:-}" = "true" ]; then
  werror=ON
  # The same -O2 code without debug info: a torch unit compiles in two thirds of the time and
  # its object is a 45th of the size (upsampler_trainer.cpp: 20.4 s, 13 MB with -g; 14.0 s,
  # 0.29 MB without), which shortens the links and the disk the build needs.
  build_type=(-DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG")
fi
millimap_stage configure cmake -S . -B build -G Ninja -DMILLIMAP_WERROR=${werror} \
  "${build_type[@]}" "${millimap_cmake_args[@]}"
millimap_stage build cmake --build build
millimap_stage test ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
