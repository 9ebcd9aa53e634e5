#include "sim/scene/generator/generator_draws.h"

#include <gtest/gtest.h>

namespace millimap {
namespace {

TEST(GeneratorDraws, DrawCmStaysInRangeOnItsSteps) {
  Random rng(1);
  bool saw_lo = false, saw_hi = false;
  for (int i = 0; i < 2000; ++i) {
    const int v = DrawCm(rng, 160, 240, 10);
    ASSERT_GE(v, 160);
    ASSERT_LE(v, 240);
    ASSERT_EQ(v % 10, 0);
    saw_lo |= v == 160, saw_hi |= v == 240;
  }
  EXPECT_TRUE(saw_lo && saw_hi);  // both ends are reachable (9 values, 2000 draws)
}

TEST(GeneratorDraws, PartitionCoversTheLengthWithPiecesInBounds) {
  Random rng(2);
  for (int trial = 0; trial < 500; ++trial) {
    const int lo = rng.UniformInt(-500, 500);
    const int length = rng.UniformInt(600, 3000);
    const std::vector<int> breaks = PartitionLength(rng, lo, lo + length, 240, 400);
    ASSERT_EQ(breaks.front(), lo);
    ASSERT_EQ(breaks.back(), lo + length);
    for (size_t i = 0; i + 1 < breaks.size(); ++i) {
      ASSERT_GE(breaks[i + 1] - breaks[i], 240);
      ASSERT_LE(breaks[i + 1] - breaks[i], 400);
    }
  }
}

TEST(GeneratorDraws, PartitionOfATooShortLengthIsOnePiece) {
  Random rng(3);
  EXPECT_EQ(PartitionLength(rng, 0, 200, 240, 400), (std::vector<int>{0, 200}));
  // 500 cm with pieces of 300..450: no count fits (1 is too long, 2 too short): one piece.
  EXPECT_EQ(PartitionLength(rng, 0, 500, 300, 450), (std::vector<int>{0, 500}));
}

TEST(GeneratorDraws, DoorsFollowTheirStyle) {
  Random rng(4);
  DoorStyle style;
  style.p_solid = 1;
  style.p_open = 0;
  style.min_width_cm = 90;
  style.max_width_cm = 90;
  const Opening door = DrawDoor(rng, style);
  EXPECT_EQ(door.kind, OpeningKind::kDoor);
  EXPECT_EQ(door.construction, "solid_wood_door");
  EXPECT_FALSE(door.open);
  EXPECT_DOUBLE_EQ(door.width, 0.9);
  // p_open = 0.5 over 1000 doors: about 500 open (binomial sd 16).
  style.p_open = 0.5;
  int open = 0;
  for (int i = 0; i < 1000; ++i) open += DrawDoor(rng, style).open ? 1 : 0;
  EXPECT_NEAR(open, 500, 80);
}

}  // namespace
}  // namespace millimap
