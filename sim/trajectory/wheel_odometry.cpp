#include "sim/trajectory/wheel_odometry.h"

#include <cmath>

#include "sim/core/error.h"
#include "sim/core/random.h"

namespace millimap {

bool DifferentialDriveErrors::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (!(wheelbase_m > 0) || !std::isfinite(wheelbase_m)) {
    return fail("key 'wheelbase_m': expected a wheelbase > 0 m");
  }
  for (double ratio : {diameter_ratio, wheelbase_ratio, distance_scale}) {
    if (!(ratio > 0) || !std::isfinite(ratio)) {
      return fail(
          "keys 'diameter_ratio', 'wheelbase_ratio', 'distance_scale': expected ratios > 0");
    }
  }
  if (!(wheel_noise_m_per_sqrt_m >= 0) || !std::isfinite(wheel_noise_m_per_sqrt_m)) {
    return fail("key 'wheel_noise_m_per_sqrt_m': expected a value >= 0 m/sqrt(m)");
  }
  return true;
}

bool WheelOdometryOptions::IsValid(std::string* error) const {
  return model == Model::kAmcl ? amcl.IsValid(error) : wheels.IsValid(error);
}

const std::vector<std::string>& OdometryProfileNames() {
  static const std::vector<std::string> names{"calibrated", "uncalibrated", "amcl"};
  return names;
}

WheelOdometryOptions OdometryProfile(const std::string& name) {
  WheelOdometryOptions o;  // calibrated
  if (name == "calibrated") return o;
  if (name == "uncalibrated") {
    // Borenstein & Feng 1996: the LabMate's measured corrections, 340 -> 336.17 mm and
    // D_R / D_L 1.00000 -> 1.00084.
    o.wheels.diameter_ratio = 1.00084;
    o.wheels.wheelbase_ratio = 336.17 / 340.0;
    return o;
  }
  if (name == "amcl") {
    o.model = WheelOdometryOptions::Model::kAmcl;
    return o;
  }
  ThrowInputError("odometry profile '" + name + "'", "expected calibrated, uncalibrated or amcl");
}

Trajectory SimulateDifferentialDriveOdometry(const Trajectory& truth,
                                             const DifferentialDriveErrors& e, Random& random) {
  Trajectory odom;
  if (truth.empty()) return odom;
  const auto& k = truth.keyframes();
  // Encoder travel per true travel of each wheel: D_nominal / D_wheel (1 / Borenstein & Feng's
  // correction factors c_R, c_L).
  const double right_gain = (e.diameter_ratio + 1) / (2 * e.diameter_ratio * e.distance_scale);
  const double left_gain = (e.diameter_ratio + 1) / (2 * e.distance_scale);
  const double half_track = 0.5 * e.wheelbase_ratio * e.wheelbase_m;  // actual b / 2
  const double k_var = e.wheel_noise_m_per_sqrt_m * e.wheel_noise_m_per_sqrt_m;
  double x = k.front().x, y = k.front().y, yaw = YawOf(k.front());
  odom.Append(MakePose(k.front().t, Pose2D{x, y, yaw}, k.front().z));
  double previous_yaw = yaw;
  for (size_t i = 1; i < k.size(); ++i) {
    // The body's motion: turn dtheta, and ds along the heading halfway through it.
    const double true_yaw = YawOf(k[i]);
    const double turn = WrapAngle(true_yaw - previous_yaw);
    const double mid = previous_yaw + 0.5 * turn;
    const double ds = (k[i].x - k[i - 1].x) * std::cos(mid) + (k[i].y - k[i - 1].y) * std::sin(mid);
    previous_yaw = true_yaw;
    const double s_right = ds + half_track * turn, s_left = ds - half_track * turn;
    double m_right = right_gain * s_right, m_left = left_gain * s_left;
    if (k_var > 0) {
      m_right += random.Normal(0, std::sqrt(k_var * std::abs(s_right)));
      m_left += random.Normal(0, std::sqrt(k_var * std::abs(s_left)));
    }
    const double step = 0.5 * (m_right + m_left);
    const double odom_turn = (m_right - m_left) / e.wheelbase_m;
    x += step * std::cos(yaw + 0.5 * odom_turn);
    y += step * std::sin(yaw + 0.5 * odom_turn);
    yaw = WrapAngle(yaw + odom_turn);
    odom.Append(MakePose(k[i].t, Pose2D{x, y, yaw}, k[i].z));
  }
  return odom;
}

Trajectory SimulateWheelOdometry(const Trajectory& truth, const WheelOdometryOptions& options,
                                 uint64_t seed) {
  std::string error;
  if (!options.IsValid(&error)) ThrowInputError("WheelOdometryOptions", error);
  constexpr uint64_t kOdometryStream = 0x0d0e7e7;  // this generator's stream of `seed`
  Random random(seed, kOdometryStream);
  if (options.model == WheelOdometryOptions::Model::kAmcl) {
    return SimulateAmclOdometry(truth, options.amcl, random);
  }
  return SimulateDifferentialDriveOdometry(truth, options.wheels, random);
}

}  // namespace millimap
