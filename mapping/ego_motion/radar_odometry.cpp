#include "mapping/ego_motion/radar_odometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "mapping/recording_mapper.h"
#include "sim/core/error.h"
#include "sim/core/number_text.h"

namespace millimap::mapping {
namespace {

bool HasField(const StreamInfo& stream, const char* name) {
  for (const FieldSpec& f : stream.fields) {
    if (f.name == name) return true;
  }
  return false;
}

// Mean IMU yaw rate over (t0, t1]; the nearest sample when none falls inside.
bool ImuYawRate(const std::vector<ImuSample>& imu, double t0, double t1, double* rate) {
  if (imu.empty()) return false;
  double sum = 0;
  int n = 0;
  const ImuSample* nearest = &imu.front();
  for (const ImuSample& s : imu) {
    if (s.t > t0 && s.t <= t1) sum += s.wz, ++n;
    if (std::abs(s.t - t1) < std::abs(nearest->t - t1)) nearest = &s;
  }
  *rate = n > 0 ? sum / n : nearest->wz;
  return true;
}

double Yaw(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

PoseStamped ToPose(double t, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  return PoseStamped{t, pose.translation().x(), pose.translation().y(), pose.translation().z(),
                     q.x(), q.y(), q.z(), q.w()};
}

}  // namespace

EgoVelocityOptions EgoVelocityOptionsForRadar(double max_velocity_mps,
                                              double velocity_resolution_mps) {
  EgoVelocityOptions o;
  o.max_unambiguous_velocity_mps = max_velocity_mps;
  o.inlier_threshold_mps = std::max(o.inlier_threshold_mps, 0.6 * velocity_resolution_mps);
  return o;
}

const char* ToString(YawRateSource source) {
  switch (source) {
    case YawRateSource::kImu: return "imu";
    case YawRateSource::kLeverArm: return "lever-arm";
    default: return "none";
  }
}

bool RadarOdometryOptions::IsValid(std::string* error) const {
  if (!ego.IsValid(error)) return false;
  if (!(min_lever_arm_m >= 0)) {
    if (error) *error = "key 'min_lever_arm_m': expected a length >= 0 m";
    return false;
  }
  return true;
}

std::string RadarOdometry::ToString() const {
  std::ostringstream s;
  s << poses.size() << " poses from radar ego-motion, yaw rate from "
    << mapping::ToString(yaw_rate_source) << ", " << frames_without_fit
    << " frames without a fit";
  return s.str();
}

RadarOdometry EstimateRadarOdometry(const RecordingReader& run,
                                    const RadarOdometryOptions& options) {
  std::string error;
  RequireInput(options.IsValid(&error), "radar odometry options", error);
  const StreamInfo& radar = run.header().radar;
  RequireInput(radar.present && run.num_radar_frames() > 0, run.directory(),
               "radar ego-motion needs radar frames; the run has none");
  RequireInput(HasField(radar, "velocity"), run.directory(),
               "radar ego-motion needs the radar's radial velocity; the radar stream has no "
               "'velocity' field");
  const Eigen::Isometry3d body_from_sensor = radar.extrinsic.Isometry();
  const Eigen::Matrix2d r_bs = body_from_sensor.linear().topLeftCorner<2, 2>();
  const Eigen::Vector2d lever = body_from_sensor.translation().head<2>();

  RadarOdometry out;
  const bool imu = options.use_imu && !run.imu_samples().empty();
  out.yaw_rate_source = imu ? YawRateSource::kImu
                        : std::abs(lever.x()) >= options.min_lever_arm_m ? YawRateSource::kLeverArm
                                                                         : YawRateSource::kNone;
  Eigen::Vector2d last_v = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < run.num_radar_frames(); ++i) {
    const RadarFrame frame = run.ReadRadar(i);
    RadarOdometryFrame f;
    f.time = frame.time;
    f.ego = EstimateEgoVelocity(frame.points, options.ego,
                                options.seed ^ (0x9E3779B97F4A7C15ull * (i + 1)), &last_v);
    if (f.ego.valid) {
      last_v = f.ego.velocity;
    } else {
      ++out.frames_without_fit;
    }
    const Eigen::Vector2d v_sb = r_bs * last_v;  // the sensor's velocity, body axes
    const double t_prev = i > 0 ? out.frames.back().time : frame.time;
    switch (out.yaw_rate_source) {
      case YawRateSource::kImu:
        ImuYawRate(run.imu_samples(), t_prev, frame.time, &f.yaw_rate);
        break;
      case YawRateSource::kLeverArm: f.yaw_rate = v_sb.y() / lever.x(); break;
      case YawRateSource::kNone: f.yaw_rate = 0; break;
    }
    f.body_velocity = v_sb - f.yaw_rate * Eigen::Vector2d(-lever.y(), lever.x());
    if (out.yaw_rate_source == YawRateSource::kLeverArm) f.body_velocity.y() = 0;
    out.frames.push_back(f);
  }

  // The start: the truth at the first frame where there is one, else the identity.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (!run.truth_poses().empty()) {
    mapping::InterpolatePose(run.truth_poses(), out.frames.front().time,
                             std::numeric_limits<double>::infinity(), &pose);
  }
  const Eigen::Isometry3d start = pose;
  double yaw = Yaw(pose.linear());
  Eigen::Vector2d xy = pose.translation().head<2>();
  for (size_t i = 0; i < out.frames.size(); ++i) {
    if (i > 0) {
      const RadarOdometryFrame& a = out.frames[i - 1];
      const RadarOdometryFrame& b = out.frames[i];
      const double dt = b.time - a.time;
      const double omega = 0.5 * (a.yaw_rate + b.yaw_rate);
      const Eigen::Vector2d v = 0.5 * (a.body_velocity + b.body_velocity);
      const double mid = yaw + 0.5 * omega * dt;
      xy += Eigen::Rotation2Dd(mid).toRotationMatrix() * v * dt;
      yaw += omega * dt;
    }
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    // Keep the start's roll, pitch and height; turn about the world's z.
    p.linear() = Eigen::AngleAxisd(yaw - Yaw(start.linear()), Eigen::Vector3d::UnitZ()) *
                 start.linear();
    p.translation() << xy.x(), xy.y(), start.translation().z();
    out.poses.push_back(ToPose(out.frames[i].time, p));
  }
  return out;
}

std::string OdometryError::ToString() const {
  return "velocity RMSE " + FormatNumber(velocity_rmse_mps) + " m/s (mean speed " +
         FormatNumber(speed_mean_mps) + " m/s), drift " + FormatNumber(end_error_m) + " m over " +
         FormatNumber(path_length_m) + " m = " + FormatNumber(drift_per_m) + " m/m";
}

OdometryError CompareWithTruth(const RecordingReader& run, const RadarOdometry& odometry) {
  const std::vector<PoseStamped>& truth = run.truth_poses();
  RequireInput(!truth.empty(), run.directory(), "has no ground-truth poses to compare with");
  const Eigen::Isometry3d body_from_sensor = run.header().radar.extrinsic.Isometry();
  const double inf = std::numeric_limits<double>::infinity();
  auto sensor_pose = [&](double t) {
    Eigen::Isometry3d body;
    mapping::InterpolatePose(truth, t, inf, &body);
    return body * body_from_sensor;
  };
  OdometryError e;
  double sum_sq = 0, sum_speed = 0;
  int n = 0;
  const double h = 0.02;  // s, half the central difference's span
  for (const RadarOdometryFrame& f : odometry.frames) {
    const Eigen::Isometry3d s = sensor_pose(f.time);
    const Eigen::Vector3d world_v =
        (sensor_pose(f.time + h).translation() - sensor_pose(f.time - h).translation()) / (2 * h);
    const Eigen::Vector2d v_true = (s.linear().transpose() * world_v).head<2>();
    sum_speed += v_true.norm();
    if (!f.ego.valid) continue;
    sum_sq += (f.ego.velocity - v_true).squaredNorm();
    ++n;
  }
  e.velocity_rmse_mps = n > 0 ? std::sqrt(sum_sq / n) : std::numeric_limits<double>::quiet_NaN();
  e.speed_mean_mps = odometry.frames.empty() ? 0 : sum_speed / odometry.frames.size();
  Eigen::Vector3d last = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < odometry.frames.size(); ++i) {
    Eigen::Isometry3d body;
    mapping::InterpolatePose(truth, odometry.frames[i].time, inf, &body);
    if (i > 0) e.path_length_m += (body.translation() - last).head<2>().norm();
    last = body.translation();
  }
  if (!odometry.poses.empty()) {
    const PoseStamped& p = odometry.poses.back();
    e.end_error_m = (Eigen::Vector2d(p.x, p.y) - last.head<2>()).norm();
  }
  e.drift_per_m = e.path_length_m > 0 ? e.end_error_m / e.path_length_m : 0;
  return e;
}

}  // namespace millimap::mapping
