#include "sim/scene/generator/shared_edges.h"

#include <gtest/gtest.h>

namespace millimap {
namespace {

// Interior [0, 400] x [0, 300]: a corridor along the south (y 0..100) under two rooms
// (x 0..150 and 150..400). Edges, by hand:
//   vertical x=0: corridor | outside (0..100), room 1 (100..300); x=150: room 1 | room 2;
//   x=400: corridor (0..100), room 2 (100..300);
//   horizontal y=0: corridor; y=100: corridor | room 1 (0..150), corridor | room 2 (150..400);
//   y=300: room 1, room 2.
FloorLayout ThreeSpaces() {
  FloorLayout layout;
  layout.interior = {0, 0, 400, 300};
  layout.Add(SpaceKind::kCorridor, {0, 0, 400, 100});
  layout.Add(SpaceKind::kRoom, {0, 100, 150, 300}, 0);
  layout.Add(SpaceKind::kRoom, {150, 100, 400, 300}, 0);
  return layout;
}

TEST(SharedEdges, SplitsLinesWhereTheNeighboursChange) {
  const std::vector<SharedEdge> edges = ExtractSharedEdges(ThreeSpaces());
  ASSERT_EQ(edges.size(), 10u);
  // x = 150: room 1 below (west), room 2 above (east), y 100..300.
  const SharedEdge& middle = edges[2];
  EXPECT_TRUE(middle.vertical);
  EXPECT_EQ(middle.at, 150);
  EXPECT_EQ(middle.lo, 100);
  EXPECT_EQ(middle.hi, 300);
  EXPECT_EQ(middle.below, 1);
  EXPECT_EQ(middle.above, 2);
  EXPECT_EQ(middle.Other(1), 2);
  // y = 100 splits at x = 150 into corridor|room 1 and corridor|room 2.
  int corridor_edges = 0;
  for (const SharedEdge& e : edges) {
    if (!e.vertical && e.at == 100) {
      EXPECT_EQ(e.below, 0);
      EXPECT_EQ(e.Length(), e.above == 1 ? 150 : 250);
      ++corridor_edges;
    }
  }
  EXPECT_EQ(corridor_edges, 2);
  // Edges to the outside: 2 + 2 on the short walls, 1 south, 2 north.
  int outside = 0, perimeter = 0;
  for (const SharedEdge& e : edges) {
    if (e.below < 0 || e.above < 0) ++outside, perimeter += e.Length();
  }
  EXPECT_EQ(outside, 7);
  EXPECT_EQ(perimeter, 2 * (400 + 300));
}

TEST(SharedEdges, CheckTilingFindsOverlapsGapsAndStrays) {
  FloorLayout layout = ThreeSpaces();
  EXPECT_EQ(CheckTiling(layout), "");
  FloorLayout gap = layout;
  gap.spaces[2].rect.x0 = 160;
  EXPECT_NE(CheckTiling(gap).find("cover"), std::string::npos);
  FloorLayout overlap = layout;
  overlap.spaces[1].rect.x1 = 160;
  EXPECT_NE(CheckTiling(overlap).find("overlap"), std::string::npos);
  FloorLayout stray = layout;
  stray.spaces[0].rect.x1 = 410;
  EXPECT_NE(CheckTiling(stray).find("leaves"), std::string::npos);
}

}  // namespace
}  // namespace millimap
