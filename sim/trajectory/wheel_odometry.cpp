#include "sim/trajectory/wheel_odometry.h"

#include <algorithm>
#include <cmath>

#include "sim/core/error.h"
#include "sim/core/random.h"

namespace millimap {

// Finite: Within("()", 0, kNoBound) leaves out infinity, which Above(0) admits.
const FieldTable<DifferentialDriveErrors>& DifferentialDriveFields() {
  using D = DifferentialDriveErrors;
  const auto ratio = [] { return Within("()", 0, kNoBound); };
  static const FieldTable<DifferentialDriveErrors> table = {
      Field("wheelbase_m", &D::wheelbase_m, Within("()", 0, kNoBound, "m"),
            "nominal wheelbase b, m (LabMate: 340 mm)"),
      Field("diameter_ratio", &D::diameter_ratio, ratio(), "Ed = D_R / D_L"),
      Field("wheelbase_ratio", &D::wheelbase_ratio, ratio(), "Eb = b_actual / b_nominal"),
      Field("distance_scale", &D::distance_scale, ratio(),
            "Es = average / nominal wheel diameter (UMBmark: tape measure)"),
      Field("wheel_noise_m_per_sqrt_m", &D::wheel_noise_m_per_sqrt_m,
            Within("[)", 0, kNoBound, "m/sqrt(m)"),
            "random travel error of a wheel, std after 1 m rolled, m (Chong & Kleeman 1997)"),
  };
  return table;
}

bool DifferentialDriveErrors::IsValid(std::string* error) const {
  return CheckFields(DifferentialDriveFields(), *this, error);
}

const FieldTable<WheelOdometryOptions>& WheelOdometryFields() {
  using W = WheelOdometryOptions;
  static const FieldTable<WheelOdometryOptions> table = [] {
    const auto amcl = [](const W& w) { return w.model == W::Model::kAmcl; };
    FieldTable<W> wheels = Inline("", &W::wheels, DifferentialDriveFields());
    for (FieldEntry<W>& e : wheels) e.in_use = [amcl](const W& w) { return !amcl(w); };
    FieldTable<W> alphas = Inline("", &W::amcl, AmclOdometryFields());
    for (FieldEntry<W>& e : alphas) e.in_use = amcl;
    const FieldWord<W> profile = {
        [](const W& w) { return std::string(w.model == W::Model::kAmcl ? "amcl" : "calibrated"); },
        [](const std::string& word, W* w) {
          const std::vector<std::string>& names = OdometryProfileNames();
          if (std::find(names.begin(), names.end(), word) == names.end()) return false;
          *w = OdometryProfile(word);
          return true;
        },
        "odometry profile", "calibrated, uncalibrated or amcl"};
    return Join<W>({{WordField<W>("profile", profile,
                                  "calibrated, uncalibrated (Borenstein & Feng 1996) or amcl")},
                    wheels,
                    alphas});
  }();
  return table;
}

bool WheelOdometryOptions::IsValid(std::string* error) const {
  return CheckFields(WheelOdometryFields(), *this, error);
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
