#include "sim/core/ros_map.h"

#include <gtest/gtest.h>

namespace millimap {
namespace {

TEST(MapCells, MapServerThresholds) {
  // occ = (255 - p) / 255: p = 0 -> 1.0 occupied; p = 254 -> 0.0039 free; p = 205 -> 0.196
  // which is not below free_thresh 0.196 (0.19608 > 0.196), so unknown.
  EXPECT_EQ(ClassifyPixel(0), CellState::kOccupied);
  EXPECT_EQ(ClassifyPixel(254), CellState::kFree);
  EXPECT_EQ(ClassifyPixel(205), CellState::kUnknown);
  // Boundaries: occ > 0.65 <=> p < 89.25; occ < 0.196 <=> p > 205.02.
  EXPECT_EQ(ClassifyPixel(89), CellState::kOccupied);
  EXPECT_EQ(ClassifyPixel(90), CellState::kUnknown);
  EXPECT_EQ(ClassifyPixel(206), CellState::kFree);
}

TEST(MapCells, NegateInvertsReading) {
  MapThresholds t;
  t.negate = true;
  EXPECT_EQ(ClassifyPixel(255, t), CellState::kOccupied);
  EXPECT_EQ(ClassifyPixel(0, t), CellState::kFree);
}

TEST(MapCells, SaverPixelsReadBackAsTheirState) {
  for (CellState s : {CellState::kFree, CellState::kOccupied, CellState::kUnknown}) {
    EXPECT_EQ(ClassifyPixel(PixelFor(s)), s);
  }
}

}  // namespace
}  // namespace millimap
