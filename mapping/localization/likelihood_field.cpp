#include "mapping/localization/likelihood_field.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "mapping/map_alignment.h"
#include "sim/core/error.h"

namespace millimap::mapping {

bool LikelihoodFieldOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (!(z_hit >= 0 && z_rand >= 0 && z_hit + z_rand > 0)) {
    return fail("z_hit, z_rand: expected non-negative weights, not both 0");
  }
  if (!(sigma_hit > 0)) return fail("sigma_hit: expected a positive number of metres");
  if (!(max_dist > 0)) return fail("max_dist: expected a positive number of metres");
  if (max_beams < 2) return fail("max_beams: expected at least 2");
  return true;
}

LikelihoodField::LikelihoodField(const RosMap& map, const LikelihoodFieldOptions& options)
    : options_(options), resolution_(map.resolution), origin_(map.origin.head<2>()) {
  std::string error;
  RequireInput(options.IsValid(&error), "likelihood field", error);
  RequireInput(std::abs(map.origin.z()) < 1e-9, "localisation map", "origin yaw: expected 0");
  const cv::Mat states = StatesOf(map, "localisation map");
  const cv::Mat occupied = states == static_cast<uint8_t>(CellState::kOccupied);
  RequireInput(cv::countNonZero(occupied) > 0, "localisation map", "it has no occupied cell");
  // Exact Euclidean distance to the nearest occupied cell (distanceTransform measures to zeros).
  cv::Mat cells;
  cv::distanceTransform(occupied == 0, cells, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  distance_ = cv::min(cells * resolution_, options.max_dist);
  for (int r = 0; r < states.rows; ++r) {
    for (int c = 0; c < states.cols; ++c) {
      if (states.at<uint8_t>(r, c) == static_cast<uint8_t>(CellState::kFree)) {
        free_cells_.push_back(map.PixelCenter(c, r));
      }
    }
  }
  RequireInput(!free_cells_.empty(), "localisation map", "it has no free cell");
}

double LikelihoodField::DistanceAt(double x, double y) const {
  const int col = static_cast<int>(std::floor((x - origin_.x()) / resolution_));
  const int row =
      distance_.rows - 1 - static_cast<int>(std::floor((y - origin_.y()) / resolution_));
  if (col < 0 || row < 0 || col >= distance_.cols || row >= distance_.rows) {
    return options_.max_dist;
  }
  return distance_.at<float>(row, col);
}

double LikelihoodField::ScanWeight(const RangeScan& scan, const Pose2& sensor) const {
  const size_t n = scan.ranges.size();
  if (n == 0) return 1.0;
  // amcl: step = (range_count - 1) / (max_beams - 1), at least 1.
  const size_t step =
      std::max<size_t>(1, (n - 1) / static_cast<size_t>(options_.max_beams - 1));
  const double z_rand_mult = 1.0 / scan.range_max;
  const double denominator = 2 * options_.sigma_hit * options_.sigma_hit;
  double p = 1.0;
  for (size_t i = 0; i < n; i += step) {
    const double range = scan.ranges[i];
    if (!(range < scan.range_max) || !std::isfinite(range)) continue;  // no return: skipped
    const double bearing = sensor.yaw + scan.BeamAngle(i);
    const double d = DistanceAt(sensor.x + range * std::cos(bearing),
                                sensor.y + range * std::sin(bearing));
    const double pz =
        options_.z_hit * std::exp(-d * d / denominator) + options_.z_rand * z_rand_mult;
    p += pz * pz * pz;
  }
  return p;
}

}  // namespace millimap::mapping
