#include "mapping/patches.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mapping/ray_traversal.h"
#include "sim/core/error.h"
#include "sim/core/random.h"

namespace millimap::mapping {

std::string PatchWindow::ToString() const {
  std::ostringstream s;
  s << "PatchWindow{col " << col << ", row " << row << ", size " << size << ", yaw " << yaw << "}";
  return s.str();
}

bool PatchOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (size < 1) return fail("size: expected at least 1 pixel");
  if (!(overlap >= 0 && overlap < 1)) return fail("overlap: expected a fraction in [0, 1)");
  if (augmentations < 0) return fail("augmentations: expected 0 or more");
  if (max_shift < 0) return fail("max_shift: expected 0 or more pixels");
  return true;
}

cv::Mat CutPatch(const cv::Mat& image, const PatchWindow& window, uint8_t fill) {
  RequireInput(image.type() == CV_8UC1, "CutPatch", "expected a CV_8UC1 image");
  cv::Mat patch(window.size, window.size, CV_8UC1, cv::Scalar(fill));
  if (window.yaw == 0) {
    const cv::Rect inside = cv::Rect(window.col, window.row, window.size, window.size) &
                            cv::Rect(0, 0, image.cols, image.rows);
    if (inside.area() > 0) {
      image(inside).copyTo(patch(inside - cv::Point(window.col, window.row)));
    }
    return patch;
  }
  // A patch pixel's offset (dx, dy) from the window centre (image axes, y down) is a world
  // offset (dx, -dy) in the patch frame; rotated by yaw into the map frame it is
  // (c dx + s dy, s dx - c dy), i.e. the image offset (c dx + s dy, -s dx + c dy).
  const double c = std::cos(window.yaw), s = std::sin(window.yaw);
  const double half = 0.5 * window.size;
  const double cx = window.col + half, cy = window.row + half;
  for (int i = 0; i < window.size; ++i) {
    uint8_t* out = patch.ptr<uint8_t>(i);
    for (int j = 0; j < window.size; ++j) {
      const double dx = j + 0.5 - half, dy = i + 0.5 - half;
      const int x = static_cast<int>(std::floor(cx + c * dx + s * dy));
      const int y = static_cast<int>(std::floor(cy - s * dx + c * dy));
      if (x >= 0 && y >= 0 && x < image.cols && y < image.rows) out[j] = image.at<uint8_t>(y, x);
    }
  }
  return patch;
}

namespace {

// Start positions 0, stride, 2 stride, ... and a last one flush with the far edge.
std::vector<int> TileStarts(int extent, int size, int stride) {
  std::vector<int> starts;
  if (extent <= size) return {0};
  for (int p = 0; p + size < extent; p += stride) starts.push_back(p);
  starts.push_back(extent - size);
  starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
  return starts;
}

}  // namespace

std::vector<PatchWindow> TrainingWindows(const cv::Size& image_size, const PatchOptions& options) {
  std::string error;
  RequireInput(options.IsValid(&error), "patch options", error);
  const int stride =
      std::max(1, static_cast<int>(std::lround(options.size * (1 - options.overlap))));
  std::vector<PatchWindow> windows;
  uint64_t tile = 0;
  for (const int row : TileStarts(image_size.height, options.size, stride)) {
    for (const int col : TileStarts(image_size.width, options.size, stride)) {
      windows.push_back({col, row, options.size, 0.0});
      Random random(options.seed, tile++);  // one stream per tile: independent of the count
      for (int k = 0; k < options.augmentations; ++k) {
        PatchWindow w{col, row, options.size, 0.0};
        w.col += random.UniformInt(-options.max_shift, options.max_shift);
        w.row += random.UniformInt(-options.max_shift, options.max_shift);
        if (options.rotate) w.yaw = random.Uniform(0, 2 * M_PI);
        windows.push_back(w);
      }
    }
  }
  return windows;
}

Eigen::Vector2d WorldToPixel(const RosMap& frame, const Eigen::Vector2d& world) {
  // map_server: the origin is the lower-left corner of the image, rotated by its yaw.
  const double c = std::cos(frame.origin.z()), s = std::sin(frame.origin.z());
  const Eigen::Vector2d d = world - frame.origin.head<2>();
  const double u = (c * d.x() + s * d.y()) / frame.resolution;
  const double v = (-s * d.x() + c * d.y()) / frame.resolution;
  return {u, frame.image.rows - v};
}

cv::Mat TrajectoryRaster(const RosMap& frame, const std::vector<Eigen::Vector2d>& positions) {
  RequireInput(!frame.image.empty() && frame.resolution > 0, "TrajectoryRaster",
               "expected a map frame with an image and a positive resolution");
  cv::Mat raster(frame.image.size(), CV_8UC1, cv::Scalar(0));
  auto mark = [&raster](int x, int y) {
    if (x >= 0 && y >= 0 && x < raster.cols && y < raster.rows) {
      raster.at<uint8_t>(y, x) = kTrajectoryPixel;
    }
  };
  for (size_t i = 0; i < positions.size(); ++i) {
    const Eigen::Vector2d a = WorldToPixel(frame, positions[i]);
    const Eigen::Vector2d b = WorldToPixel(frame, positions[i + 1 < positions.size() ? i + 1 : i]);
    VisitRayCells(a, b, mark);  // pixel units: cell (x, y) is column x, row y
  }
  return raster;
}

std::vector<TrainingPatch> CutTrainingPatches(const PatchLayers& layers,
                                              const PatchOptions& options) {
  const cv::Size size = layers.radar.size();
  auto check = [&size](const cv::Mat& layer, const char* name, bool optional) {
    if (optional && layer.empty()) return;
    RequireInput(layer.size() == size && layer.type() == CV_8UC1,
                 std::string("patch layer ") + name,
                 "expected a CV_8UC1 image of the radar grid's size");
  };
  check(layers.radar, "radar", false);
  check(layers.trajectory, "trajectory", false);
  check(layers.lidar, "lidar", false);
  check(layers.truth, "truth", true);
  std::vector<TrainingPatch> patches;
  for (const PatchWindow& window : TrainingWindows(size, options)) {
    TrainingPatch p;
    p.window = window;
    p.layers.radar = CutPatch(layers.radar, window, kUnknownPixel);
    p.layers.trajectory = CutPatch(layers.trajectory, window, 0);
    p.layers.lidar = CutPatch(layers.lidar, window, kUnknownPixel);
    if (!layers.truth.empty()) p.layers.truth = CutPatch(layers.truth, window, kUnknownPixel);
    patches.push_back(std::move(p));
  }
  return patches;
}

}  // namespace millimap::mapping
