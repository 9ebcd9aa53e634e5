// ReconstructMap: the patches along the trajectory, inferred and stitched back, give exactly
// the model's patches where they lie and unknown elsewhere; the observed cover adds the tiles
// the radar saw from afar, overlapping so that each cell is voted on by several patches; the
// radar's hits reach a model of three input channels and no other.

#include "models/reconstruction/map_reconstruction.h"

#include <gtest/gtest.h>

#include <set>
#include <utility>
#include <vector>

#include "mapping/patch_stitching.h"
#include "mapping/patches.h"
#include "models/reconstruction/checkpoint.h"
#include "models/reconstruction/generator.h"
#include "sim/core/error.h"
#include "tests/support/test_folder.h"
#include "tiny_dataset.h"

namespace millimap::models {
namespace {

// A model directory holding an untrained (seeded) generator, and its loaded model.
ReconstructionModel UntrainedModel(const std::string& dir, int input_channels = 2) {
  ModelSidecar sidecar;
  sidecar.options.generator.ngf = 4;
  sidecar.options.generator.blocks = 1;
  sidecar.options.generator.input_channels = input_channels;
  torch::manual_seed(11);
  SaveModule(*MakeGenerator(sidecar.options.generator), dir + "/" + kGeneratorFile);
  return ReconstructionModel::Load(dir, sidecar);
}

TEST(ReconstructMap, StitchesTheModelsPatchesAlongTheTrajectory) {
  const ReconstructionModel model = UntrainedModel(::millimap::testing::TestFolder());
  const mapping::DatasetRun run = tiny::TinyRun("room", 3);
  MapReconstructionOptions options;
  options.cover = PatchCover::kTrajectory;
  const MapReconstruction result =
      ReconstructMap(run.radar, run.radar_hits, run.positions, model, options);
  ASSERT_EQ(result.map.image.size(), run.radar.image.size());
  EXPECT_EQ(result.map.resolution, run.radar.resolution);
  ASSERT_FALSE(result.windows.empty());
  // The path runs along one row across the room: the first patch is centred on the first pose,
  // the next ones follow on the lattice, each once.
  std::set<std::pair<int, int>> unique;
  for (const auto& w : result.windows) unique.insert({w.col, w.row});
  EXPECT_EQ(unique.size(), result.windows.size());
  const cv::Mat trajectory = mapping::TrajectoryRaster(run.radar, run.positions);
  cv::Mat covered(run.radar.image.size(), CV_8UC1, cv::Scalar(0));
  for (const mapping::PatchWindow& w : result.windows) {
    const cv::Mat radar = mapping::CutPatch(run.radar.image, w, kUnknownPixel);
    const cv::Mat path = mapping::CutPatch(trajectory, w, 0);
    const cv::Mat expected = model.Reconstruct({radar}, {path}, {}).front();
    for (int r = 0; r < w.size; ++r) {
      for (int c = 0; c < w.size; ++c) {
        const int y = w.row + r, x = w.col + c;
        if (y < 0 || x < 0 || y >= run.radar.height() || x >= run.radar.width()) continue;
        covered.at<uint8_t>(y, x) = 1;
        ASSERT_EQ(result.map.image.at<uint8_t>(y, x), expected.at<uint8_t>(r, c))
            << "pixel " << x << ", " << y;
      }
    }
  }
  for (int y = 0; y < covered.rows; ++y) {
    for (int x = 0; x < covered.cols; ++x) {
      if (covered.at<uint8_t>(y, x) == 0) {
        ASSERT_EQ(result.map.image.at<uint8_t>(y, x), kUnknownPixel) << x << ", " << y;
      }
    }
  }
}

TEST(ReconstructMap, ObservedCoverAddsTheTilesTheRadarSaw) {
  const ReconstructionModel model = UntrainedModel(::millimap::testing::TestFolder());
  const mapping::DatasetRun run = tiny::TinyRun("room", 3);
  MapReconstructionOptions options;
  options.cover = PatchCover::kObserved;
  options.overlap = 0;
  const MapReconstruction observed =
      ReconstructMap(run.radar, run.radar_hits, run.positions, model, options);
  options.cover = PatchCover::kTrajectory;
  const MapReconstruction along =
      ReconstructMap(run.radar, run.radar_hits, run.positions, model, options);
  std::set<std::pair<int, int>> tiles;
  for (const auto& w : observed.windows) tiles.insert({w.col, w.row});
  for (const auto& w : along.windows) EXPECT_EQ(tiles.count({w.col, w.row}), 1u);
  EXPECT_GT(observed.windows.size(), along.windows.size());
}

// At the default overlap of one half, the windows step half a patch, so every observed radar
// cell lies under four of them, and each map cell is their vote (mapping/patch_stitching.h).
TEST(ReconstructMap, HalfOverlapPutsEveryObservedCellUnderFourPatches) {
  const ReconstructionModel model = UntrainedModel(::millimap::testing::TestFolder());
  const mapping::DatasetRun run = tiny::TinyRun("room", 3);
  const MapReconstructionOptions options;
  ASSERT_EQ(options.cover, PatchCover::kObserved);
  ASSERT_EQ(options.overlap, 0.5);
  const MapReconstruction result =
      ReconstructMap(run.radar, run.radar_hits, run.positions, model, options);
  cv::Mat count(run.radar.image.size(), CV_32SC1, cv::Scalar(0));
  std::vector<cv::Mat> radar_patches, path_patches;
  const cv::Mat trajectory = mapping::TrajectoryRaster(run.radar, run.positions);
  for (const mapping::PatchWindow& w : result.windows) {
    EXPECT_EQ((w.col - result.windows.front().col) % (w.size / 2), 0);
    EXPECT_EQ((w.row - result.windows.front().row) % (w.size / 2), 0);
    count(cv::Rect(w.col, w.row, w.size, w.size) & cv::Rect(0, 0, count.cols, count.rows)) += 1;
    radar_patches.push_back(mapping::CutPatch(run.radar.image, w, kUnknownPixel));
    path_patches.push_back(mapping::CutPatch(trajectory, w, 0));
  }
  int observed = 0;
  for (int y = 0; y < count.rows; ++y) {
    for (int x = 0; x < count.cols; ++x) {
      if (run.radar.image.at<uint8_t>(y, x) == kUnknownPixel) continue;
      ++observed;
      ASSERT_EQ(count.at<int32_t>(y, x), 4) << "cell " << x << ", " << y;
    }
  }
  EXPECT_GT(observed, 0);
  const cv::Mat voted = mapping::StitchPatches(run.radar.image.size(), result.windows,
                                               model.Reconstruct(radar_patches, path_patches, {}));
  EXPECT_EQ(cv::countNonZero(voted != result.map.image), 0);
}

TEST(ReconstructMap, TheRadarsHitsReachAModelOfThreeInputChannelsOnly) {
  const mapping::DatasetRun run = tiny::TinyRun("room", 3);
  const cv::Mat no_hits(run.radar_hits.size(), CV_8UC1, cv::Scalar(0));
  ASSERT_GT(cv::countNonZero(run.radar_hits), 0);
  const auto changed_cells = [&](const ReconstructionModel& model) {
    const MapReconstruction with =
        ReconstructMap(run.radar, run.radar_hits, run.positions, model, {});
    const MapReconstruction without = ReconstructMap(run.radar, no_hits, run.positions, model, {});
    return cv::countNonZero(with.map.image != without.map.image);
  };
  const ReconstructionModel two = UntrainedModel(::millimap::testing::TestFolder("two"), 2);
  const ReconstructionModel three = UntrainedModel(::millimap::testing::TestFolder("three"), 3);
  EXPECT_FALSE(two.uses_radar_hits());
  EXPECT_TRUE(three.uses_radar_hits());
  EXPECT_EQ(changed_cells(two), 0);
  EXPECT_GT(changed_cells(three), 0);
  // A model that reads the hits refuses patches without them.
  const cv::Mat patch(three.patch_size(), three.patch_size(), CV_8UC1, cv::Scalar(kFreePixel));
  EXPECT_THROW(three.Reconstruct({patch}, {patch}, {}), InputError);
}

}  // namespace
}  // namespace millimap::models
