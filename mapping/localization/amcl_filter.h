#pragma once
// Adaptive Monte Carlo localisation as ROS amcl runs it (amcl_node.cpp; pf.c, pf_kdtree.c of
// the ROS navigation stack), on a LikelihoodField (likelihood_field.h) with the corrected
// odometry model (odometry_motion_model.h):
//   - a filter update happens when the odometry has moved more than update_min_d along x or y
//     or turned more than update_min_a since the last one (and on the first scan): every
//     particle is moved by the sampled motion model, then weighted by the scan;
//   - every resample_interval-th update resamples with KLD sampling (Fox, "Adapting the sample
//     size in particle filters through KLD-sampling", IJRR 2003): particles are drawn until
//     their count reaches the bound n = (k - 1) / (2 err) (1 - 2 / (9 (k - 1)) +
//     sqrt(2 / (9 (k - 1))) z)^3, k the number of occupied histogram bins (0.5 m x 0.5 m x
//     10 deg), clamped to [min_particles, max_particles]. As in pf.c, z is kld_z itself (0.99
//     used as the normal quantile, not its 99 % point);
//   - recovery (random particles from the map's free space at the rate 1 - w_fast / w_slow of
//     the short- and long-term mean weights; table 8.3 of Probabilistic Robotics) is off with
//     amcl's default alphas of 0;
//   - the estimate is the weighted mean of the heaviest cluster of particles, clusters being
//     the connected groups of occupied histogram bins (the yaw bins wrapping at +-pi, as a
//     cloud in pf.c, whose headings are never wrapped, is never cut there).
// Initialisation draws max_particles poses from a Gaussian belief (amcl's initial pose).

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "mapping/localization/likelihood_field.h"
#include "mapping/localization/odometry_motion_model.h"
#include "mapping/sensor_track.h"
#include "sim/core/random.h"

namespace millimap::mapping {

struct AmclOptions {
  int min_particles = 100;             // min_particles
  int max_particles = 5000;            // max_particles
  double kld_err = 0.01;               // kld_err
  double kld_z = 0.99;                 // kld_z
  double bin_xy_m = 0.5;               // pf.c histogram bin, m
  double bin_yaw_rad = 10 * 3.14159265358979323846 / 180;  // pf.c histogram bin, 10 deg
  double update_min_d = 0.2;           // update_min_d, m
  double update_min_a = 3.14159265358979323846 / 6;        // update_min_a, rad
  int resample_interval = 2;           // resample_interval
  double recovery_alpha_slow = 0.0;    // recovery_alpha_slow (amcl's default: off)
  double recovery_alpha_fast = 0.0;    // recovery_alpha_fast (amcl's default: off)
  OdometryMotionOptions motion;        // odom_alpha1..4
  Pose2 sensor_in_body;                // the scan sensor's planar pose in the body frame

  bool IsValid(std::string* error) const;  // error names the field
};

struct Particle {
  Pose2 pose;
  double weight = 0;
};

class AmclFilter {
 public:
  // `field` must outlive the filter. InputError when the options are invalid.
  AmclFilter(const LikelihoodField& field, const AmclOptions& options, uint64_t seed);

  // max_particles poses drawn from N(mean, diag(sigma^2)) (x, y in m, yaw in rad).
  void Initialize(const Pose2& mean, const Eigen::Vector3d& sigma);

  // One scan with the odometry's body pose at its time. Returns true when the filter updated.
  bool Update(const Pose2& odometry, const RangeScan& scan);

  // The body pose in the world frame at the latest odometry given to Update: the last filter
  // update's estimate carried on by the odometry since (what amcl's map-to-odom transform gives
  // between updates).
  Pose2 Estimate() const;
  size_t particle_count() const { return particles_.size(); }
  int updates() const { return updates_; }
  const std::vector<Particle>& particles() const { return particles_; }

 private:
  void Weigh(const RangeScan& scan);
  void Resample();
  void UpdateEstimate();
  Pose2 RandomFreePose();

  const LikelihoodField& field_;
  AmclOptions options_;
  Random rng_;
  std::vector<Particle> particles_;
  Pose2 last_odometry_;    // at the last filter update
  Pose2 latest_odometry_;  // at the latest Update call
  bool has_odometry_ = false;
  int updates_ = 0;
  double w_slow_ = 0, w_fast_ = 0;
  Pose2 estimate_;
};

// KLD-sampling's particle bound for k occupied bins (pf.c pf_resample_limit).
int KldParticleLimit(int k, const AmclOptions& options);

}  // namespace millimap::mapping
