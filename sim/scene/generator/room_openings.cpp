#include "sim/scene/generator/room_openings.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace millimap {

void PlaceRoomDoors(PlanBuilder& builder, const DoorStyle& style, Random& rng) {
  const FloorLayout& layout = builder.layout();
  for (int room = 0; room < static_cast<int>(layout.spaces.size()); ++room) {
    const Space& space = layout.spaces[room];
    if (space.kind != SpaceKind::kRoom) continue;
    std::vector<int> candidates;
    if (space.door_to >= 0) {
      candidates = builder.SpansBetween(room, space.door_to);
    } else {
      for (int other = 0; other < static_cast<int>(layout.spaces.size()); ++other) {
        if (layout.spaces[other].kind != SpaceKind::kCorridor) continue;
        for (int s : builder.SpansBetween(room, other)) candidates.push_back(s);
      }
      std::stable_sort(candidates.begin(), candidates.end(), [&](int a, int b) {
        return builder.span(a).edge.Length() > builder.span(b).edge.Length();
      });
    }
    const Opening door = DrawDoor(rng, style);
    bool placed = false;
    for (int s : candidates) {
      if (builder.PlaceOpening(s, door, rng)) {
        placed = true;
        break;
      }
    }
    if (!placed) {
      throw std::logic_error("building generator: room " + std::to_string(room) + " " +
                             space.rect.ToString() + " has no wall for a door");
    }
  }
}

void PlaceWindows(PlanBuilder& builder, int space, const GlazingStyle& style, int max_per_span,
                  bool at_least_one, Random& rng) {
  for (int s : builder.SpansBetween(space, -1)) {
    const int count = rng.UniformInt(at_least_one ? 1 : 0, max_per_span);
    for (int i = 0; i < count; ++i) builder.PlaceOpening(s, DrawGlazing(rng, style), rng, 40, 60);
    at_least_one = false;
  }
}

}  // namespace millimap
