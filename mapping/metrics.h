#pragma once
// Map quality against a true map, as milliMap (Lu et al., MobiSys 2020) and RadarHD (Prabhakara et
// al., ICRA 2023) report it. Only cells known (free or occupied) in the truth count; the
// prediction's unknown cells count as neither free nor occupied.
//
// - iou_occupied: |pred occupied & truth occupied| / |pred occupied | truth occupied|.
// - iou_free: the same for free cells; miou: the mean of the two class IoUs. A class absent from
//   both maps has IoU 1 (they agree).
// - l1: mean |pred - truth| with occupancy 0 for free, 1 for occupied and 0.5 for a cell unknown
//   in the prediction (a "don't know" halfway between), on [0, 1]. (The paper quotes its L1 in
//   "decimetres"; its scale is not stated, so ours is the plain per-cell mean.)
// - chamfer_m: 0.5 mean NN(A->B) + 0.5 mean NN(B->A), A the predicted and B the true occupied
//   cell centres, m (RadarHD, ICRA 2023).
// - l1_dm: milliMap's "L1" mapping error, which the paper gives in decimetres (1.976 on an
//   unseen floor) without defining it. We read it as a distance between the two maps' walls in
//   the L1 (city-block) norm: 0.5 mean L1NN(A->B) + 0.5 mean L1NN(B->A), in decimetres (at the
//   paper's 1 dm cells, in cells). It bounds chamfer_m from above (|d|_1 >= |d|_2).
// - mod_hausdorff_m: max(median NN(A->B), median NN(B->A)), m (RadarHD).
// Nearest-neighbour distances come from exact Euclidean and city-block distance transforms. When
// one of A, B is empty and the other not, both distances are infinite; when both are empty, 0.

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "sim/core/ros_map.h"

namespace millimap::mapping {

struct MapMetrics {
  double iou_occupied = 0;
  double iou_free = 0;
  double miou = 0;
  double l1 = 0;
  double chamfer_m = 0;
  double l1_dm = 0;
  double mod_hausdorff_m = 0;
  int64_t cells_compared = 0;      // cells known in the truth
  int64_t predicted_occupied = 0;  // |A|: predicted occupied cells among those
  int64_t truth_occupied = 0;      // |B|
  int64_t occupied_intersection = 0;  // |A & B|, for IoUs pooled over several patches
  std::string ToString() const;
};

// Metrics of two CellState rasters of one grid (cells `resolution` m): a patch or a whole map.
MapMetrics CompareStates(const cv::Mat& predicted, const cv::Mat& truth, double resolution);

// Which of the truth's occupied cells count: all of them, or only the visible surface (the
// cells next to free space, mapping/visible_truth.h; the inside of walls becomes unknown).
enum class TruthCells { kAll, kVisibleSurface };

// A predicted map against a true one; the prediction is first resampled onto the truth's grid
// (AlignStates), which throws InputError when that is impossible.
MapMetrics CompareMaps(const RosMap& predicted, const RosMap& truth,
                       TruthCells cells = TruthCells::kAll);

// Accuracy and completeness apart, as the Tanks and Temples benchmark scores reconstructions
// (Knapitsch et al., "Tanks and Temples", ACM TOG 36(4), 2017), on cells: at a tolerance tau,
// - precision: the share of the map's occupied cells (every one of them, wherever it lies, so
//   ghosts behind walls count against the map) within tau of a true occupied cell;
// - recall: the share of the observed true surface cells (mapping/visible_truth.h: what the
//   sensor could have seen from the route) within tau of an occupied map cell;
// - F-score: 2 P R / (P + R), 0 when both are 0.
// Distances are between cell centres (exact Euclidean distance transform), a cell within tau
// when its distance is at most tau: at 0.1 m cells a wall one cell off is a hit at 0.1 m, two
// cells off is not.
struct SurfaceFScore {
  double tau_m = 0;
  double precision = 0;  // 0 when the map has no occupied cell
  double recall = 0;     // 0 when nothing was observed
  double fscore = 0;
};

struct SurfaceMetrics {
  std::vector<SurfaceFScore> fscores;  // one per tau, in the order asked
  // The same two directions as distances, m: 0.5 mean NN(map -> truth) + 0.5 mean NN(observed
  // -> map), and max(median, median). Infinite when one side is empty, 0 when both are.
  double chamfer_m = 0;
  double mod_hausdorff_m = 0;
  int64_t map_occupied = 0;       // precision's denominator
  int64_t observed_surface = 0;   // recall's denominator
  std::string ToString() const;
};

// The mean thickness of a map's walls, in cells: over its occupied cells, the mean of the shorter
// of the two runs of occupied cells through the cell, along its row and along its column (a wall
// one cell thick gives 1 whatever its direction, a diagonal one 1 to 2). 0 when none is occupied.
double MeanWallThicknessCells(const cv::Mat& states);

// `predicted` and `truth`: CellState rasters of one grid (cells `resolution` m); `observed`: a
// CellState raster of the same grid whose occupied cells are the observed true surface.
// `taus_m`: tolerances, m, each > 0.
SurfaceMetrics CompareSurfaces(const cv::Mat& predicted, const cv::Mat& truth,
                               const cv::Mat& observed, double resolution,
                               const std::vector<double>& taus_m);

}  // namespace millimap::mapping
