#pragma once
// Odometry from a radar's Doppler for recordings without any (hand-held rigs, many datasets):
// each radar frame's ego-velocity (radar_ego_velocity.h) becomes the body's planar velocity
// through the sensor's extrinsic, and is integrated with a yaw rate into body poses (the
// poses_odom of the Recording).
//
// Lever arm: the sensor at r (body frame) moves with v_s = v_b + omega z x r, so
// v_b = R_bs v_s - omega (-r_y, r_x). The yaw rate omega comes from
//   - the IMU (imu.txt), the mean of wz over the frame interval, where the recording has one
//     (Doer & Trommer 2020 fuse the two likewise; we integrate, no filter);
//   - else, for a ground robot (non-holonomic: no lateral body velocity), the lateral part of
//     the sensor's velocity, omega = (R_bs v_s)_y / r_x, where the radar sits at least
//     `min_lever_arm_m` ahead of or behind the body origin (Kellner et al. 2013 use the same
//     constraint for a single radar);
//   - else none: the heading stays as it started (the report says so).
// Poses are integrated with the trapezoid rule between frames; a frame without a fit keeps the
// last velocity. The first pose is the ground truth at the first frame where the recording has
// one (as the simulator's wheel odometry starts), else the identity.

#include <Eigen/Core>

#include <string>
#include <vector>

#include "mapping/ego_motion/radar_ego_velocity.h"
#include "sim/recording/recording_reader.h"

namespace millimap::mapping {

// Ego-velocity options for a radar whose Doppler is unambiguous within +-`max_velocity_mps`
// and quantised to `velocity_resolution_mps` bins (RadarConfig::MaxVelocity and
// VelocityResolution): wraps are considered, and the inlier threshold is 0.6 bins (half a bin
// of quantisation plus angle noise), at least the default.
EgoVelocityOptions EgoVelocityOptionsForRadar(double max_velocity_mps,
                                              double velocity_resolution_mps);

enum class YawRateSource { kImu, kLeverArm, kNone };
const char* ToString(YawRateSource source);  // "imu", "lever-arm", "none"

struct RadarOdometryOptions {
  EgoVelocityOptions ego;
  uint64_t seed = 1;             // RANSAC draws: frame i uses stream i of this seed
  bool use_imu = true;           // the IMU's yaw rate where the recording has one
  double min_lever_arm_m = 0.05; // m; |r_x| below this gives no yaw rate from the lever arm

  bool IsValid(std::string* error) const;
};

struct RadarOdometryFrame {
  double time = 0;
  EgoVelocity ego;                                         // the sensor's, in its frame
  Eigen::Vector2d body_velocity = Eigen::Vector2d::Zero();  // in the body frame, m/s
  double yaw_rate = 0;                                      // rad/s
};

struct RadarOdometry {
  std::vector<PoseStamped> poses;          // the body's, one per radar frame
  std::vector<RadarOdometryFrame> frames;  // per radar frame
  YawRateSource yaw_rate_source = YawRateSource::kNone;
  size_t frames_without_fit = 0;           // kept the last velocity
  std::string ToString() const;
};

// InputError naming the recording when it has no radar frames or its radar stream has no
// velocity field (then nothing measures the motion).
RadarOdometry EstimateRadarOdometry(const RecordingReader& run,
                                    const RadarOdometryOptions& options);

// How an odometry compares with the run's ground truth over the radar frames: the error of
// the sensor's velocity (truth: central differences of the truth poses, expressed in the
// sensor frame) and the end-point drift per metre travelled.
struct OdometryError {
  double velocity_rmse_mps = 0;  // |v_est - v_true| over frames with a fit
  double speed_mean_mps = 0;     // mean true sensor speed, for scale
  double path_length_m = 0;      // of the truth between the first and last frame
  double end_error_m = 0;        // |p_est - p_true| at the last frame (both from the same start)
  double drift_per_m = 0;        // end_error_m / path_length_m
  std::string ToString() const;
};
// InputError when the run has no truth poses.
OdometryError CompareWithTruth(const RecordingReader& run, const RadarOdometry& odometry);

}  // namespace millimap::mapping
