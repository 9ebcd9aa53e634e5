#include "mapping/visible_truth.h"

#include <opencv2/imgproc.hpp>

#include <atomic>
#include <cmath>
#include <memory>
#include <sstream>

#include "mapping/map_alignment.h"
#include "mapping/ray_traversal.h"
#include "sim/core/error.h"
#include "sim/core/parallel_for.h"

namespace millimap::mapping {
namespace {

constexpr uint8_t kFree = static_cast<uint8_t>(CellState::kFree);
constexpr uint8_t kOccupied = static_cast<uint8_t>(CellState::kOccupied);
constexpr uint8_t kUnknown = static_cast<uint8_t>(CellState::kUnknown);
constexpr double kPi = 3.14159265358979323846;

// Marks of the ray cast, one byte per cell, set with relaxed atomic ORs: the result is the
// union of every ray's marks whichever thread cast it.
constexpr uint8_t kCrossed = 1;
constexpr uint8_t kHit = 2;

double WrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// The faces a sensor of this kind can see at all (CV_8U mask, 255 where so): the occupied cells
// with a side (4-)neighbour that a ray can come from, free or, for a see-through sensor, glass.
// A ray enters a cell through a side (Amanatides-Woo steps one axis at a time), so a room's
// corner cell, whose free neighbour touches it only at a corner, is never the first it hits.
cv::Mat SeeableFaces(const cv::Mat& states, const cv::Mat& glass, bool sees_through_glass) {
  const bool through = sees_through_glass && !glass.empty();
  cv::Mat passable = states == kFree;
  if (through) passable |= glass != 0;
  cv::Mat near_passable;
  cv::dilate(passable, near_passable, cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3)),
             cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat faces = (states == kOccupied) & near_passable;
  if (through) faces.setTo(0, glass != 0);
  return faces;
}

void RequireGlassMask(const cv::Mat& glass, const cv::Mat& states) {
  RequireInput(glass.empty() || (glass.type() == CV_8UC1 && glass.size() == states.size()),
               "glass mask", "expected an 8-bit mask of the truth map's size");
}

// One ray from `start` (cell units, v up) at `angle`, `length` cells long.
void CastRay(const cv::Mat& states, const cv::Mat& glass, bool through_glass,
             const Eigen::Vector2d& start, double angle, double length,
             std::atomic<uint8_t>* marks) {
  const int rows = states.rows, cols = states.cols;
  const Eigen::Vector2d end = start + length * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  bool first = true;
  VisitRayCells(start, end, [&](int x, int y) {
    const int row = rows - 1 - y;
    if (x < 0 || row < 0 || x >= cols || row >= rows) return false;
    const size_t index = static_cast<size_t>(row) * cols + x;
    const uint8_t state = states.ptr<uint8_t>(row)[x];
    const bool is_first = first;
    first = false;
    if (through_glass && !glass.empty() && glass.ptr<uint8_t>(row)[x] != 0) return true;
    if (state == kOccupied) {
      // The sensor's own cell is never a wall it sees (a pose a few cm from a face can fall in
      // the face's cell at this resolution): the ray goes on.
      if (is_first) return true;
      if ((marks[index].load(std::memory_order_relaxed) & kHit) == 0) {
        marks[index].fetch_or(kHit, std::memory_order_relaxed);
      }
      return false;
    }
    if (state == kUnknown) return false;  // outside the building
    if ((marks[index].load(std::memory_order_relaxed) & kCrossed) == 0) {
      marks[index].fetch_or(kCrossed, std::memory_order_relaxed);
    }
    return true;
  });
}

}  // namespace

cv::Mat VisibleSurfaceStates(const cv::Mat& truth_states) {
  RequireInput(!truth_states.empty() && truth_states.type() == CV_8UC1, "truth map",
               "expected a non-empty 8-bit raster of cell states");
  const cv::Mat free = truth_states == kFree;
  // A cell is next to free space when the 3 x 3 maximum of the free mask is set; off the
  // raster counts as not free (a constant border of 0).
  cv::Mat near_free;
  cv::dilate(free, near_free, cv::Mat::ones(3, 3, CV_8U), cv::Point(-1, -1), 1,
             cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat visible = truth_states.clone();
  const cv::Mat inside = (truth_states == kOccupied) & ~near_free;
  visible.setTo(kUnknown, inside);
  return visible;
}

RosMap VisibleSurfaceTruth(const RosMap& truth) {
  RosMap visible = truth;
  visible.image = PixelsOf(VisibleSurfaceStates(StatesOf(truth, "truth map")));
  visible.thresholds = MapThresholds{};  // the pixels are now map_saver's
  visible.mode = "trinary";
  return visible;
}

bool SensorView::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (!(max_range_m > 0 && std::isfinite(max_range_m))) {
    return fail("max_range_m: expected a positive number of metres");
  }
  if (!(half_fov_rad > 0 && half_fov_rad <= kPi)) {
    return fail("half_fov_rad: expected an angle in (0, pi]");
  }
  if (!(rays_per_cell_at_range >= 1 && rays_per_cell_at_range <= 16)) {
    return fail("rays_per_cell_at_range: expected 1 to 16");
  }
  return true;
}

std::string SensorView::ToString() const {
  std::ostringstream s;
  s << "SensorView{range " << max_range_m << " m, half fov " << half_fov_rad << " rad, "
    << (sees_through_glass ? "sees" : "stopped by") << " glass}";
  return s.str();
}

SensorView ViewOf(MapSensor sensor, const RecordingMapOptions& options) {
  SensorView view;
  if (sensor == MapSensor::kLidar) {
    view.max_range_m = options.lidar_max_range;
    view.half_fov_rad = kPi;
    view.sees_through_glass = true;
  } else {
    view.max_range_m = options.radar_sensing_radius;
    view.half_fov_rad = kRadarHalfFovRad;
    view.sees_through_glass = false;
  }
  return view;
}

double ObservedRegion::Coverage() const {
  return all_surface > 0 ? static_cast<double>(seen_surface) / static_cast<double>(all_surface)
                         : 0.0;
}

ObservedRegion ComputeObservedRegion(const RosMap& truth, const cv::Mat& glass,
                                     const std::vector<Pose2>& poses,
                                     const SensorView& view, int threads) {
  std::string error;
  RequireInput(view.IsValid(&error), "sensor view", error);
  RequireInput(std::abs(truth.origin.z()) < 1e-9, "truth map",
               "origin yaw: expected 0 (a rotated truth raster cannot be ray-cast here)");
  const cv::Mat states = StatesOf(truth, "truth map");
  RequireGlassMask(glass, states);
  const double length = view.max_range_m / truth.resolution;  // cells
  const double step = 1.0 / (view.rays_per_cell_at_range * length);
  const bool all_round = view.half_fov_rad >= kPi - 1e-9;
  const int rays = all_round ? static_cast<int>(std::ceil(2 * kPi / step))
                             : static_cast<int>(std::ceil(2 * view.half_fov_rad / step)) + 1;

  // The poses to cast from, in cell units: a pose within a quarter cell (and, for a sector
  // sensor, one ray step of heading) of the last one cast adds nothing.
  std::vector<Eigen::Vector3d> cast;
  for (const Pose2& p : poses) {
    const Eigen::Vector3d c((p.x - truth.origin.x()) / truth.resolution,
                            (p.y - truth.origin.y()) / truth.resolution, p.yaw);
    if (!(c.x() >= 0 && c.y() >= 0 && c.x() < states.cols && c.y() < states.rows)) continue;
    if (!cast.empty()) {
      const Eigen::Vector3d& last = cast.back();
      const bool same_place = (c.head<2>() - last.head<2>()).norm() < 0.25;
      const bool same_heading = all_round || std::abs(WrapAngle(c.z() - last.z())) < step;
      if (same_place && same_heading) continue;
    }
    cast.push_back(c);
  }

  const size_t cells = states.total();
  std::unique_ptr<std::atomic<uint8_t>[]> marks(new std::atomic<uint8_t>[cells]);
  for (size_t i = 0; i < cells; ++i) marks[i].store(0, std::memory_order_relaxed);
  ParallelFor(0, cast.size(), threads, [&](size_t i) {
    const Eigen::Vector2d start = cast[i].head<2>();
    const double first = all_round ? cast[i].z() : cast[i].z() - view.half_fov_rad;
    const double spacing = all_round ? 2 * kPi / rays : 2 * view.half_fov_rad / (rays - 1);
    for (int k = 0; k < rays; ++k) {
      CastRay(states, glass, view.sees_through_glass, start, first + k * spacing, length,
              marks.get());
    }
  });

  ObservedRegion region;
  region.poses_cast = cast.size();
  region.states = cv::Mat(states.size(), CV_8UC1, cv::Scalar(kUnknown));
  for (int r = 0; r < states.rows; ++r) {
    uint8_t* out = region.states.ptr<uint8_t>(r);
    for (int c = 0; c < states.cols; ++c) {
      const uint8_t m = marks[static_cast<size_t>(r) * states.cols + c].load();
      if (m & kHit) {
        out[c] = kOccupied;
      } else if (m & kCrossed) {
        out[c] = kFree;
      }
    }
  }
  const cv::Mat seen = region.states == kOccupied;
  const cv::Mat faces = SeeableFaces(states, glass, view.sees_through_glass);
  region.seen_surface = cv::countNonZero(seen);
  region.all_surface = region.seen_surface + cv::countNonZero(faces & ~seen);
  return region;
}

ObservedRegion WholeTruthRegion(const RosMap& truth, const cv::Mat& glass, bool faces_only,
                                bool sees_through_glass) {
  const cv::Mat states = StatesOf(truth, "truth map");
  RequireGlassMask(glass, states);
  cv::Mat faces = faces_only ? cv::Mat(VisibleSurfaceStates(states) == kOccupied)
                             : cv::Mat(states == kOccupied);
  if (sees_through_glass && !glass.empty()) faces.setTo(0, glass != 0);
  ObservedRegion region;
  region.states = cv::Mat(states.size(), CV_8UC1, cv::Scalar(kUnknown));
  region.states.setTo(kFree, states == kFree);
  region.states.setTo(kOccupied, faces);
  region.seen_surface = region.all_surface = cv::countNonZero(faces);
  return region;
}

}  // namespace millimap::mapping
