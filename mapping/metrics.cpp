#include "mapping/metrics.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "mapping/map_alignment.h"
#include "mapping/visible_truth.h"
#include "sim/core/error.h"

namespace millimap::mapping {
namespace {

constexpr uint8_t kFree = static_cast<uint8_t>(CellState::kFree);
constexpr uint8_t kOccupied = static_cast<uint8_t>(CellState::kOccupied);
constexpr uint8_t kUnknown = static_cast<uint8_t>(CellState::kUnknown);

double Iou(int64_t intersection, int64_t union_count) {
  return union_count == 0 ? 1.0 : static_cast<double>(intersection) / union_count;
}

// Distances (pixels) from every pixel to the nearest pixel where `mask` is non-zero: an exact
// Euclidean distance transform (OpenCV's DIST_MASK_PRECISE, Felzenszwalb & Huttenlocher 2004),
// or the city-block one (exact with a 3 x 3 mask, Borgefors 1986).
cv::Mat DistanceToMask(const cv::Mat& mask, int norm) {
  cv::Mat background = mask == 0;  // distanceTransform measures to the nearest zero pixel
  cv::Mat distance;
  cv::distanceTransform(background, distance, norm,
                        norm == cv::DIST_L2 ? cv::DIST_MASK_PRECISE : cv::DIST_MASK_3, CV_32F);
  return distance;
}

// Distances (pixels) from the pixels of `from` to the nearest pixel of `to`.
std::vector<double> NearestDistances(const cv::Mat& from, const cv::Mat& to,
                                     int norm = cv::DIST_L2) {
  const cv::Mat distance = DistanceToMask(to, norm);
  std::vector<double> out;
  for (int r = 0; r < from.rows; ++r) {
    const uint8_t* f = from.ptr<uint8_t>(r);
    const float* d = distance.ptr<float>(r);
    for (int c = 0; c < from.cols; ++c) {
      if (f[c] != 0) out.push_back(d[c]);
    }
  }
  return out;
}

double Mean(const std::vector<double>& v) {
  double sum = 0;
  for (const double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

// The median (the mean of the two middle values for an even count).
double Median(std::vector<double> v) {
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  const double upper = v[mid];
  if (v.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + mid));
}

}  // namespace

std::string MapMetrics::ToString() const {
  std::ostringstream s;
  s << "MapMetrics{iou_occupied " << iou_occupied << ", iou_free " << iou_free << ", miou "
    << miou << ", l1 " << l1 << ", chamfer " << chamfer_m << " m, l1 distance " << l1_dm
    << " dm, mod_hausdorff "
    << mod_hausdorff_m << " m, " << cells_compared << " cells, occupied predicted "
    << predicted_occupied << " / true " << truth_occupied << "}";
  return s.str();
}

MapMetrics CompareStates(const cv::Mat& predicted, const cv::Mat& truth, double resolution) {
  RequireInput(predicted.size() == truth.size() && predicted.type() == CV_8UC1 &&
                   truth.type() == CV_8UC1,
               "CompareStates", "expected two CV_8UC1 state rasters of one size");
  MapMetrics m;
  int64_t occupied_and = 0, occupied_or = 0, free_and = 0, free_or = 0;
  double l1_sum = 0;
  cv::Mat a(truth.size(), CV_8UC1, cv::Scalar(0));  // predicted occupied, truth known
  cv::Mat b(truth.size(), CV_8UC1, cv::Scalar(0));  // truth occupied
  for (int r = 0; r < truth.rows; ++r) {
    const uint8_t* p = predicted.ptr<uint8_t>(r);
    const uint8_t* t = truth.ptr<uint8_t>(r);
    for (int c = 0; c < truth.cols; ++c) {
      if (t[c] == kUnknown) continue;
      ++m.cells_compared;
      const bool p_occ = p[c] == kOccupied, t_occ = t[c] == kOccupied;
      const bool p_free = p[c] == kFree, t_free = t[c] == kFree;
      occupied_and += p_occ && t_occ;
      occupied_or += p_occ || t_occ;
      free_and += p_free && t_free;
      free_or += p_free || t_free;
      const double p_value = p_occ ? 1.0 : p_free ? 0.0 : 0.5;
      l1_sum += std::abs(p_value - (t_occ ? 1.0 : 0.0));
      if (p_occ) a.at<uint8_t>(r, c) = 1;
      if (t_occ) b.at<uint8_t>(r, c) = 1;
    }
  }
  m.occupied_intersection = occupied_and;
  m.iou_occupied = Iou(occupied_and, occupied_or);
  m.iou_free = Iou(free_and, free_or);
  m.miou = 0.5 * (m.iou_occupied + m.iou_free);
  m.l1 = m.cells_compared > 0 ? l1_sum / m.cells_compared : 0.0;
  m.predicted_occupied = cv::countNonZero(a);
  m.truth_occupied = cv::countNonZero(b);
  if (m.predicted_occupied == 0 || m.truth_occupied == 0) {
    const bool both_empty = m.predicted_occupied == 0 && m.truth_occupied == 0;
    m.chamfer_m = m.l1_dm = m.mod_hausdorff_m =
        both_empty ? 0.0 : std::numeric_limits<double>::infinity();
    return m;
  }
  const std::vector<double> a_to_b = NearestDistances(a, b);
  const std::vector<double> b_to_a = NearestDistances(b, a);
  m.chamfer_m = (0.5 * Mean(a_to_b) + 0.5 * Mean(b_to_a)) * resolution;
  m.mod_hausdorff_m = std::max(Median(a_to_b), Median(b_to_a)) * resolution;
  const double decimetres_per_cell = resolution / 0.1;
  m.l1_dm = (0.5 * Mean(NearestDistances(a, b, cv::DIST_L1)) +
             0.5 * Mean(NearestDistances(b, a, cv::DIST_L1))) *
            decimetres_per_cell;
  return m;
}

std::string SurfaceMetrics::ToString() const {
  std::ostringstream s;
  s << "SurfaceMetrics{";
  for (const SurfaceFScore& f : fscores) {
    s << "tau " << f.tau_m << " m: P " << f.precision << " R " << f.recall << " F " << f.fscore
      << "; ";
  }
  s << "chamfer " << chamfer_m << " m, mod_hausdorff " << mod_hausdorff_m << " m, "
    << map_occupied << " map cells, " << observed_surface << " observed surface cells}";
  return s.str();
}

double MeanWallThicknessCells(const cv::Mat& states) {
  RequireInput(states.type() == CV_8UC1, "MeanWallThicknessCells", "expected a CV_8UC1 raster");
  // Each occupied cell's run length along one axis: `lines` lines of `length` cells, cell k of
  // line i at at(i, k).
  const auto runs = [&](bool rows) {
    cv::Mat out(states.size(), CV_32S, cv::Scalar(0));
    const int lines = rows ? states.rows : states.cols, length = rows ? states.cols : states.rows;
    const auto cell = [&](cv::Mat& m, int i, int k) -> int& {
      return rows ? m.at<int>(i, k) : m.at<int>(k, i);
    };
    const auto occupied = [&](int i, int k) {
      return (rows ? states.at<uint8_t>(i, k) : states.at<uint8_t>(k, i)) == kOccupied;
    };
    for (int i = 0; i < lines; ++i) {
      for (int k = 0; k < length;) {
        if (!occupied(i, k)) {
          ++k;
          continue;
        }
        int end = k;
        while (end < length && occupied(i, end)) ++end;
        for (int j = k; j < end; ++j) cell(out, i, j) = end - k;
        k = end;
      }
    }
    return out;
  };
  const cv::Mat along_rows = runs(true), along_cols = runs(false);
  double sum = 0;
  int64_t count = 0;
  for (int r = 0; r < states.rows; ++r) {
    for (int c = 0; c < states.cols; ++c) {
      if (states.at<uint8_t>(r, c) != kOccupied) continue;
      sum += std::min(along_rows.at<int>(r, c), along_cols.at<int>(r, c));
      ++count;
    }
  }
  return count > 0 ? sum / static_cast<double>(count) : 0.0;
}

SurfaceMetrics CompareSurfaces(const cv::Mat& predicted, const cv::Mat& truth,
                               const cv::Mat& observed, double resolution,
                               const std::vector<double>& taus_m) {
  RequireInput(predicted.size() == truth.size() && observed.size() == truth.size() &&
                   predicted.type() == CV_8UC1 && truth.type() == CV_8UC1 &&
                   observed.type() == CV_8UC1,
               "CompareSurfaces", "expected three CV_8UC1 state rasters of one size");
  RequireInput(resolution > 0, "CompareSurfaces", "expected a positive resolution");
  for (const double tau : taus_m) {
    RequireInput(tau > 0 && std::isfinite(tau), "tau", "expected positive tolerances in metres");
  }
  const cv::Mat map_cells = predicted == kOccupied;
  const cv::Mat truth_cells = truth == kOccupied;
  const cv::Mat seen_cells = observed == kOccupied;
  SurfaceMetrics m;
  m.map_occupied = cv::countNonZero(map_cells);
  m.observed_surface = cv::countNonZero(seen_cells);
  const bool has_truth = cv::countNonZero(truth_cells) > 0;
  // Distances in cells; an empty target leaves every distance infinite.
  const std::vector<double> map_to_truth =
      has_truth ? NearestDistances(map_cells, truth_cells)
                : std::vector<double>(static_cast<size_t>(m.map_occupied),
                                      std::numeric_limits<double>::infinity());
  const std::vector<double> seen_to_map =
      m.map_occupied > 0 ? NearestDistances(seen_cells, map_cells)
                         : std::vector<double>(static_cast<size_t>(m.observed_surface),
                                               std::numeric_limits<double>::infinity());
  const auto share_within = [resolution](const std::vector<double>& d, double tau) {
    if (d.empty()) return 0.0;
    const double limit = tau / resolution + 1e-6;
    size_t n = 0;
    for (const double x : d) n += x <= limit ? 1 : 0;
    return static_cast<double>(n) / static_cast<double>(d.size());
  };
  for (const double tau : taus_m) {
    SurfaceFScore f;
    f.tau_m = tau;
    f.precision = share_within(map_to_truth, tau);
    f.recall = share_within(seen_to_map, tau);
    const double sum = f.precision + f.recall;
    f.fscore = sum > 0 ? 2 * f.precision * f.recall / sum : 0.0;
    m.fscores.push_back(f);
  }
  if (map_to_truth.empty() || seen_to_map.empty()) {
    const bool both_empty = map_to_truth.empty() && seen_to_map.empty();
    m.chamfer_m = m.mod_hausdorff_m = both_empty ? 0.0 : std::numeric_limits<double>::infinity();
  } else {
    m.chamfer_m = (0.5 * Mean(map_to_truth) + 0.5 * Mean(seen_to_map)) * resolution;
    m.mod_hausdorff_m = std::max(Median(map_to_truth), Median(seen_to_map)) * resolution;
  }
  return m;
}

MapMetrics CompareMaps(const RosMap& predicted, const RosMap& truth, TruthCells cells) {
  cv::Mat truth_states = StatesOf(truth, "truth map");
  if (cells == TruthCells::kVisibleSurface) truth_states = VisibleSurfaceStates(truth_states);
  const cv::Mat aligned = AlignStates(predicted, truth, "predicted map");
  return CompareStates(aligned, truth_states, truth.resolution);
}

}  // namespace millimap::mapping
