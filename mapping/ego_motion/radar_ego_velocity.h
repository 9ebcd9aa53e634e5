#pragma once
// The radar's own velocity from one frame's Doppler (Kellner et al., "Instantaneous ego-motion
// estimation using Doppler radar", ITSC 2013; Doer & Trommer, "An EKF based approach to radar
// inertial odometry", MFI 2020): a static target in the unit direction u (sensor frame) has the
// radial velocity v_r = -u . v_s, v_s the sensor's velocity. Moving targets and multipath
// ghosts do not fit, so v_s is found by RANSAC over pairs of points (two equations in v_x, v_y;
// a planar sensor, v_z = 0, with u's elevation foreshortening kept: u_xy = (x, y) / |p|), then
// refined by least squares over the inliers.
//
// TDM-MIMO ambiguity: with N_tx time-multiplexed transmitters the Doppler is unambiguous only
// within +-v_max = lambda / (4 N_tx T_chirp); a measured v_r stands for v_r + 2 k v_max. With
// v_max given, residuals are wrapped into [-v_max, v_max), each sampled pair is tried with the
// wraps k in {-1, 0, 1}, and inliers are unwrapped to their nearest image before the fit. Of
// equally supported hypotheses the one nearest the prior (the last frame's velocity) wins.

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "sim/recording/recording.h"

namespace millimap::mapping {

struct EgoVelocityOptions {
  double min_range_m = 0.3;     // m; nearer points are dropped (TX-RX coupling, near field)
  double max_azimuth_rad = 1.22;  // |azimuth| beyond 70 deg is dropped: the array's angle
                                  // estimate degrades toward endfire
  int ransac_iterations = 50;   // pairs drawn: 1 - (1 - 0.5^2)^50 > 0.999 at half outliers
  // |residual| below this is an inlier, m/s. Doppler is quantised to one bin (2 v_max / loops)
  // by TI's demo: callers that know the bin set 0.6 bins (half a bin plus angle noise).
  double inlier_threshold_mps = 0.2;
  double max_unambiguous_velocity_mps = 0;  // v_max; 0: no wrap considered
  int min_inliers = 5;          // fewer: no estimate for the frame
  // Hypotheses faster than the platform can move are aliases of the Doppler wrap, not motion.
  // 2.5 m/s: the fastest walk of healthy adults (Bohannon, "Comfortable and maximum walking
  // speed of adults aged 20-79 years", Age and Ageing 26(1), 1997: at most 2.53 m/s), above
  // what indoor robots and hand-held rigs reach. 0: no limit.
  double max_speed_mps = 2.5;

  bool IsValid(std::string* error) const;  // error names the key
};

struct EgoVelocity {
  bool valid = false;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // sensor's, in its frame, m/s
  int points = 0;                 // points used (after range and azimuth gates)
  int inliers = 0;
  double residual_rms_mps = 0;    // of the inliers
};

// The sensor's velocity from `points` (radar frame). `prior` (may be null) breaks ties between
// hypotheses. Deterministic for a given `seed`.
EgoVelocity EstimateEgoVelocity(const std::vector<RadarPoint>& points,
                                const EgoVelocityOptions& options, uint64_t seed,
                                const Eigen::Vector2d* prior = nullptr);

}  // namespace millimap::mapping
