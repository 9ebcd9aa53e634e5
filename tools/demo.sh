#!/usr/bin/env bash
# Installs the dependencies, builds millimap and its Python module (build/python), and runs the
# main job (tools/main-job.sh) on the bundled defaults: a generated office floor simulated in
# smoke and surveyed, mapped, scored, classified, localised and stress-tested, then gathered into
# one HTML report. Outputs (maps as ROS YAML + PNG, the Recordings, the truth raster,
# out/demo/report/index.html) land in out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."

bash tools/install-deps.sh
cmake -S . -B build -G Ninja
cmake --build build --target millimap millimap-models millimap_python
tools/main-job.sh out/demo
