#pragma once
// The likelihood-field sensor model of a planar range scan (Thrun, Burgard & Fox, Probabilistic
// Robotics, 2005, table 6.3), as ROS amcl implements it (amcl_laser.cpp,
// AMCLLaser::LikelihoodFieldModel; map_cspace.cpp):
//   - the map is pre-processed into the distance from every cell to the nearest occupied cell,
//     capped at max_dist (laser_likelihood_max_dist); a beam end off the map counts max_dist;
//   - each of at most max_beams beams (evenly strided over the scan) whose range is below
//     range_max gives pz = z_hit exp(-d^2 / (2 sigma_hit^2)) + z_rand / range_max, d the
//     distance at its end point;
//   - the scan's weight is amcl's ad hoc combination p = 1 + sum pz^3 (amcl's comment: "an ad-hoc
//     weighting scheme for combining beam probs; works well, though...").
// Defaults are amcl's (ROS wiki, amcl parameters).

#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "mapping/localization/range_scan.h"
#include "mapping/sensor_track.h"
#include "sim/core/ros_map.h"

namespace millimap::mapping {

struct LikelihoodFieldOptions {
  double z_hit = 0.95;      // laser_z_hit
  double z_rand = 0.05;     // laser_z_rand
  double sigma_hit = 0.2;   // laser_sigma_hit, m
  double max_dist = 2.0;    // laser_likelihood_max_dist, m
  int max_beams = 30;       // laser_max_beams

  bool IsValid(std::string* error) const;  // error names the field
};

class LikelihoodField {
 public:
  // `map`: any ROS map (its occupied cells by its thresholds; yaw 0). Throws InputError when the
  // options are invalid, the map is rotated or has no occupied and no free cell.
  LikelihoodField(const RosMap& map, const LikelihoodFieldOptions& options = {});

  // Distance (m) from the world point to the nearest occupied cell, capped at max_dist.
  double DistanceAt(double x, double y) const;

  // The weight of `scan` taken from `sensor` (the sensor's pose in the world), amcl's
  // p = 1 + sum pz^3.
  double ScanWeight(const RangeScan& scan, const Pose2& sensor) const;

  // Centres of the map's free cells: where amcl draws uniform poses.
  const std::vector<Eigen::Vector2d>& free_cells() const { return free_cells_; }
  const LikelihoodFieldOptions& options() const { return options_; }

 private:
  LikelihoodFieldOptions options_;
  double resolution_ = 0;
  Eigen::Vector2d origin_{0, 0};
  cv::Mat distance_;  // CV_32F, m, row 0 = top
  std::vector<Eigen::Vector2d> free_cells_;
};

}  // namespace millimap::mapping
