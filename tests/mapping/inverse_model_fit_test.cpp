#include "mapping/inverse_model_fit.h"

#include <gtest/gtest.h>

#include "sim/core/error.h"

namespace millimap::mapping {
namespace {

Eigen::Vector2d Centre(int x, int y) { return {(x + 0.5) * 0.1, (y + 0.5) * 0.1}; }

// A one-row reference at 0.1 m from the world origin: cells 0 to 4 free, 5 occupied, 6 to 9
// unknown.
RosMap Reference() {
  RosMap map;
  map.resolution = 0.1;
  map.image = cv::Mat(1, 10, CV_8UC1, cv::Scalar(kUnknownPixel));
  for (int col = 0; col < 5; ++col) map.image.at<uint8_t>(0, col) = kFreePixel;
  map.image.at<uint8_t>(0, 5) = kOccupiedPixel;
  return map;
}

// Two scans hit cell 5, a third passes through it to cell 9, a fourth ends in free cell 2.
OccupancyGrid Scanned() {
  OccupancyGrid grid;
  grid.InsertRays(Centre(0, 0), {Centre(5, 0)});
  grid.InsertRays(Centre(0, 0), {Centre(5, 0)});
  grid.InsertRays(Centre(0, 0), {Centre(9, 0)});
  grid.InsertRays(Centre(0, 0), {Centre(2, 0)});
  return grid;
}

TEST(InverseModelFit, CountsEachScansEventUnderTheReference) {
  const InverseModelCounts counts = CountSensorEvents(Scanned(), Reference());
  EXPECT_EQ(counts.occupied_cells, 1);
  EXPECT_EQ(counts.occupied_hits, 2);
  EXPECT_EQ(counts.occupied_passes, 1);
  // Cells 0 to 4: the first three scans pass all five; the fourth passes 0 and 1 and hits 2.
  EXPECT_EQ(counts.free_cells, 5);
  EXPECT_EQ(counts.free_hits, 1);
  EXPECT_EQ(counts.free_passes, 17);
  EXPECT_DOUBLE_EQ(counts.HitShareOccupied(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(counts.HitShareFree(), 1.0 / 18.0);
}

TEST(InverseModelFit, FitsBayesRuleOfTheEventShares) {
  // prob_hit = (2/3) / (2/3 + 1/18) = 12/13; prob_miss = (1/3) / (1/3 + 17/18) = 6/23.
  const OccupancyModel base;
  const OccupancyModel fitted = FitInverseModel(CountSensorEvents(Scanned(), Reference()), base);
  EXPECT_NEAR(fitted.prob_hit, 12.0 / 13.0, 1e-12);
  EXPECT_NEAR(fitted.prob_miss, 6.0 / 23.0, 1e-12);
  EXPECT_EQ(fitted.clamp_min, base.clamp_min);
  EXPECT_EQ(fitted.clamp_max, base.clamp_max);
}

TEST(InverseModelFit, RefusesWhatFitsNoModel) {
  InverseModelCounts counts;
  EXPECT_THROW(FitInverseModel(counts, {}), InputError);  // no events
  counts.occupied_hits = 1;
  counts.occupied_passes = 9;
  counts.free_hits = 2;
  counts.free_passes = 8;
  EXPECT_THROW(FitInverseModel(counts, {}), InputError);  // hits likelier in free cells
  RosMap coarse = Reference();
  coarse.resolution = 0.05;
  EXPECT_THROW(CountSensorEvents(Scanned(), coarse), InputError);
}

}  // namespace
}  // namespace millimap::mapping
