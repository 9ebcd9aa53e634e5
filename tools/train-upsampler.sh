#!/usr/bin/env bash
# Reproduces models/pretrained/upsampler: RadarHD-like runs simulated with domain randomisation,
# RadarHD-layout pairs, and the upsampler trained on them alone (no real data).
#   tools/train-upsampler.sh OUT [--quick] [--minutes M]
# Writes OUT/scenes, OUT/runs/<name>, OUT/dataset (train: the training floors; test: held-out
# floors of buildings never trained on), OUT/model, OUT/stats.md (the simulated statistics
# against RadarHD's real ones), and the model's scores on the held-out floors beside the raw
# radar images' (OUT/scores_model.json, OUT/scores_radar.json; OUT/scores for `report
# --upsampling`) and its speed (OUT/bench.json). --quick: two short runs and a minute of training.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
out=${1:?usage: tools/train-upsampler.sh OUT [--quick] [--minutes M]}
shift
quick=0
minutes=55
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --minutes) minutes=$2; shift ;;
    *) echo "train-upsampler: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
mm="${MILLIMAP:-$here/build/tools/millimap}"
configs="$here/configs"
mkdir -p "$out/scenes" "$out/runs"
# shellcheck source=tools/generated-scene.sh
. "$here/tools/generated-scene.sh"

# Buildings: generated offices and rooms (several seeds, two floors of each office) and the two
# real plans, the Willow Garage office with plasterboard and with block walls.
scene() {  # NAME: the scene file of a named building floor, made on first use
  local name=$1 file
  case "$name" in
    office*|rooms*) file=$(generated_scene "$name" 2) ;;
    willow_stud) file="$out/scenes/willow_stud.yaml"
      [ -f "$file" ] || "$mm" -q scene import --map "$here/scenes/maps/willow-full.yaml" \
        --construction stud_wall --out "$file" ;;
    willow_block) file="$out/scenes/willow_block.yaml"
      [ -f "$file" ] || "$mm" -q scene import --map "$here/scenes/maps/willow-full.yaml" \
        --out "$file" ;;
    small_house) file="$out/scenes/small_house.yaml"
      [ -f "$file" ] || "$mm" -q scene import --map "$here/scenes/maps/small_house.yaml" \
        --construction timber_stud_wall --out "$file" ;;
  esac
  echo "$file"
}

run() {  # NAME SEED SECONDS: one randomised run, kept when already complete
  local name=$1 seed=$2 seconds=$3 dir="$out/runs/$1_$2"
  if ! grep -qs '^complete: true' "$dir/recording.yaml"; then
    "$mm" -q simulate --scene "$(scene "$name")" --radar "$configs/radar/radarhd.yaml" \
      --lidar "$configs/lidar/radarhd.yaml" --randomise "$configs/randomisation/radarhd.yaml" \
      --duration "$seconds" --seed "$seed" --threads 2 --out "$dir" --force
  fi
  echo "$dir"
}

start=$(date +%s)
train=() test=()
if [ "$quick" = 1 ]; then
  train+=("$(run office_s11_f0 1 6)")
  test+=("$(run office_s31_f0 2 4)")
  minutes=1
else
  for spec in office_s11_f0:1 office_s11_f1:2 office_s12_f0:3 office_s12_f1:4 \
              office_s13_f0:5 rooms_s21_f0:6 rooms_s22_f0:7 small_house:8 \
              willow_stud:9 willow_block:10 willow_stud:11; do
    train+=("$(run "${spec%%:*}" "${spec##*:}" 60)")
  done
  test+=("$(run office_s31_f0 101 30)" "$(run rooms_s41_f0 102 30)")
fi
echo "train-upsampler: runs simulated in $(( $(date +%s) - start )) s"
"$mm" -q dataset --format radarhd --runs "${train[@]}" --test-runs "${test[@]}" \
  --out "$out/dataset"
"$mm" dataset --stats "$out/dataset" > "$out/stats.md"
cat "$out/stats.md"
"$mm" train --data "$out/dataset" --out "$out/model" --max-minutes "$minutes"
rm -rf "$out/pred"
"$mm" -q upsample --model "$out/model" --radar "$out/dataset/test/radar" --out "$out/pred"
"$mm" evaluate --polar "$out/pred" --truth "$out/dataset/test/lidar" --out "$out/scores" \
  --json > "$out/scores_model.json"
"$mm" evaluate --polar "$out/dataset/test/radar" --truth "$out/dataset/test/lidar" --json \
  > "$out/scores_radar.json"
"$mm" bench upsample --model "$out/model" --json > "$out/bench.json"
for f in scores_model scores_radar; do
  python3 -c "import json, sys
d = json.load(open(sys.argv[1])); d.pop('frames'); print(sys.argv[2], d)" \
    "$out/$f.json" "$f"
done
cat "$out/bench.json"
echo "train-upsampler: done in $(( $(date +%s) - start )) s"
