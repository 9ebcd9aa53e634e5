#pragma once
// A map scored against a true map over a region, accuracy and coverage apart: what `evaluate`,
// `stress` and `suite score` report.
//
// 1. The truth and the region are padded with unknown cells until they cover the whole map, so
//    no occupied map cell is lost off the truth's raster (every one counts for precision).
// 2. The map is resampled onto that grid (AlignStates, mapping/map_alignment.h) when its
//    resolution or frame differ; `resampled` says so.
// 3. Precision, recall and F-score at each tolerance and the Chamfer pair (CompareSurfaces,
//    mapping/metrics.h) against the region's surface; IoU, mIoU and L1 over the cells the
//    region knows (CompareStates); the same against every known truth cell as `whole`.
// The region is the observed region of a run (ComputeObservedRegion, mapping/visible_truth.h),
// or the whole truth when there is no run (WholeTruthRegion, the same file).

#include <cstdint>
#include <string>
#include <vector>

#include "mapping/metrics.h"
#include "mapping/visible_truth.h"
#include "sim/core/json.h"
#include "sim/core/ros_map.h"

namespace millimap::mapping {

struct EvaluationOptions {
  std::vector<double> taus_m{0.1, 0.2};  // m: Tanks-and-Temples tolerances, one and two cells
  bool IsValid(std::string* error) const;
};

struct MapEvaluation {
  SurfaceMetrics surfaces;  // precision, recall, F-score per tau; Chamfer, modified Hausdorff
  MapMetrics region;        // IoU, mIoU, L1 over the cells known in the region
  MapMetrics whole;         // every metric against every cell known in the truth
  double coverage = 0;      // ObservedRegion::Coverage
  int64_t seen_surface = 0;
  int64_t all_surface = 0;
  double map_resolution_m = 0;
  double truth_resolution_m = 0;
  bool resampled = false;  // the map was resampled onto the truth's grid
  // MeanWallThicknessCells of the map and of the region's true surface (at the truth's cells).
  double map_wall_thickness_cells = 0;
  double truth_wall_thickness_cells = 0;
  // F-score at `tau_m` (one of the options' taus; the first when absent).
  double FScoreAt(double tau_m) const;
  std::string ToString() const;
};

// `map` against `truth` (origin yaw 0) over `region` (on the truth's grid). InputError when
// the map does not overlap the truth, lies far off it, or its resolution differs by over 4x.
MapEvaluation EvaluateMap(const RosMap& map, const RosMap& truth, const ObservedRegion& region,
                          const EvaluationOptions& options = {});

// The figures as the commands print them with --json (flat keys for the region's scores,
// `fscore` as a list per tau, `whole_truth` as an object).
Json EvaluationJson(const MapEvaluation& evaluation);

// The region as a ROS map on the truth's grid (map_saver pixels), to save beside a suite.
RosMap RegionMap(const RosMap& truth, const ObservedRegion& region);

// A region read back from a RegionMap image; `all_surface` as ObservedRegion's (stored beside
// it). InputError when all_surface is below the region's occupied cells.
ObservedRegion RegionFromMap(const RosMap& region_map, int64_t all_surface);

}  // namespace millimap::mapping
