#!/usr/bin/env bash
# Trains the reconstruction cGAN at scale (issue 24): randomised robot runs on many generated
# floors of both styles and the two real plans, map patches with few augmented copies, training
# on a time budget, and the held-out scores against the raw radar grid.
#   tools/train-reconstruction.sh OUT [--quick] [--minutes M] [--config FILE] [--target T]
#                                 [--poses truth|odom] [--truth-region radar|whole]
#                                 [--lidar-region radar-fov|whole|radar]
# Writes OUT/scenes, OUT/runs/<floor>_<seed>, OUT/dataset, OUT/features (the perceptual loss's
# feature network, trained on the set), OUT/model (its model.yaml holds the validation IoU after
# every epoch), OUT/heldout.csv (each held-out floor: occupied IoU and F at 0.1 m of the raw
# radar grid and of the reconstruction, against the lidar map and against the scene's truth over
# the region the radar could see) and OUT/bench.json. --quick: two short runs and a minute of
# training. --poses: the poses the maps are built with, for training and held-out scoring alike
# (default truth: the accurate poses milliMap's lidar SLAM gave its maps, and the main job's;
# with odometry, the truth target lies off the drifted maps it is paired with). --truth-region:
# the dataset's truth images, the target of --target truth (default radar: what each run's radar
# could see of the plan, the region the held-out maps are scored over against the truth; whole:
# the plan's raster, walls at full thickness and rooms never seen; mapping/dataset/README.md).
# --lidar-region: the lidar target (default radar-fov: the lidar map within the radar's field of
# view, 6 m and +-60 degrees, so the model is not taught the walls the radar never faced; whole:
# all of it; radar: only the cells the radar's rays reached first).
#
# Training floors: floors 0 and 1 of offices (seeds 101-110) and of rooms buildings (seeds
# 201-210), 40 floors, and the two real plans (small house, Willow Garage). Held out, never
# trained on: floor 2 of office 101 and of rooms 201 (unseen floors of trained buildings), and
# floor 0 of office 301 and of rooms 401 (unseen buildings).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
usage="tools/train-reconstruction.sh OUT [--quick] [--minutes M] [--config FILE] [--target T]"
usage="$usage [--poses truth|odom] [--truth-region radar|whole] [--lidar-region R]"
out=${1:?usage: $usage}
shift
quick=0
minutes=40
config="$here/configs/train/at-scale.yaml"
target=lidar
poses=truth
truth_region=radar
lidar_region=radar-fov
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --minutes) minutes=$2; shift ;;
    --config) config=$2; shift ;;
    --target) target=$2; shift ;;
    --poses) poses=$2; shift ;;
    --truth-region) truth_region=$2; shift ;;
    --lidar-region) lidar_region=$2; shift ;;
    *) echo "train-reconstruction: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
mm="${MILLIMAP:-$here/build/tools/millimap}"
randomise="$here/configs/randomisation/radarhd.yaml"
mkdir -p "$out/scenes" "$out/runs"
# shellcheck source=tools/generated-scene.sh
. "$here/tools/generated-scene.sh"

scene() {  # NAME: the scene file of office_s<seed>_f<floor>, rooms_..., small_house or willow
  local name=$1
  case "$name" in
    office*|rooms*) generated_scene "$name" 3 ;;
    small_house)
      [ -f "$out/scenes/small_house.yaml" ] ||
        "$mm" -q scene import --map "$here/scenes/maps/small_house.yaml" \
          --construction timber_stud_wall --out "$out/scenes/small_house.yaml"
      echo "$out/scenes/small_house.yaml" ;;
    willow)
      [ -f "$out/scenes/willow.yaml" ] ||
        "$mm" -q scene import --map "$here/scenes/maps/willow-full.yaml" \
          --out "$out/scenes/willow.yaml"
      echo "$out/scenes/willow.yaml" ;;
  esac
}

run() {  # NAME SEED SECONDS: one randomised robot run, kept when already complete
  local dir="$out/runs/$1_$2"
  if ! grep -qs '^complete: true' "$dir/recording.yaml"; then
    "$mm" -q simulate --scene "$(scene "$1")" --randomise "$randomise" --duration "$3" \
      --seed "$2" --threads 2 --out "$dir" --force
  fi
  echo "$dir"
}

start=$(date +%s)
train=() heldout=()
seed=1
if [ "$quick" = 1 ]; then
  train+=("$(run office_s101_f0 1 8)")
  heldout+=("$(run office_s301_f0 2 6)")
  minutes=1
else
  for b in 101 102 103 104 105 106 107 108 109 110; do
    for f in 0 1; do
      train+=("$(run "office_s${b}_f$f" $seed 90)"); seed=$((seed + 1))
      train+=("$(run "rooms_s$((b + 100))_f$f" $seed 90)"); seed=$((seed + 1))
    done
  done
  train+=("$(run small_house $seed 180)" "$(run willow $((seed + 1)) 180)")
  for name in office_s101_f2 rooms_s201_f2 office_s301_f0 rooms_s401_f0; do
    heldout+=("$(run $name 900 60)")
  done
fi
echo "train-reconstruction: ${#train[@]} training and ${#heldout[@]} held-out runs simulated" \
  "in $(( $(date +%s) - start )) s"
[ -f "$out/dataset/manifest.csv" ] ||
  "$mm" -q dataset --runs "${train[@]}" --out "$out/dataset" --augment 2 --threads 2 \
    --poses "$poses" --truth-region "$truth_region" --lidar-region "$lidar_region"
echo "train-reconstruction: dataset written after $(( $(date +%s) - start )) s"
# The perceptual loss's feature network, trained on this set's maps (configs/train/features.yaml).
[ -f "$out/features/model.yaml" ] ||
  "$mm" train-features --data "$out/dataset" --out "$out/features"
[ -f "$out/model/model.yaml" ] ||
  "$mm" train --data "$out/dataset" --config "$config" --target "$target" --out "$out/model" \
    --feature-network "$out/features" --max-minutes "$minutes"
echo "train-reconstruction: trained after $(( $(date +%s) - start )) s"

score() {  # MAP ARGS...: occupied IoU and F-score at 0.1 m of MAP scored by `evaluate ARGS`
  local map=$1
  shift
  "$mm" evaluate --map "$map" "$@" --json |
    python3 -c "import json, sys
d = [json.loads(l) for l in sys.stdin if l.startswith('{')][-1]
print(f\"{d['iou_occupied']:.4f},{d['fscore'][0]['fscore']:.4f}\")"
}
echo "floor,radar_iou_lidar,radar_f_lidar,model_iou_lidar,model_f_lidar,radar_iou_truth,radar_f_truth,model_iou_truth,model_f_truth" \
  > "$out/heldout.csv"
for dir in "${heldout[@]}"; do
  name=$(basename "$dir")
  "$mm" -q reconstruct --run "$dir" --model "$out/model" --poses "$poses" \
    --out "$out/heldout/$name/rec.yaml" --radar-out "$out/heldout/$name/radar.yaml"
  "$mm" -q map --run "$dir" --sensor lidar --poses "$poses" --out "$out/heldout/$name/lidar.yaml"
  row="$name"
  for map in radar rec; do  # against the lidar map
    row="$row,$(score "$out/heldout/$name/$map.yaml" --truth "$out/heldout/$name/lidar.yaml")"
  done
  for map in radar rec; do  # against the scene's truth over the region the radar could see
    row="$row,$(score "$out/heldout/$name/$map.yaml" --run "$dir" --sensor radar)"
  done
  echo "$row" >> "$out/heldout.csv"
done
column -s, -t < "$out/heldout.csv"
"$mm" bench reconstruct --model "$out/model" --json > "$out/bench.json"
cat "$out/bench.json"
echo "train-reconstruction: done in $(( $(date +%s) - start )) s"
