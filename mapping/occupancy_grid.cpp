#include "mapping/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"

namespace millimap::mapping {

uint8_t HitPixel(uint32_t hits) {
  return static_cast<uint8_t>(std::lround(255.0 * (1.0 - std::exp2(-0.25 * hits))));
}

bool OccupancyGridOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (!(resolution > 0 && std::isfinite(resolution))) {
    return fail("resolution: expected a positive number of metres");
  }
  std::string model_error;
  if (!model.IsValid(&model_error)) return fail("model." + model_error);
  if (!(z_min <= z_max)) return fail("z_min: expected z_min <= z_max");
  if (!(sensing_radius > 0)) return fail("sensing_radius: expected a positive number of metres");
  if (!(max_range > 0)) return fail("max_range: expected a positive number of metres");
  return true;
}

std::string OccupancyGridOptions::ToString() const {
  std::ostringstream s;
  s << "OccupancyGridOptions{resolution " << resolution << " m, z [" << z_min << ", " << z_max
    << "] m, sensing_radius " << sensing_radius << " m, max_range " << max_range << " m, "
    << model.ToString() << "}";
  return s.str();
}

void CellBox::Extend(int x, int y) {
  if (Empty()) {
    min_x = max_x = x;
    min_y = max_y = y;
    return;
  }
  min_x = std::min(min_x, x);
  max_x = std::max(max_x, x);
  min_y = std::min(min_y, y);
  max_y = std::max(max_y, y);
}

void CellBox::Extend(const CellBox& other) {
  if (other.Empty()) return;
  Extend(other.min_x, other.min_y);
  Extend(other.max_x, other.max_y);
}

std::string CellBox::ToString() const {
  std::ostringstream s;
  s << "CellBox{x [" << min_x << ", " << max_x << "], y [" << min_y << ", " << max_y << "]}";
  return s.str();
}

Eigen::Isometry3d PlanarPose(double x, double y, double yaw, double z) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, y, z);
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return pose;
}

OccupancyGrid::OccupancyGrid(const OccupancyGridOptions& options) : options_(options) {
  std::string error;
  RequireInput(options_.IsValid(&error), "occupancy grid options", error);
  hit_ = static_cast<float>(LogOdds(options_.model.prob_hit));
  miss_ = static_cast<float>(LogOdds(options_.model.prob_miss));
  clamp_min_ = static_cast<float>(LogOdds(options_.model.clamp_min));
  clamp_max_ = static_cast<float>(LogOdds(options_.model.clamp_max));
  occupied_log_odds_ = static_cast<float>(LogOdds(options_.model.occupied_thresh));
}

void OccupancyGrid::InsertScan(const Eigen::Isometry3d& sensor_pose,
                               const std::vector<Eigen::Vector3f>& points,
                               const std::vector<uint8_t>& max_range) {
  RequireInput(max_range.empty() || max_range.size() == points.size(), "InsertScan",
               "expected one max-range flag per point");
  const Eigen::Vector3d origin = sensor_pose.translation();
  const double sensing_radius_squared = options_.sensing_radius * options_.sensing_radius;
  const double max_range_squared = options_.max_range * options_.max_range;
  rays_2d_.clear();
  flags_2d_.clear();
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d local = points[i].cast<double>();
    const double range_squared = local.squaredNorm();
    if (!(range_squared <= sensing_radius_squared)) continue;  // also drops NaN points
    Eigen::Vector3d world = sensor_pose * local;
    if (world.z() < options_.z_min || world.z() > options_.z_max) continue;
    bool clear_only = !max_range.empty() && max_range[i] != 0;
    if (range_squared > max_range_squared) {
      world = origin + (world - origin) * (options_.max_range / std::sqrt(range_squared));
      clear_only = true;
    }
    rays_2d_.push_back(world.head<2>());
    flags_2d_.push_back(clear_only ? 1 : 0);
  }
  InsertRays(origin.head<2>(), rays_2d_, flags_2d_);
}

void OccupancyGrid::InsertRays(const Eigen::Vector2d& origin,
                               const std::vector<Eigen::Vector2d>& endpoints,
                               const std::vector<uint8_t>& max_range) {
  RequireInput(max_range.empty() || max_range.size() == endpoints.size(), "InsertRays",
               "expected one max-range flag per endpoint");
  ++scans_;
  rays_ += static_cast<int64_t>(endpoints.size());
  if (endpoints.empty()) return;
  ++scan_id_;
  const uint32_t hit_mark = 2 * scan_id_;
  const uint32_t free_mark = hit_mark + 1;
  const double inverse_resolution = 1.0 / options_.resolution;
  const Eigen::Vector2d start = origin * inverse_resolution;
  CellBox box;
  const GridCell start_cell = CellOf(start);
  box.Extend(start_cell.x, start_cell.y);
  cell_points_.resize(endpoints.size());
  for (size_t i = 0; i < endpoints.size(); ++i) {
    cell_points_[i] = endpoints[i] * inverse_resolution;
    const GridCell c = CellOf(cell_points_[i]);
    box.Extend(c.x, c.y);
  }
  EnsureCovers(box);
  observed_.Extend(box);

  // Hits first, so that the free pass below never touches a cell hit in this scan.
  hits_.clear();
  for (size_t i = 0; i < endpoints.size(); ++i) {
    if (!max_range.empty() && max_range[i] != 0) continue;
    const GridCell c = CellOf(cell_points_[i]);
    Cell& cell = cells_[IndexOf(c.x, c.y)];
    if (cell.mark == hit_mark) continue;
    cell.mark = hit_mark;
    hits_.push_back(IndexOf(c.x, c.y));
  }
  Cell* const cells = cells_.data();
  const int64_t width = width_;
  const int offset_x = offset_x_;
  const int offset_y = offset_y_;
  const float miss = miss_;
  const float clamp_min = clamp_min_;
  for (size_t i = 0; i < endpoints.size(); ++i) {
    VisitRayCells(start, cell_points_[i], [&](int x, int y) {
      Cell& cell = cells[static_cast<int64_t>(y - offset_y) * width + (x - offset_x)];
      if (cell.mark == hit_mark || cell.mark == free_mark) return;  // once per scan
      cell.mark = free_mark;
      cell.log_odds = std::max(cell.log_odds + miss, clamp_min);
      ++cell.passes;
    });
  }
  for (const int64_t index : hits_) {
    cells_[index].log_odds = std::min(cells_[index].log_odds + hit_, clamp_max_);
    ++cells_[index].hits;
  }
}

void OccupancyGrid::EnsureCovers(const CellBox& box) {
  const CellBox current{offset_x_, offset_y_, offset_x_ + width_ - 1, offset_y_ + height_ - 1};
  if (!current.Empty() && current.Contains(box.min_x, box.min_y) &&
      current.Contains(box.max_x, box.max_y)) {
    return;
  }
  CellBox needed = current;
  needed.Extend(box);
  // Grow by a margin of half the current size (at least 64 cells) on each side that needs it,
  // so a moving sensor re-allocates O(log n) times.
  const int margin_x = std::max(64, width_ / 2);
  const int margin_y = std::max(64, height_ / 2);
  if (current.Empty() || needed.min_x < current.min_x) needed.min_x -= margin_x;
  if (current.Empty() || needed.max_x > current.max_x) needed.max_x += margin_x;
  if (current.Empty() || needed.min_y < current.min_y) needed.min_y -= margin_y;
  if (current.Empty() || needed.max_y > current.max_y) needed.max_y += margin_y;
  std::vector<Cell> grown(static_cast<size_t>(needed.Width()) * needed.Height());
  for (int row = 0; row < height_; ++row) {
    const int64_t to = static_cast<int64_t>(offset_y_ + row - needed.min_y) * needed.Width() +
                       (offset_x_ - needed.min_x);
    std::copy_n(cells_.begin() + static_cast<int64_t>(row) * width_, width_, grown.begin() + to);
  }
  cells_.swap(grown);
  offset_x_ = needed.min_x;
  offset_y_ = needed.min_y;
  width_ = needed.Width();
  height_ = needed.Height();
}

GridCell OccupancyGrid::CellAt(const Eigen::Vector2d& world) const {
  return CellOf(world / options_.resolution);
}

bool OccupancyGrid::IsObserved(const GridCell& cell) const {
  if (cell.x < offset_x_ || cell.y < offset_y_ || cell.x >= offset_x_ + width_ ||
      cell.y >= offset_y_ + height_) {
    return false;
  }
  return cells_[IndexOf(cell.x, cell.y)].mark != 0;
}

float OccupancyGrid::LogOddsAt(const GridCell& cell) const {
  return IsObserved(cell) ? cells_[IndexOf(cell.x, cell.y)].log_odds : 0.0f;
}

uint32_t OccupancyGrid::HitsAt(const GridCell& cell) const {
  return IsObserved(cell) ? cells_[IndexOf(cell.x, cell.y)].hits : 0;
}

uint32_t OccupancyGrid::PassesAt(const GridCell& cell) const {
  return IsObserved(cell) ? cells_[IndexOf(cell.x, cell.y)].passes : 0;
}

CellState OccupancyGrid::StateAt(const GridCell& cell) const {
  if (!IsObserved(cell)) return CellState::kUnknown;
  return cells_[IndexOf(cell.x, cell.y)].log_odds > occupied_log_odds_ ? CellState::kOccupied
                                                                       : CellState::kFree;
}

RosMap OccupancyGrid::ToRosMap() const { return ToRosMap(observed_); }

RosMap OccupancyGrid::ToRosMap(const CellBox& box) const {
  RosMap map;
  map.resolution = options_.resolution;
  map.origin = {box.min_x * options_.resolution, box.min_y * options_.resolution, 0.0};
  map.image = cv::Mat(box.Height(), box.Width(), CV_8UC1, cv::Scalar(kUnknownPixel));
  for (int row = 0; row < box.Height(); ++row) {
    uint8_t* pixels = map.image.ptr<uint8_t>(row);
    const int y = box.max_y - row;  // row 0 is the top, the largest y
    for (int col = 0; col < box.Width(); ++col) {
      pixels[col] = PixelFor(StateAt({box.min_x + col, y}));
    }
  }
  return map;
}

cv::Mat OccupancyGrid::HitImage(const CellBox& box) const {
  cv::Mat image(box.Height(), box.Width(), CV_8UC1, cv::Scalar(0));
  for (int row = 0; row < box.Height(); ++row) {
    uint8_t* pixels = image.ptr<uint8_t>(row);
    const int y = box.max_y - row;  // as ToRosMap: row 0 is the top
    for (int col = 0; col < box.Width(); ++col) {
      pixels[col] = HitPixel(HitsAt({box.min_x + col, y}));
    }
  }
  return image;
}

void OccupancyGrid::SavePng(const std::string& path) const {
  const RosMap map = ToRosMap();
  RequireInput(!map.image.empty(), path, "the occupancy grid is empty: no scan was inserted");
  WriteImage(path, map.image);
}

std::string OccupancyGrid::ToString() const {
  std::ostringstream s;
  s << "OccupancyGrid{" << scans_ << " scans, " << rays_ << " rays, observed "
    << observed_.ToString() << ", " << options_.ToString() << "}";
  return s.str();
}

}  // namespace millimap::mapping
