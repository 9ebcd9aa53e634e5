#!/usr/bin/env bash
# Radar fidelity statistics (issue 4) over generated buildings and the two real floor plans in
# scenes/maps: simulates a robot run with both sensors on each floor, then prints
# `millimap radar stats` (points per frame, ghost fractions, lidar/radar point ratio) per run.
# Usage: tools/radar-fidelity.sh [OUT_DIR] [DURATION_S]   (defaults: out/fidelity, 60)
# Expects a built millimap (tools/demo.sh or tools/test.sh builds it).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/fidelity}
duration=${2:-60}
mm=build/tools/millimap
maps=scenes/maps
mkdir -p "$out"

$mm scene generate --style office --floors 1 --seed 7 --out "$out/office"
$mm scene generate --style rooms --floors 1 --seed 7 --out "$out/rooms"
$mm scene import --map "$maps/willow-full.yaml" --out "$out/willow.yaml"
$mm scene import --map "$maps/small_house.yaml" --out "$out/small_house.yaml"

for name in office rooms willow small_house; do
  scene="$out/$name.yaml"
  [ -d "$out/$name" ] && scene="$out/$name/floor_0.yaml"
  $mm --quiet simulate --scene "$scene" --duration "$duration" --seed 1 --force \
    --out "$out/run_$name"
  echo "== $name"
  $mm radar stats --run "$out/run_$name" --json | tee "$out/stats_$name.json"
done
