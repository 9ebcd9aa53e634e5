#include "mapping/patches.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "mapping/patch_stitching.h"
#include "mapping/trajectory_patches.h"
#include "sim/core/error.h"
#include "sim/core/random.h"

namespace millimap::mapping {
namespace {

cv::Mat RandomTrinaryMap(int rows, int cols, uint64_t seed) {
  Random random(seed);
  const uint8_t values[3] = {kOccupiedPixel, kFreePixel, kUnknownPixel};
  cv::Mat map(rows, cols, CV_8UC1);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) map.at<uint8_t>(r, c) = values[random.UniformInt(0, 2)];
  return map;
}

cv::Mat AsValues(const cv::Mat& pixels) {
  cv::Mat values;
  pixels.convertTo(values, CV_32FC1);
  return values;
}

// Pixels of `a` and `b` that differ (NaN equal to NaN).
int Differing(const cv::Mat& a, const cv::Mat& b) {
  int n = 0;
  for (int r = 0; r < a.rows; ++r) {
    for (int c = 0; c < a.cols; ++c) {
      const float x = a.at<float>(r, c), y = b.at<float>(r, c);
      n += !(x == y || (std::isnan(x) && std::isnan(y)));
    }
  }
  return n;
}

TEST(Patches, TilesCoverTheMapWithHalfOverlap) {
  PatchOptions options;
  options.augmentations = 0;
  // Width 200: starts 0, 32, 64, 96, 128 (128 + 64 < 200) and the flush 136; height 150:
  // 0, 32, 64 and the flush 86. 6 x 4 = 24 tiles.
  const std::vector<PatchWindow> windows = TrainingWindows({200, 150}, options);
  ASSERT_EQ(windows.size(), 24u);
  EXPECT_EQ(windows[5].col, 136);
  EXPECT_EQ(windows[23].row, 86);
  EXPECT_EQ(windows[1].col - windows[0].col, 32);  // 50 % of 64
}

TEST(Patches, CutThenStitchIsExact) {
  const cv::Mat map = RandomTrinaryMap(150, 200, 3);
  PatchOptions options;
  options.augmentations = 0;
  const std::vector<PatchWindow> windows = TrainingWindows(map.size(), options);
  std::vector<cv::Mat> patches;
  for (const PatchWindow& w : windows) patches.push_back(CutPatch(map, w, kUnknownPixel));
  const cv::Mat stitched = StitchPatches(map.size(), windows, patches);
  EXPECT_EQ(cv::countNonZero(stitched != map), 0);
}

TEST(Patches, BlendOfCutPatchesIsExact) {
  const cv::Mat map = AsValues(RandomTrinaryMap(150, 200, 3));
  PatchOptions options;
  options.augmentations = 0;
  const std::vector<PatchWindow> windows = TrainingWindows(map.size(), options);
  std::vector<cv::Mat> patches;
  for (const PatchWindow& w : windows) patches.push_back(map(cv::Rect(w.col, w.row, 64, 64)));
  EXPECT_EQ(Differing(BlendPatches(map.size(), windows, patches), map), 0);
  // Off every patch: NaN.
  const cv::Mat wider = BlendPatches({220, 150}, windows, patches);
  EXPECT_TRUE(std::isnan(wider.at<float>(10, 210)));
}

// Two windows half a side apart sum to 1 (the Hann window's overlap-add): at the training tiles'
// 50 % overlap the blend is a partition of unity.
TEST(Patches, BlendWeightsSumToOneAtHalfOverlap) {
  for (int i = 0; i < 32; ++i) {
    EXPECT_NEAR(BlendWeight(i, 64) + BlendWeight(i + 32, 64), 1.0, 1e-12) << i;
    EXPECT_NEAR(BlendWeight(i, 64), BlendWeight(63 - i, 64), 1e-12);  // symmetric
  }
  EXPECT_LT(BlendWeight(0, 64), 1e-3);  // near 0 at the border
}

// Patches that disagree (each off the known map by its own constant, up to +-0.2) meet without
// a step: where a hard stitch would jump by up to 0.4 at a patch border, neighbouring pixels of
// the blend differ by at most the offsets' spread times the window's steepest slope, pi / 64 per
// pixel (0.02), on top of the map's own steps.
TEST(Patches, BlendedPatchesMeetWithoutAStep) {
  const cv::Size size(200, 150);
  cv::Mat map(size, CV_32FC1);
  for (int r = 0; r < size.height; ++r) {
    for (int c = 0; c < size.width; ++c) map.at<float>(r, c) = std::sin(0.05 * c) * 0.5f;
  }
  PatchOptions options;
  options.augmentations = 0;
  const std::vector<PatchWindow> windows = TrainingWindows(size, options);
  Random random(4);
  std::vector<cv::Mat> patches;
  for (const PatchWindow& w : windows) {
    patches.push_back(map(cv::Rect(w.col, w.row, w.size, w.size)) + random.Uniform(-0.2, 0.2));
  }
  const cv::Mat blended = BlendPatches(size, windows, patches);
  double largest_step = 0, largest_map_step = 0;
  for (int r = 0; r < size.height; ++r) {
    for (int c = 1; c < size.width; ++c) {
      largest_step = std::max(
          largest_step, double(std::abs(blended.at<float>(r, c) - blended.at<float>(r, c - 1))));
      largest_map_step = std::max(largest_map_step,
                                  double(std::abs(map.at<float>(r, c) - map.at<float>(r, c - 1))));
    }
  }
  for (int r = 1; r < size.height; ++r) {
    for (int c = 0; c < size.width; ++c) {
      largest_step = std::max(
          largest_step, double(std::abs(blended.at<float>(r, c) - blended.at<float>(r - 1, c))));
    }
  }
  EXPECT_LT(largest_step, largest_map_step + 0.4 * M_PI / 64 + 1e-3);
  EXPECT_LT(largest_step, 0.1);  // against a hard stitch's jumps of up to 0.4
}

// Two patches that disagree: the left one says wall everywhere, the right one, half a side on,
// free. Each cell of their overlap goes to the patch whose centre is nearer, so the map turns
// from wall to free half way through the overlap (column 48), not at the left patch's border
// (column 64), where a plain vote, which keeps the wall on a tie, would put the seam.
TEST(Patches, StitchSwitchesHalfWayThroughTheOverlap) {
  const std::vector<PatchWindow> windows = {{0, 0, 64, 0.0}, {32, 0, 64, 0.0}};
  const std::vector<cv::Mat> patches = {cv::Mat(64, 64, CV_8UC1, cv::Scalar(kOccupiedPixel)),
                                        cv::Mat(64, 64, CV_8UC1, cv::Scalar(kFreePixel))};
  const cv::Mat stitched = StitchPatches({96, 64}, windows, patches);
  for (int r = 0; r < 64; ++r) {
    for (int c = 0; c < 96; ++c) {
      ASSERT_EQ(stitched.at<uint8_t>(r, c), c < 48 ? kOccupiedPixel : kFreePixel) << c << ", " << r;
    }
  }
}

TEST(Patches, AugmentationIsSeededAndBounded) {
  PatchOptions options;
  options.augmentations = 2;
  options.max_shift = 5;
  const auto a = TrainingWindows({128, 128}, options);
  const auto b = TrainingWindows({128, 128}, options);
  options.seed = 2;
  const auto c = TrainingWindows({128, 128}, options);
  ASSERT_EQ(a.size(), 9u * 3u);  // 3 x 3 tiles (0, 32, 64), each with 2 copies
  bool any_different = false;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].col, b[i].col);
    EXPECT_EQ(a[i].yaw, b[i].yaw);
    any_different |= a[i].yaw != c[i].yaw;
    const PatchWindow& base = a[i - i % 3];
    EXPECT_LE(std::abs(a[i].col - base.col), 5);
    EXPECT_GE(a[i].yaw, 0.0);
    EXPECT_LT(a[i].yaw, 2 * M_PI);
  }
  EXPECT_TRUE(any_different);
  // Rotated windows do not stitch back.
  std::vector<cv::Mat> patches(1, cv::Mat(64, 64, CV_8UC1, cv::Scalar(kFreePixel)));
  EXPECT_THROW(StitchPatches({128, 128}, {a[1]}, patches), InputError);
}

TEST(Patches, QuarterTurnIsAClockwiseImageRotation) {
  // yaw = +90 deg turns the patch axes counter-clockwise in the world: the patch's right (+x)
  // looks at the map's up, so the patch is the window rotated 90 deg clockwise on screen.
  const cv::Mat map = RandomTrinaryMap(40, 40, 5);
  const PatchWindow straight{8, 4, 16, 0.0};
  const PatchWindow turned{8, 4, 16, M_PI / 2};
  cv::Mat expected;
  cv::rotate(CutPatch(map, straight, kUnknownPixel), expected, cv::ROTATE_90_CLOCKWISE);
  EXPECT_EQ(cv::countNonZero(CutPatch(map, turned, kUnknownPixel) != expected), 0);
}

TEST(Patches, CutsEveryLayerAndFillsOffTheMap) {
  PatchLayers layers;
  layers.radar = RandomTrinaryMap(70, 70, 1);
  layers.lidar = RandomTrinaryMap(70, 70, 2);
  layers.trajectory = cv::Mat(70, 70, CV_8UC1, cv::Scalar(0));
  PatchOptions options;
  options.augmentations = 1;
  options.max_shift = 0;
  options.rotate = false;
  const auto patches = CutTrainingPatches(layers, options);
  ASSERT_EQ(patches.size(), 8u);  // starts 0 and flush 6 on each axis: 4 tiles, x 2
  EXPECT_EQ(cv::countNonZero(patches[0].layers.lidar != layers.lidar(cv::Rect(0, 0, 64, 64))), 0);
  EXPECT_TRUE(patches[0].layers.truth.empty());
  layers.lidar = cv::Mat(10, 10, CV_8UC1);
  EXPECT_THROW(CutTrainingPatches(layers, options), InputError);
  const cv::Mat off = CutPatch(layers.radar, {60, 60, 20, 0.0}, kUnknownPixel);
  EXPECT_EQ(off.at<uint8_t>(19, 19), kUnknownPixel);
  EXPECT_EQ(off.at<uint8_t>(0, 0), layers.radar.at<uint8_t>(60, 60));
}

RosMap Frame(int rows, int cols) {
  RosMap frame;
  frame.image = cv::Mat(rows, cols, CV_8UC1, cv::Scalar(kUnknownPixel));
  frame.resolution = 0.1;
  return frame;
}

TEST(Patches, TrajectoryRasterMarksThePath) {
  // y = 0.55 m is v = 5.5 px up from the bottom of a 10-row image: row 10 - 5.5 = 4.5 -> 4.
  const cv::Mat raster = TrajectoryRaster(Frame(10, 10), {{0.05, 0.55}, {0.95, 0.55}});
  EXPECT_EQ(cv::countNonZero(raster), 10);
  EXPECT_EQ(cv::countNonZero(raster.row(4)), 10);
}

TEST(TrajectoryPatches, NewPatchWhenLeavingAlongTravel) {
  // Path along +x from (50.05, 50.05) m in steps of 0.1 m: pixel column 500.5 + i, row 499.5.
  // The first patch is centred there: top-left (500 - 32, 499 - 32) = (468, 467). Columns 532
  // (i = 32) and 596 (i = 96) start the next two patches.
  std::vector<Eigen::Vector2d> path;
  for (int i = 0; i <= 100; ++i) path.emplace_back(50.05 + 0.1 * i, 50.05);
  const RosMap frame = Frame(1000, 1000);
  const auto patches = TrajectoryPatches(frame, path);
  ASSERT_EQ(patches.size(), 3u);
  EXPECT_EQ(patches[0].window.col, 468);
  EXPECT_EQ(patches[0].window.row, 467);
  EXPECT_EQ(patches[1].window.col, 532);
  EXPECT_EQ(patches[2].window.col, 596);
  EXPECT_EQ(patches[1].window.row, 467);
  EXPECT_EQ(patches[0].last_pose, 31u);
  EXPECT_EQ(patches[1].first_pose, 32u);
  EXPECT_EQ(patches[2].last_pose, 100u);
  // Going back west revisits the middle patch and cuts it again.
  path.emplace_back(55.55, 50.05);
  EXPECT_EQ(TrajectoryPatches(frame, path).back().window.col, 532);
}

TEST(TrajectoryPatches, CutThenStitchIsExactWhereCovered) {
  RosMap frame = Frame(300, 300);
  frame.image = RandomTrinaryMap(300, 300, 9);
  std::vector<Eigen::Vector2d> path;  // an L: east 20 m, then north 15 m
  for (int i = 0; i < 200; ++i) path.emplace_back(5.0 + 0.1 * i, 5.0);
  for (int i = 0; i < 150; ++i) path.emplace_back(25.0, 5.0 + 0.1 * i);
  std::vector<PatchWindow> windows;
  std::vector<cv::Mat> patches;
  for (const TrajectoryPatch& p : TrajectoryPatches(frame, path)) {
    windows.push_back(p.window);
    patches.push_back(CutPatch(frame.image, p.window, kUnknownPixel));
  }
  const cv::Mat stitched = StitchPatches(frame.image.size(), windows, patches);
  cv::Mat covered(frame.image.size(), CV_8UC1, cv::Scalar(0));
  for (const PatchWindow& w : windows) {
    covered(cv::Rect(w.col, w.row, w.size, w.size) & cv::Rect(0, 0, 300, 300)).setTo(255);
  }
  EXPECT_EQ(cv::countNonZero((stitched != frame.image) & covered), 0);
  EXPECT_EQ(cv::countNonZero((stitched != kUnknownPixel) & ~covered), 0);
  EXPECT_GT(cv::countNonZero(covered), 5 * 64 * 64);
}

}  // namespace
}  // namespace millimap::mapping
