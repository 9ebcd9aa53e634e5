#!/usr/bin/env bash
# Installs the dependencies, builds millimap, and runs the main job on the bundled defaults.
# Outputs land in out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."

bash tools/install-deps.sh
cmake -S . -B build -G Ninja
cmake --build build --target millimap
mm=build/tools/millimap
$mm --help
$mm selfcheck
