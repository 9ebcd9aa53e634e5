#include "mapping/map_evaluation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mapping/map_alignment.h"
#include "sim/core/error.h"

namespace millimap::mapping {
namespace {

constexpr uint8_t kOccupied = static_cast<uint8_t>(CellState::kOccupied);
constexpr uint8_t kUnknown = static_cast<uint8_t>(CellState::kUnknown);
// A map reaching more than this many cells beyond the truth on a side is not of that place.
constexpr int kMaxPadCells = 20000;

struct Padding {
  int left = 0, right = 0, top = 0, bottom = 0;  // cells
};

// World bounds (min x, min y, max x, max y) of a map's image, any yaw.
Eigen::Vector4d Bounds(const RosMap& map) {
  const double w = map.width() * map.resolution, h = map.height() * map.resolution;
  const double c = std::cos(map.origin.z()), s = std::sin(map.origin.z());
  Eigen::Vector4d b(1e300, 1e300, -1e300, -1e300);
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0),
                                        Eigen::Vector2d(0, h), Eigen::Vector2d(w, h)}) {
    const double x = map.origin.x() + c * corner.x() - s * corner.y();
    const double y = map.origin.y() + s * corner.x() + c * corner.y();
    b = Eigen::Vector4d(std::min(b[0], x), std::min(b[1], y), std::max(b[2], x), std::max(b[3], y));
  }
  return b;
}

// The cells to add on each side of `truth` (yaw 0) so that it covers `map`.
Padding PaddingToCover(const RosMap& truth, const RosMap& map) {
  const Eigen::Vector4d t = Bounds(truth), m = Bounds(map);
  RequireInput(m[0] < t[2] && m[2] > t[0] && m[1] < t[3] && m[3] > t[1], "map",
               "it does not overlap the true map's area (" + truth.ToString() + ")");
  const double r = truth.resolution;
  const auto cells = [r](double d) {
    return std::max(0, static_cast<int>(std::ceil(d / r - 1e-9)));
  };
  Padding p;
  p.left = cells(t[0] - m[0]);
  p.bottom = cells(t[1] - m[1]);
  p.right = cells(m[2] - t[2]);
  p.top = cells(m[3] - t[3]);
  RequireInput(std::max({p.left, p.right, p.top, p.bottom}) <= kMaxPadCells, "map",
               "it reaches more than " + std::to_string(kMaxPadCells) +
                   " cells beyond the true map; is it of the same place and frame?");
  return p;
}

cv::Mat Pad(const cv::Mat& states, const Padding& p) {
  cv::Mat out;
  cv::copyMakeBorder(states, out, p.top, p.bottom, p.left, p.right, cv::BORDER_CONSTANT,
                     cv::Scalar(kUnknown));
  return out;
}

Json MetricsJson(const MapMetrics& m) {
  return {{"iou_occupied", m.iou_occupied}, {"iou_free", m.iou_free},
          {"miou", m.miou},                 {"l1", m.l1},
          {"l1_dm", m.l1_dm},               {"chamfer_m", m.chamfer_m},
          {"mod_hausdorff_m", m.mod_hausdorff_m},
          {"cells_compared", m.cells_compared}};
}

}  // namespace

bool EvaluationOptions::IsValid(std::string* error) const {
  if (taus_m.empty()) {
    if (error != nullptr) *error = "taus_m: expected at least one tolerance";
    return false;
  }
  for (const double tau : taus_m) {
    if (!(tau > 0 && std::isfinite(tau))) {
      if (error != nullptr) *error = "taus_m: expected positive tolerances in metres";
      return false;
    }
  }
  return true;
}

double MapEvaluation::FScoreAt(double tau_m) const {
  for (const SurfaceFScore& f : surfaces.fscores) {
    if (std::abs(f.tau_m - tau_m) < 1e-9) return f.fscore;
  }
  return surfaces.fscores.empty() ? 0.0 : surfaces.fscores.front().fscore;
}

std::string MapEvaluation::ToString() const {
  std::ostringstream s;
  s << "MapEvaluation{coverage " << coverage << " (" << seen_surface << " / " << all_surface
    << " surface cells), " << surfaces.ToString() << ", region " << region.ToString()
    << (resampled ? ", resampled" : "") << "}";
  return s.str();
}

MapEvaluation EvaluateMap(const RosMap& map, const RosMap& truth, const ObservedRegion& region,
                          const EvaluationOptions& options) {
  std::string error;
  RequireInput(options.IsValid(&error), "evaluation options", error);
  RequireInput(std::abs(truth.origin.z()) < 1e-9, "truth map", "origin yaw: expected 0");
  const cv::Mat truth_states = StatesOf(truth, "truth map");
  RequireInput(region.states.size() == truth_states.size() && region.states.type() == CV_8UC1,
               "observed region", "expected a state raster of the true map's size");
  RequireInput(map.resolution > 0 && std::isfinite(map.resolution), "map",
               "resolution: expected a positive number of metres per pixel");

  const Padding pad = PaddingToCover(truth, map);
  RosMap grid = truth;  // the truth's grid, grown to cover the map
  grid.image = PixelsOf(Pad(truth_states, pad));
  grid.thresholds = MapThresholds{};
  grid.origin.x() -= pad.left * truth.resolution;
  grid.origin.y() -= pad.bottom * truth.resolution;
  const cv::Mat truth_padded = StatesOf(grid, "truth map");
  const cv::Mat region_padded = Pad(region.states, pad);
  const cv::Mat predicted = AlignStates(map, grid, "map");

  MapEvaluation e;
  e.map_resolution_m = map.resolution;
  e.truth_resolution_m = truth.resolution;
  e.resampled = std::abs(map.resolution - truth.resolution) > 1e-9 ||
                std::abs(map.origin.z()) > 1e-9;
  e.surfaces = CompareSurfaces(predicted, truth_padded, region_padded, truth.resolution,
                               options.taus_m);
  e.region = CompareStates(predicted, region_padded, truth.resolution);
  e.whole = CompareStates(predicted, truth_padded, truth.resolution);
  e.map_wall_thickness_cells = MeanWallThicknessCells(predicted);
  e.truth_wall_thickness_cells = MeanWallThicknessCells(region_padded);
  e.coverage = region.Coverage();
  e.seen_surface = region.seen_surface;
  e.all_surface = region.all_surface;
  return e;
}

Json EvaluationJson(const MapEvaluation& e) {
  Json fscores = Json::array();
  for (const SurfaceFScore& f : e.surfaces.fscores) {
    fscores.push_back({{"tau_m", f.tau_m}, {"precision", f.precision}, {"recall", f.recall},
                       {"fscore", f.fscore}});
  }
  return {{"coverage", e.coverage},
          {"surface_cells_seen", e.seen_surface},
          {"surface_cells", e.all_surface},
          {"fscore", fscores},
          {"iou_occupied", e.region.iou_occupied},
          {"iou_free", e.region.iou_free},
          {"miou", e.region.miou},
          {"l1", e.region.l1},
          {"l1_dm", e.region.l1_dm},
          {"chamfer_m", e.surfaces.chamfer_m},
          {"mod_hausdorff_m", e.surfaces.mod_hausdorff_m},
          {"map_occupied_cells", e.surfaces.map_occupied},
          {"wall_thickness_cells",
           {{"map", e.map_wall_thickness_cells}, {"truth", e.truth_wall_thickness_cells}}},
          {"cells_compared", e.region.cells_compared},
          {"whole_truth", MetricsJson(e.whole)},
          {"map_resolution_m", e.map_resolution_m},
          {"truth_resolution_m", e.truth_resolution_m},
          {"resampled", e.resampled}};
}

RosMap RegionMap(const RosMap& truth, const ObservedRegion& region) {
  RosMap out = truth;
  out.image = PixelsOf(region.states);
  out.thresholds = MapThresholds{};
  out.mode = "trinary";
  return out;
}

ObservedRegion RegionFromMap(const RosMap& region_map, int64_t all_surface) {
  ObservedRegion region;
  region.states = StatesOf(region_map, "observed region");
  region.seen_surface = cv::countNonZero(region.states == kOccupied);
  RequireInput(all_surface >= region.seen_surface, "observed region",
               "surface cells: expected at least the region's " +
                   std::to_string(region.seen_surface) + " seen cells");
  region.all_surface = all_surface;
  return region;
}

}  // namespace millimap::mapping
