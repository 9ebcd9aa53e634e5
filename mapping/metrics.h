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
// Nearest-neighbour distances come from exact Euclidean and city-block distance transforms. When one of A, B
// is empty and the other not, both distances are infinite; when both are empty, 0.

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>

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

}  // namespace millimap::mapping
