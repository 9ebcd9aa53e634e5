#pragma once
// Free space of a RosMap with its clearance: for every cell, a lower bound on the distance from
// the cell centre to the nearest cell that is not free (occupied, unknown, or outside the map).
// Computed with OpenCV's exact Euclidean distance transform (Felzenszwalb & Huttenlocher 2012
// style, DIST_MASK_PRECISE) between cell centres, minus half a cell diagonal, so that the value
// bounds the distance to the blocking cell's square from below.

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "sim/core/ros_map.h"

namespace millimap {

class ClearanceMap {
 public:
  // InputError if the map image is empty or not 8-bit single channel, or its resolution <= 0.
  explicit ClearanceMap(const RosMap& map);

  int rows() const { return clearance_.rows; }
  int cols() const { return clearance_.cols; }
  double resolution() const { return resolution_; }

  // Clearance of a cell (row 0 = top = largest y), m; <= 0 for cells that are not free.
  double CellClearance(int row, int col) const { return clearance_.at<float>(row, col); }
  // World position of a cell centre (x, y), m.
  Eigen::Vector2d CellCentre(int row, int col) const;
  // The cell holding `p`; false when p is outside the map.
  bool CellOf(const Eigen::Vector2d& p, int* row, int* col) const;
  // Clearance at a world point: that of its cell minus the distance to the cell centre bound
  // (half a diagonal), so a point with ClearanceAt >= c is at least c from every blocking cell.
  // Negative outside the map.
  double ClearanceAt(const Eigen::Vector2d& p) const;
  // True when every cell crossed by the segment a-b is free (no clearance), sampled every
  // quarter cell.
  bool LineOfSight(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  // True when ClearanceAt >= c everywhere along a-b (sampled every quarter cell).
  bool SegmentClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double c) const;

 private:
  cv::Mat clearance_;  // CV_32F, m
  double resolution_ = 0.05;
  Eigen::Vector3d origin_{0, 0, 0};
};

}  // namespace millimap
