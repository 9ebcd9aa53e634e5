#include "sim/scene/generator/furniture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "sim/scene/generator/generator_draws.h"

namespace millimap {
namespace {

// A 4 m x 3 m room north of a corridor, with a 90 cm door in the wall between them. Over many
// seeds, every box lies inside the room's walls (10 cm stud, 30 cm outer: inset 17 cm), keeps
// 110 cm clear in front of the doorway, and keeps 50 cm from the other boxes.
TEST(Furniture, BoxesStayInsideTheRoomAndClearOfTheDoor) {
  FloorLayout layout;
  layout.interior = {0, 0, 400, 400};
  layout.Add(SpaceKind::kCorridor, {0, 0, 400, 100});
  const int room = layout.Add(SpaceKind::kRoom, {0, 100, 400, 400}, 0);
  FurnitureStyle style;
  style.min_items = 3;
  style.max_items = 6;
  style.kinds = {{60, 160, 40, 80, 70, 200, "chipboard_furniture"}};
  int boxes = 0;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    Random rng(seed);
    PlanBuilder builder(layout, 2.7);
    builder.AddOuterWall({"concrete_wall", 30});
    builder.AddInteriorWalls([](int, int) { return WallSpec{"stud_wall", 10}; });
    Opening door;
    door.width = 0.9;
    ASSERT_TRUE(builder.PlaceOpening(builder.SpansBetween(room, 0)[0], door, rng));
    const PlacedOpening& placed = builder.openings().back();
    const double door_lo = Metres(placed.centre_cm - placed.width_cm / 2 - 30);
    const double door_hi = Metres(placed.centre_cm + placed.width_cm / 2 + 30);
    PlaceFurniture(builder, room, style, rng);
    const std::vector<FloorObject>& objects = builder.plan().objects;
    std::vector<std::array<double, 4>> bounds;
    for (const FloorObject& box : objects) {
      double lx = 1e9, ly = 1e9, hx = -1e9, hy = -1e9;
      for (const Eigen::Vector2d& v : box.footprint) {
        lx = std::min(lx, v.x()), ly = std::min(ly, v.y()), hx = std::max(hx, v.x()),
        hy = std::max(hy, v.y());
      }
      EXPECT_GE(lx, 0.17 - 1e-9);
      EXPECT_LE(hx, 4.0 - 0.17 + 1e-9);
      EXPECT_GE(ly, 1.0 + 0.17 - 1e-9);
      EXPECT_LE(hy, 4.0 - 0.17 + 1e-9);
      const bool in_door_zone = ly < 1.0 + 1.1 && hx > door_lo && lx < door_hi;
      EXPECT_FALSE(in_door_zone) << "seed " << seed;
      for (const auto& b : bounds) {
        const bool near = lx < b[2] + 0.5 && b[0] < hx + 0.5 && ly < b[3] + 0.5 && b[1] < hy + 0.5;
        EXPECT_FALSE(near) << "seed " << seed;
      }
      bounds.push_back({lx, ly, hx, hy});
    }
    boxes += static_cast<int>(objects.size());
  }
  EXPECT_GT(boxes, 200);  // the room has space for several boxes on most seeds
}

}  // namespace
}  // namespace millimap
