#!/usr/bin/env bash
# The main job on a built tree (tools/demo.sh installs and builds, then runs it): generate an
# office building; simulate a robot run through its ground floor in smoke (visibility 5 m) and a
# clear-air survey of two surfaces of each class (configs/trajectory/survey_sample.yaml); map the
# radar and the lidar and score both over the region each could see; reconstruct with the
# shipped model; classify the surveyed surfaces with the shipped CNN onto the
# radar map; localise (amcl) on the radar map; run a smoke stress test; and write one HTML report.
# Usage: tools/main-job.sh [OUT_DIR] [--quick]   (default out/demo; --quick: shorter runs, for
# the e2e test). MILLIMAP_BIN names the folder of millimap (default build/tools).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="out/demo"
quick=0
for arg in "$@"; do
  case "$arg" in
    --quick) quick=1 ;;
    -*) echo "main-job.sh: unknown option $arg (expected --quick)" >&2; exit 2 ;;
    *) out="$arg" ;;
  esac
done
mm="${MILLIMAP_BIN:-$root/build/tools}/millimap"
if [ ! -x "$mm" ]; then
  echo "main-job.sh: $mm is not built (run tools/demo.sh, or set MILLIMAP_BIN)" >&2
  exit 2
fi
if [ "$quick" = 1 ]; then
  seconds=8 survey_max=1 trials=3 stress_vis=inf,1 stress_s=4
else
  seconds=30 survey_max=2 trials=20 stress_vis=inf,5,1 stress_s=20
fi
rm -rf "$out"
mkdir -p "$out"

$mm selfcheck
$mm scene generate --style office --floors 4 --seed 7 --out "$out/building"
floor="$out/building/floor_0.yaml"
$mm scene show --scene "$floor" --out "$out/floor_0_top.png"
$mm scene raster --scene "$floor" --resolution 0.1 --out "$out/truth.yaml"
$mm simulate --scene "$floor" --smoke visibility=5 --duration "$seconds" --seed 7 --out "$out/run"
$mm map --run "$out/run" --sensor radar --poses truth --out "$out/radar_map.yaml"
$mm map --run "$out/run" --sensor lidar --poses truth --out "$out/lidar_map.yaml"
echo "== radar map, over the region the radar could see (smoke does not reach the radar)"
$mm evaluate --run "$out/run" --sensor radar --map "$out/radar_map.yaml"
echo "== lidar map, over the region the lidar could see (visibility 5 m)"
$mm evaluate --run "$out/run" --sensor lidar --map "$out/lidar_map.yaml"

model="$root/models/pretrained/reconstruction"
model_flag=()
if [ -f "$model/model.yaml" ]; then
  echo "== the shipped reconstruction model on the radar map (true poses, as the maps above)"
  $mm reconstruct --run "$out/run" --model "$model" --poses truth --out "$out/reconstruction.yaml"
  $mm evaluate --run "$out/run" --sensor radar --map "$out/reconstruction.yaml"
  model_flag=(--model "$model")
else
  echo "== no reconstruction model in $model: raw radar only"
fi

echo "== surfaces classified by the shipped CNN on a survey of the same floor"
survey_config="$out/survey_trajectory.yaml"
sed "s/max_per_class: 2/max_per_class: $survey_max/" "$root/configs/trajectory/survey_sample.yaml" \
  > "$survey_config"
$mm simulate --trajectory "$survey_config" --scene "$floor" --seed 7 --out "$out/survey"
$mm classify eval --runs "$out/survey"
$mm classify map --run "$out/survey" --map "$out/radar_map.yaml" --out "$out/semantic_map.png"

echo "== amcl on the radar map, from random places on the route"
$mm localize --map "$out/radar_map.yaml" --run "$out/run" --trials "$trials" --frames 150 \
  --seed 7 --out "$out/localize"

echo "== smoke stress test on the same floor"
$mm stress --scene "$floor" --visibility "$stress_vis" --duration "$stress_s" --seed 7 \
  --out "$out/stress"

$mm report --out "$out/report" --title "millimap main job: office floor 0, seed 7" \
  --run "$out/run" "${model_flag[@]}" --semantic "$out/semantic_map.png" \
  --localize "$out/localize" --stress "$out/stress"
echo "Open $out/report/index.html in a browser: every figure and table of this run."
echo "Maps: $out/radar_map.png $out/lidar_map.png; semantic: $out/semantic_map.png;" \
  "truth: $out/truth.pgm; top view: $out/floor_0_top.png"
