#pragma once
// Openings that both styles place the same way: one door per room (into the space its
// `door_to` names, or else into the corridor it shares the longest wall with), and windows in
// the outer wall.

#include "sim/core/random.h"
#include "sim/scene/generator/generator_draws.h"
#include "sim/scene/generator/plan_builder.h"

namespace millimap {

// Gives every room of the layout one door drawn from `style`. Throws std::logic_error when a
// room has no wall long enough for a door (a bug in the style's layout, which tests catch).
void PlaceRoomDoors(PlanBuilder& builder, const DoorStyle& style, Random& rng);

// Up to `max_per_span` windows in each stretch of outer wall of space `space`, at least one
// where the wall is long enough when `at_least_one` is set.
void PlaceWindows(PlanBuilder& builder, int space, const GlazingStyle& style, int max_per_span,
                  bool at_least_one, Random& rng);

}  // namespace millimap
