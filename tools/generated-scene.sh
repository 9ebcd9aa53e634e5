# Sourced by the training scripts (tools/train-*.sh): generated_scene NAME FLOORS prints the
# scene file of NAME = <style>_s<seed>_f<floor> (office_s11_f0: floor 0 of office seed 11),
# generating that building, with FLOORS floors, into $out/scenes on first use. Needs $mm (the
# millimap binary) and $out.
generated_scene() {
  local name=$1 floors=$2 style rest seed floor
  style=${name%%_*}
  rest=${name#*_s}
  seed=${rest%%_*}
  floor=${rest#*_f}
  [ -d "$out/scenes/${style}_s$seed" ] ||
    "$mm" -q scene generate --style "$style" --floors "$floors" --seed "$seed" \
      --out "$out/scenes/${style}_s$seed" >&2
  echo "$out/scenes/${style}_s$seed/floor_$floor.yaml"
}
