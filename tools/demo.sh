#!/usr/bin/env bash
# Installs the dependencies, builds millimap, and runs the main job on the bundled defaults:
# generate an office building, simulate a robot run through its ground floor in smoke
# (visibility 5 m), map the radar and the lidar, and evaluate both maps against the floor-plan
# truth; then survey two surfaces of each class (configs/trajectory/survey_sample.yaml) and draw
# the shipped surface classifier's classes on the radar map (the semantic map). Outputs (maps as
# ROS YAML + PNG, the Recordings, the truth raster) land in out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."

bash tools/install-deps.sh
cmake -S . -B build -G Ninja
cmake --build build --target millimap millimap-models
mm=build/tools/millimap
out=out/demo
rm -rf "$out"
mkdir -p "$out"

$mm selfcheck
$mm scene generate --style office --floors 4 --seed 7 --out "$out/building"
floor="$out/building/floor_0.yaml"
$mm scene show --scene "$floor" --out "$out/floor_0_top.png"
$mm scene raster --scene "$floor" --resolution 0.1 --out "$out/truth.yaml"
$mm simulate --scene "$floor" --smoke visibility=5 --duration 30 --seed 7 --out "$out/run"
$mm map --run "$out/run" --sensor radar --poses truth --out "$out/radar_map.yaml"
$mm map --run "$out/run" --sensor lidar --poses truth --out "$out/lidar_map.yaml"
echo "== radar map against the floor plan (smoke does not reach the radar)"
$mm evaluate --map "$out/radar_map.yaml" --truth "$out/truth.yaml"
echo "== lidar map against the floor plan (visibility 5 m)"
$mm evaluate --map "$out/lidar_map.yaml" --truth "$out/truth.yaml"
echo "== surfaces classified by the shipped CNN on a survey of the same floor (2 stops a class)"
$mm simulate --trajectory configs/trajectory/survey_sample.yaml --scene "$floor" --seed 7 \
  --out "$out/survey"
$mm classify eval --runs "$out/survey"
$mm classify map --run "$out/survey" --map "$out/radar_map.yaml" --out "$out/semantic_map.png"
echo "Maps: $out/radar_map.png $out/lidar_map.png;" \
  "semantic: $out/semantic_map.png; truth: $out/truth.pgm; top view: $out/floor_0_top.png"
