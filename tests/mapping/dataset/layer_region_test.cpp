// The dataset's truth and lidar layers, whole or as the run's radar could see them: a 19.9 m box
// room toured 1.5 m inside its faces by a radar that reaches 6 m over +-60 degrees; in the truth,
// a pillar 0.4 m thick 2.45 m off the route on one side and more than 6 m from it elsewhere.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "mapping/dataset/dataset_runs.h"
#include "sim/core/error.h"
#include "sim/core/ros_map_io.h"
#include "tests/mapping/cell_states.h"
#include "tests/mapping/dataset/synthetic_run.h"
#include "tests/support/test_folder.h"
#include "tools/fixtures/box_room.h"

namespace millimap::mapping {
namespace {

using test::F;
using test::O;
using test::U;

// The pillar: x in [-6.0, -5.6] m, y in [-2, 2] m; four cells by forty.
constexpr double kPillarMinX = -6.0, kPillarMaxX = -5.6, kPillarHalfY = 2.0;

// The pixel (column, row) of the cell holding world point (x, y) on `map` (rows run down from
// the top, as map images do).
cv::Point PixelOf(const RosMap& map, double x, double y) {
  const int col = static_cast<int>(std::floor((x - map.origin.x()) / map.resolution));
  const int row = static_cast<int>(std::floor((y - map.origin.y()) / map.resolution));
  return {col, map.height() - 1 - row};
}

// The box room's raster with the pillar occupied.
RosMap RoomWithPillar(const fixtures::BoxRoom& room) {
  RosMap truth = fixtures::BoxRoomRaster(room, 0.1);
  const cv::Point a = PixelOf(truth, kPillarMinX + 0.05, kPillarHalfY - 0.05);
  const cv::Point b = PixelOf(truth, kPillarMaxX - 0.05, -kPillarHalfY + 0.05);
  cv::rectangle(truth.image, a, b, cv::Scalar(kOccupiedPixel), cv::FILLED);
  return truth;
}

cv::Mat StatesOfPixels(const cv::Mat& pixels) {
  cv::Mat states(pixels.size(), CV_8UC1, cv::Scalar(U));
  states.setTo(O, pixels == kOccupiedPixel);
  states.setTo(F, pixels == kFreePixel);
  return states;
}

// Writes the synthetic run in the 19.9 m box room (its middle lies 8.45 m from the route) to
// DIR/run and returns the room.
fixtures::BoxRoom WriteBigRoomRun(const std::filesystem::path& dir) {
  testing::SyntheticRunOptions o;
  o.room = fixtures::BoxRoom{};
  testing::WriteSyntheticRun((dir / "run").string(), o);
  return o.room;
}

DatasetRun BuildRun(const std::filesystem::path& dir, const DatasetRunOptions& options) {
  return BuildDatasetRuns({(dir / "run").string()}, options, nullptr).front();
}

// The big room's run and its truth with the pillar in DIR; options that map it with true poses
// against that truth.
DatasetRunOptions WritePillarRoom(const std::filesystem::path& dir) {
  SaveRosMap((dir / "truth.yaml").string(), RoomWithPillar(WriteBigRoomRun(dir)), "png");
  DatasetRunOptions options;
  options.truth = {(dir / "truth.yaml").string()};
  options.poses = PoseSource::kTruth;
  return options;
}

uint8_t At(const cv::Mat& states, int r, int c) {
  return r < 0 || c < 0 || r >= states.rows || c >= states.cols ? U : states.at<uint8_t>(r, c);
}

TEST(LayerRegionTest, RadarViewKeepsTheFacesAndCellsTheRadarCouldSee) {
  const std::filesystem::path dir = millimap::testing::TestFolder();
  DatasetRunOptions options = WritePillarRoom(dir);
  const DatasetRun whole = BuildRun(dir, options);
  options.truth_region = LayerRegion::kRadarView;
  const DatasetRun radar = BuildRun(dir, options);
  EXPECT_EQ(whole.truth_region, LayerRegion::kWhole);
  ASSERT_EQ(radar.truth_region, LayerRegion::kRadarView);
  ASSERT_EQ(whole.truth.size(), radar.truth.size());
  const cv::Mat all = StatesOfPixels(whole.truth), seen = StatesOfPixels(radar.truth);

  // Nothing the plan does not hold: a seen cell's state is the plan's, a seen wall has a free
  // side neighbour in the plan.
  int faces = 0;
  for (int r = 0; r < all.rows; ++r) {
    for (int c = 0; c < all.cols; ++c) {
      const uint8_t s = seen.at<uint8_t>(r, c);
      if (s == U) continue;
      ASSERT_EQ(all.at<uint8_t>(r, c), s) << r << "," << c;
      if (s == F) continue;
      ++faces;
      const bool face = At(all, r - 1, c) == F || At(all, r + 1, c) == F ||
                        At(all, r, c - 1) == F || At(all, r, c + 1) == F;
      EXPECT_TRUE(face) << r << "," << c;
    }
  }
  // The room's faces all lie within 6 m of the route: about 4 x 199 cells, and the pillar's.
  EXPECT_GT(faces, 700);

  // The pillar: four cells thick in the plan; the radar sees its near face (x = -6 m, 2.45 m
  // from the route) and neither its inside nor its far face (over 6.2 m away). Its end faces
  // (y = +-2 m) face the route's near side too and are left out.
  const RosMap& grid = radar.lidar;
  int near_face = 0;
  for (double y = -kPillarHalfY + 0.15; y < kPillarHalfY - 0.1; y += 0.1) {
    for (int k = 0; k < 4; ++k) {
      const cv::Point p = PixelOf(grid, kPillarMinX + 0.05 + 0.1 * k, y);
      EXPECT_EQ(all.at<uint8_t>(p), O) << y << " " << k;
      if (k == 0) {
        near_face += seen.at<uint8_t>(p) == O;
      } else {
        EXPECT_EQ(seen.at<uint8_t>(p), U) << y << " " << k;
      }
    }
  }
  EXPECT_GE(near_face, 36);  // of 38
  // The room's middle, 8.45 m from every pose, is beyond the radar's reach.
  const cv::Point middle = PixelOf(grid, 3.05, 0.05);
  EXPECT_EQ(all.at<uint8_t>(middle), F);
  EXPECT_EQ(seen.at<uint8_t>(middle), U);
  // The lidar's agreement is still measured against the whole plan.
  ASSERT_TRUE(whole.lidar_agreement && radar.lidar_agreement);
  EXPECT_EQ(whole.lidar_agreement->iou_occupied, radar.lidar_agreement->iou_occupied);

  options.truth.clear();
  options.no_truth = true;
  EXPECT_THROW(BuildRun(dir, options), InputError);
}

TEST(LayerRegionTest, RadarFootprintKeepsWhatLiesInTheFieldOfViewHiddenOrNot) {
  const std::filesystem::path dir = millimap::testing::TestFolder();
  DatasetRunOptions options = WritePillarRoom(dir);
  const DatasetRun whole = BuildRun(dir, options);
  options.truth_region = LayerRegion::kRadarFootprint;
  options.lidar_region = LayerRegion::kRadarFootprint;
  const DatasetRun fov = BuildRun(dir, options);
  ASSERT_EQ(fov.truth_region, LayerRegion::kRadarFootprint);
  ASSERT_EQ(fov.lidar_region, LayerRegion::kRadarFootprint);
  const cv::Mat all = StatesOfPixels(whole.truth), kept = StatesOfPixels(fov.truth);
  for (int r = 0; r < all.rows; ++r) {
    for (int c = 0; c < all.cols; ++c) {
      const uint8_t s = kept.at<uint8_t>(r, c);
      if (s != U) {
        ASSERT_EQ(all.at<uint8_t>(r, c), s) << r << "," << c;
      }
    }
  }
  // The whole pillar, 2.45 to 2.85 m off the route, lies in the field of view: its inside and
  // its far face, hidden from the radar's rays, are kept.
  const RosMap& grid = fov.lidar;
  for (double y = -kPillarHalfY + 0.05; y < kPillarHalfY; y += 0.1) {
    for (int k = 0; k < 4; ++k) {
      const cv::Point p = PixelOf(grid, kPillarMinX + 0.05 + 0.1 * k, y);
      EXPECT_EQ(kept.at<uint8_t>(p), O) << y << " " << k;
    }
  }
  // The room's middle lies beyond it, in the truth and in the lidar map alike.
  const cv::Point middle = PixelOf(grid, 3.05, 0.05);
  EXPECT_EQ(kept.at<uint8_t>(middle), U);
  EXPECT_EQ(StatesOfPixels(whole.lidar.image).at<uint8_t>(middle), F);
  EXPECT_EQ(StatesOfPixels(fov.lidar.image).at<uint8_t>(middle), U);
}

TEST(LayerRegionTest, LidarLayerCutToTheRadarsViewKeepsTheWallsNearTheRoute) {
  namespace fs = std::filesystem;
  const fs::path dir = millimap::testing::TestFolder();
  WriteBigRoomRun(dir);
  DatasetRunOptions options;
  options.no_truth = true;
  options.poses = PoseSource::kTruth;
  const DatasetRun whole = BuildRun(dir, options);
  options.lidar_region = LayerRegion::kRadarView;
  const DatasetRun radar = BuildRun(dir, options);
  EXPECT_EQ(whole.lidar_region, LayerRegion::kWhole);
  ASSERT_EQ(radar.lidar_region, LayerRegion::kRadarView);
  ASSERT_EQ(whole.lidar.image.size(), radar.lidar.image.size());
  const cv::Mat all = StatesOfPixels(whole.lidar.image), cut = StatesOfPixels(radar.lidar.image);
  int walls = 0;
  for (int r = 0; r < all.rows; ++r) {
    for (int c = 0; c < all.cols; ++c) {
      const uint8_t s = cut.at<uint8_t>(r, c);
      if (s == U) continue;
      ASSERT_EQ(all.at<uint8_t>(r, c), s) << r << "," << c;  // a cut, never a change
      walls += s == O;
    }
  }
  // The four walls lie 1.5 m from the route: about 4 x 199 cells of their faces are kept.
  EXPECT_GT(walls, 700);
  // The lidar mapped the room's middle; the radar, 8.45 m from it, could not have seen it.
  const cv::Point middle = PixelOf(whole.lidar, 3.05, 0.05);
  EXPECT_EQ(all.at<uint8_t>(middle), F);
  EXPECT_EQ(cut.at<uint8_t>(middle), U);
  // The radar map itself is untouched.
  EXPECT_EQ(cv::countNonZero(whole.radar.image != radar.radar.image), 0);
}

TEST(LayerRegionTest, ParsesItsNamesAndRefusesOthers) {
  EXPECT_EQ(ParseLayerRegion("whole", "--truth-region"), LayerRegion::kWhole);
  EXPECT_EQ(ParseLayerRegion("radar", "--truth-region"), LayerRegion::kRadarView);
  EXPECT_EQ(ParseLayerRegion("radar-fov", "--truth-region"), LayerRegion::kRadarFootprint);
  EXPECT_EQ(ToString(LayerRegion::kRadarView), "radar");
  EXPECT_EQ(ToString(LayerRegion::kRadarFootprint), "radar-fov");
  try {
    ParseLayerRegion("lidar", "--truth-region");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--truth-region"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("whole, radar or radar-fov"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace millimap::mapping
