#include "sim/scene/truth/ground_truth.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <vector>

#include "sim/core/error.h"

namespace millimap {
namespace {

// A directed 2-D segment of a cross-section in grid units (cells), with the solid on its left.
struct Segment {
  Eigen::Vector2d p, q;
};

struct Grid {
  int width = 0, height = 0;
  Eigen::Vector2d origin{0, 0};
  double resolution = 1;
  Eigen::Vector2d ToGrid(const Eigen::Vector3f& v) const {
    return (v.head<2>().cast<double>() - origin) / resolution;
  }
};

// The cross-section of the mesh's triangles of class `c` with the plane z = level.
std::vector<Segment> SliceSegments(const TriangleMesh& mesh, SemanticClass c, double level,
                                   const Grid& grid) {
  std::vector<Segment> segments;
  for (size_t i = 0; i < mesh.num_triangles(); ++i) {
    if (mesh.tags[i].semantic_class != c) continue;
    const Eigen::Vector3i& t = mesh.triangles[i];
    std::array<Eigen::Vector3d, 3> v;
    for (int k = 0; k < 3; ++k) v[k] = mesh.vertices[t[k]].cast<double>();
    std::array<Eigen::Vector2d, 2> cut;
    int found = 0;
    for (int k = 0; k < 3 && found < 2; ++k) {
      // Interpolate from the edge's lower end, whichever way the triangle runs: an edge shared
      // by two triangles (a face's diagonal) then gives both the same point to the last bit.
      // From opposite ends the two points can differ by an ulp, and a row centre between them
      // would see neither segment (half-open rule in FillInterior) and fill the whole row.
      const bool rising = v[k].z() < v[(k + 1) % 3].z();
      const Eigen::Vector3d& a = rising ? v[k] : v[(k + 1) % 3];
      const Eigen::Vector3d& b = rising ? v[(k + 1) % 3] : v[k];
      if ((a.z() >= level) == (b.z() >= level)) continue;
      const double s = (level - a.z()) / (b.z() - a.z());
      const Eigen::Vector3d x = a + s * (b - a);
      cut[found++] = (x.head<2>() - grid.origin) / grid.resolution;
    }
    if (found != 2) continue;
    // Walk with the outward normal on the right: direction z x n.
    const Eigen::Vector3d n = (v[1] - v[0]).cross(v[2] - v[0]);
    const Eigen::Vector2d along(-n.y(), n.x());
    if ((cut[1] - cut[0]).dot(along) >= 0) {
      segments.push_back({cut[0], cut[1]});
    } else {
      segments.push_back({cut[1], cut[0]});
    }
  }
  return segments;
}

// Cells whose centre is inside the cross-section: nonzero winding along each row of centres.
void FillInterior(const std::vector<Segment>& segments, const Grid& grid, cv::Mat* mask) {
  std::vector<std::vector<std::pair<double, int>>> rows(grid.height);
  for (const Segment& s : segments) {
    const double lo = std::min(s.p.y(), s.q.y()), hi = std::max(s.p.y(), s.q.y());
    // Row j's centre line y = j + 0.5 is crossed when lo <= y < hi (half-open).
    const int j0 = std::max(0, static_cast<int>(std::ceil(lo - 0.5)));
    const int j1 = std::min(grid.height - 1, static_cast<int>(std::ceil(hi - 0.5)) - 1);
    for (int j = j0; j <= j1; ++j) {
      const double y = j + 0.5;
      const double x = s.p.x() + (y - s.p.y()) / (s.q.y() - s.p.y()) * (s.q.x() - s.p.x());
      rows[j].push_back({x, s.q.y() > s.p.y() ? 1 : -1});
    }
  }
  for (int j = 0; j < grid.height; ++j) {
    std::vector<std::pair<double, int>>& crossings = rows[j];
    if (crossings.empty()) continue;
    std::sort(crossings.begin(), crossings.end());
    // Winding of a point = sum of the signs of the crossings to its right (upward +1).
    int winding = 0;
    for (const auto& c : crossings) winding += c.second;
    uint8_t* row = mask->ptr<uint8_t>(grid.height - 1 - j);
    for (size_t k = 0; k + 1 < crossings.size(); ++k) {
      winding -= crossings[k].second;
      if (winding == 0) continue;
      const int i0 = std::max(0, static_cast<int>(std::ceil(crossings[k].first - 0.5)));
      const int i1 = std::min(grid.width - 1,
                              static_cast<int>(std::ceil(crossings[k + 1].first - 0.5)) - 1);
      for (int i = i0; i <= i1; ++i) row[i] = 1;
    }
  }
}

// Cells whose interior the outline passes through (Amanatides-Woo traversal). The segment is
// moved a hair towards the solid (its left), so a face lying exactly on a cell edge marks the
// cell on the solid's side only.
void MarkOutline(const std::vector<Segment>& segments, const Grid& grid, cv::Mat* mask) {
  for (const Segment& s : segments) {
    const Eigen::Vector2d d = s.q - s.p;
    const double length = d.norm();
    if (length <= 0) continue;
    // 1e-3 cell: well above float vertex rounding (about 1e-5 cell at 100 m and 5 cm cells),
    // well below any feature. The ends are pulled in as much, so a face ending on a cell edge
    // does not mark the next cell.
    const Eigen::Vector2d unit = d / length;
    const Eigen::Vector2d nudge = 1e-3 * Eigen::Vector2d(-unit.y(), unit.x());
    const double pull = std::min(2e-3, 0.25 * length);
    const Eigen::Vector2d p = s.p + nudge + pull * unit, q = s.q + nudge - pull * unit;
    int i = static_cast<int>(std::floor(p.x())), j = static_cast<int>(std::floor(p.y()));
    const int i_end = static_cast<int>(std::floor(q.x())),
              j_end = static_cast<int>(std::floor(q.y()));
    const int step_i = d.x() > 0 ? 1 : -1, step_j = d.y() > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    const double dt_i = d.x() != 0 ? std::abs(1 / d.x()) : inf;
    const double dt_j = d.y() != 0 ? std::abs(1 / d.y()) : inf;
    double t_i = d.x() != 0 ? ((step_i > 0 ? i + 1 : i) - p.x()) / d.x() : inf;
    double t_j = d.y() != 0 ? ((step_j > 0 ? j + 1 : j) - p.y()) / d.y() : inf;
    const int max_steps = std::abs(i_end - i) + std::abs(j_end - j) + 1;
    for (int n = 0; n <= max_steps; ++n) {
      if (i >= 0 && j >= 0 && i < grid.width && j < grid.height) {
        mask->at<uint8_t>(grid.height - 1 - j, i) = 1;
      }
      if (i == i_end && j == j_end) break;
      if (t_i < t_j) {
        if (t_i > 1) break;
        i += step_i;
        t_i += dt_i;
      } else {
        if (t_j > 1) break;
        j += step_j;
        t_j += dt_j;
      }
    }
  }
}

// Heights at which to slice: between consecutive vertex heights within the band (where a
// prism's cross-section is constant), at most 64.
std::vector<double> SliceLevels(const TriangleMesh& mesh, double z0, double z1) {
  if (z1 <= z0) return {z0};
  std::vector<double> z = {z0, z1};
  for (const Eigen::Vector3f& v : mesh.vertices) {
    if (v.z() > z0 && v.z() < z1) z.push_back(v.z());
  }
  std::sort(z.begin(), z.end());
  z.erase(std::unique(z.begin(), z.end(), [](double a, double b) { return b - a < 1e-6; }),
          z.end());
  std::vector<double> levels;
  constexpr size_t kMaxLevels = 64;
  if (z.size() - 1 > kMaxLevels) {
    for (size_t k = 0; k < kMaxLevels; ++k)
      levels.push_back(z0 + (k + 0.5) * (z1 - z0) / kMaxLevels);
  } else {
    for (size_t k = 0; k + 1 < z.size(); ++k) levels.push_back(0.5 * (z[k] + z[k + 1]));
  }
  return levels;
}

// Cells connected to the border through cells that are not barriers (4-connected).
cv::Mat FloodFromBorder(const cv::Mat& barrier) {
  cv::Mat outside = cv::Mat::zeros(barrier.size(), CV_8U);
  std::deque<cv::Point> queue;
  auto push = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= barrier.cols || y >= barrier.rows) return;
    if (barrier.at<uint8_t>(y, x) || outside.at<uint8_t>(y, x)) return;
    outside.at<uint8_t>(y, x) = 1;
    queue.push_back({x, y});
  };
  for (int x = 0; x < barrier.cols; ++x) push(x, 0), push(x, barrier.rows - 1);
  for (int y = 0; y < barrier.rows; ++y) push(0, y), push(barrier.cols - 1, y);
  while (!queue.empty()) {
    const cv::Point p = queue.front();
    queue.pop_front();
    push(p.x + 1, p.y), push(p.x - 1, p.y), push(p.x, p.y + 1), push(p.x, p.y - 1);
  }
  return outside;
}

}  // namespace

bool GroundTruthOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (!(resolution > 0)) return fail("resolution: must be > 0 m per cell");
  if (!(band_max_z >= band_min_z)) return fail("band_max_z: must be >= band_min_z");
  if (!(margin >= 0)) return fail("margin: must be >= 0 m");
  if (!(seal_gap >= 0)) return fail("seal_gap: must be >= 0 m");
  if (grid_width < 0 || grid_height < 0) return fail("grid_width, grid_height: must be >= 0");
  return true;
}

GroundTruthOptions OptionsOnGridOf(const RosMap& reference, GroundTruthOptions options) {
  RequireInput(reference.origin.z() == 0, reference.ToString(),
               "a rotated map (yaw != 0) has no axis-aligned grid");
  options.resolution = reference.resolution;
  options.grid_width = reference.width();
  options.grid_height = reference.height();
  options.grid_origin = reference.origin.head<2>();
  return options;
}

GroundTruth RasteriseGroundTruth(const TriangleMesh& mesh, const GroundTruthOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) ThrowInputError("ground-truth options", error);
  Grid grid;
  grid.resolution = options.resolution;
  if (options.grid_width > 0 && options.grid_height > 0) {
    grid.width = options.grid_width;
    grid.height = options.grid_height;
    grid.origin = options.grid_origin;
  } else {
    Eigen::Vector2d lo(0, 0), hi(0, 0);
    if (!mesh.vertices.empty()) {
      lo = hi = mesh.vertices[0].head<2>().cast<double>();
      for (const Eigen::Vector3f& v : mesh.vertices) {
        lo = lo.cwiseMin(v.head<2>().cast<double>());
        hi = hi.cwiseMax(v.head<2>().cast<double>());
      }
    }
    // The origin on a multiple of the resolution, so grids of one scene line up.
    const Eigen::Vector2d first = ((lo.array() - options.margin) / grid.resolution).floor();
    const Eigen::Vector2d last = ((hi.array() + options.margin) / grid.resolution).ceil();
    grid.origin = first * grid.resolution;
    grid.width = std::max(1, static_cast<int>(last.x() - first.x()));
    grid.height = std::max(1, static_cast<int>(last.y() - first.y()));
  }
  const std::vector<double> levels = SliceLevels(mesh, options.band_min_z, options.band_max_z);
  // Label priority: openings first, then walls, then everything else.
  const std::array<SemanticClass, kNumSemanticClasses> priority = {
      SemanticClass::kGlass, SemanticClass::kLift, SemanticClass::kDoor, SemanticClass::kWall,
      SemanticClass::kOther};
  GroundTruth truth;
  truth.labels = cv::Mat(grid.height, grid.width, CV_8U, cv::Scalar(kNoLabel));
  cv::Mat occupied = cv::Mat::zeros(grid.height, grid.width, CV_8U);
  for (SemanticClass c : priority) {
    cv::Mat mask = cv::Mat::zeros(grid.height, grid.width, CV_8U);
    for (double level : levels) {
      const std::vector<Segment> segments = SliceSegments(mesh, c, level, grid);
      FillInterior(segments, grid, &mask);
      if (options.mark_outlines) MarkOutline(segments, grid, &mask);
    }
    truth.labels.setTo(static_cast<uint8_t>(c), mask & (truth.labels == kNoLabel));
    occupied |= mask;
  }
  // Seal gaps for the flood fill on a copy padded with empty cells, so the closing neither
  // seals the margin along the border nor shifts anything.
  const int gap =
      options.seal_gap > 0 ? static_cast<int>(std::ceil(options.seal_gap / grid.resolution)) : 0;
  const int k = 2 * ((gap + 1) / 2) + 1;  // odd (centred) square of side >= gap + 1 cells
  cv::Mat barrier;
  cv::copyMakeBorder(occupied, barrier, k, k, k, k, cv::BORDER_CONSTANT, 0);
  if (gap > 0) {
    cv::morphologyEx(barrier, barrier, cv::MORPH_CLOSE,
                     cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k)));
  }
  const cv::Mat outside = FloodFromBorder(barrier)(cv::Rect(k, k, grid.width, grid.height));
  RosMap& map = truth.occupancy;
  map.resolution = grid.resolution;
  map.origin = Eigen::Vector3d(grid.origin.x(), grid.origin.y(), 0);
  map.image = cv::Mat(grid.height, grid.width, CV_8U, cv::Scalar(PixelFor(CellState::kFree)));
  map.image.setTo(PixelFor(CellState::kUnknown), outside);
  map.image.setTo(PixelFor(CellState::kOccupied), occupied);
  return truth;
}

double OccupiedIoU(const RosMap& a, const RosMap& b) {
  RequireInput(a.image.size() == b.image.size(), a.ToString(),
               "cannot compare with a map of another size: " + b.ToString());
  size_t both = 0, either = 0;
  for (int r = 0; r < a.height(); ++r) {
    for (int c = 0; c < a.width(); ++c) {
      const bool x = a.Cell(c, r) == CellState::kOccupied, y = b.Cell(c, r) == CellState::kOccupied;
      both += x && y;
      either += x || y;
    }
  }
  return either == 0 ? 1.0 : static_cast<double>(both) / static_cast<double>(either);
}

}  // namespace millimap
