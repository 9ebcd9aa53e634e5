#include "sim/scene/generator/generator_draws.h"

#include <algorithm>

#include "sim/scene/generator/floor_layout.h"

namespace millimap {

int DrawCm(Random& rng, int lo_cm, int hi_cm, int step_cm) {
  const int steps = (hi_cm - lo_cm) / step_cm;
  return lo_cm + step_cm * rng.UniformInt(0, std::max(0, steps));
}

std::vector<int> PartitionLength(Random& rng, int lo, int hi, int min_cm, int max_cm) {
  const int length = hi - lo;
  const int n_min = std::max(1, (length + max_cm - 1) / max_cm);
  const int n_max = std::max(1, length / min_cm);
  const int n = n_min > n_max ? n_max : rng.UniformInt(n_min, n_max);
  const int base = std::min(min_cm, length / n);
  std::vector<int> widths(n, base);
  int rest = length - base * n;
  while (rest > 0) {
    // Grow a random piece that is still under max_cm (any piece once all are full).
    int candidates = 0;
    for (int w : widths) candidates += w < max_cm ? 1 : 0;
    int pick = rng.UniformInt(0, (candidates > 0 ? candidates : n) - 1);
    int index = 0;
    if (candidates > 0) {
      for (index = 0; index < n; ++index) {
        if (widths[index] < max_cm && pick-- == 0) break;
      }
    } else {
      index = pick;
    }
    const int room = candidates > 0 ? max_cm - widths[index] : rest;
    const int step = std::min({rest, 10, room});
    widths[index] += step;
    rest -= step;
  }
  std::vector<int> breaks = {lo};
  for (int w : widths) breaks.push_back(breaks.back() + w);
  return breaks;
}

Opening DrawDoor(Random& rng, const DoorStyle& style) {
  Opening door;
  door.kind = OpeningKind::kDoor;
  door.width = Metres(DrawCm(rng, style.min_width_cm, style.max_width_cm, 2));
  door.height = Metres(style.height_cm);
  door.sill = 0;
  door.panel_thickness = 0.04;
  const double u = rng.Uniform();  // one draw picks the variant
  door.construction = u < style.p_solid                   ? style.solid
                      : u < style.p_solid + style.p_fire ? style.fire
                                                          : style.hollow;
  door.open = rng.Bernoulli(style.p_open);
  return door;
}

Opening DrawGlazing(Random& rng, const GlazingStyle& style) {
  Opening pane;
  pane.kind = style.kind;
  pane.width = Metres(DrawCm(rng, style.min_width_cm, style.max_width_cm, 2));
  pane.sill = Metres(style.sill_cm);
  pane.height = Metres(style.height_cm);
  pane.panel_thickness = style.panel_thickness_m;
  pane.construction = style.construction;
  return pane;
}

Opening MakeLiftDoor(int width_cm, const std::string& construction) {
  Opening door;
  door.kind = OpeningKind::kLift;
  door.width = Metres(width_cm);
  door.height = 2.1;
  door.panel_thickness = 0.05;
  door.construction = construction;
  door.open = false;
  return door;
}

}  // namespace millimap
