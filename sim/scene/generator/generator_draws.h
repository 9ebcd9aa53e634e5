#pragma once
// Random draws shared by the building styles, all from millimap::Random so the bytes are the same
// on every platform: lengths in whole centimetres, partitions of a length into rooms, and the
// panels (doors, panes, windows) a style fills its openings with.

#include <string>
#include <vector>

#include "sim/core/random.h"
#include "sim/scene/model/floor_plan.h"

namespace millimap {

// A whole number of centimetres, uniform in [lo_cm, hi_cm] (inclusive), rounded to `step_cm`.
int DrawCm(Random& rng, int lo_cm, int hi_cm, int step_cm = 1);

// Splits [lo, hi] (cm) into pieces between min_cm and max_cm long (when the length allows;
// else as close as it can) and returns the n + 1 breakpoints, lo first and hi last. The count is
// uniform over the feasible counts; the lengths spread at random in 10 cm steps.
std::vector<int> PartitionLength(Random& rng, int lo, int hi, int min_cm, int max_cm);

// How a building's doors look; each door draws from it.
struct DoorStyle {
  double p_solid = 0.5;  // probability that a door is `solid`
  double p_fire = 0.0;   // probability that it is `fire` (else `hollow`); p_solid + p_fire <= 1
  std::string hollow = "hollow_wood_door";  // constructions of the three variants
  std::string solid = "solid_wood_door";
  std::string fire = "fire_door_fd60";
  double p_open = 0.5;   // probability that a door stands open (no leaf in the hole)
  int min_width_cm = 80;
  int max_width_cm = 90;
  int height_cm = 210;
};
Opening DrawDoor(Random& rng, const DoorStyle& style);

// Glazing: a pane in an interior wall (kGlass) or a window in the outer wall (kWindow).
struct GlazingStyle {
  OpeningKind kind = OpeningKind::kGlass;
  std::string construction = "glass_6mm";
  double panel_thickness_m = 0.006;
  int min_width_cm = 80;
  int max_width_cm = 150;
  int sill_cm = 90;
  int height_cm = 120;
};
Opening DrawGlazing(Random& rng, const GlazingStyle& style);

// A steel lift door, closed.
Opening MakeLiftDoor(int width_cm, const std::string& construction = "steel_lift_door");

}  // namespace millimap
