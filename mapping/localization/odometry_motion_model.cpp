#include "mapping/localization/odometry_motion_model.h"

#include <algorithm>
#include <cmath>

namespace millimap::mapping {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

bool OdometryMotionOptions::IsValid(std::string* error) const {
  if (alpha1 >= 0 && alpha2 >= 0 && alpha3 >= 0 && alpha4 >= 0) return true;
  if (error != nullptr) *error = "alpha1..alpha4: expected non-negative noise parameters";
  return false;
}

double AngleDiff(double a, double b) {
  double d = std::remainder(a - b, 2 * kPi);  // in [-pi, pi]
  if (d <= -kPi) d += 2 * kPi;
  return d;
}

OdometryMotion DecomposeOdometry(const Pose2& from, const Pose2& to) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  OdometryMotion m;
  m.trans = std::hypot(dx, dy);
  // amcl: "Avoid computing a bearing from two poses that are extremely near each other (happens
  // on in-place rotation)."
  m.rot1 = m.trans < 0.01 ? 0.0 : AngleDiff(std::atan2(dy, dx), from.yaw);
  m.rot2 = AngleDiff(AngleDiff(to.yaw, from.yaw), m.rot1);
  m.rot1_noise = std::min(std::abs(AngleDiff(m.rot1, 0.0)), std::abs(AngleDiff(m.rot1, kPi)));
  m.rot2_noise = std::min(std::abs(AngleDiff(m.rot2, 0.0)), std::abs(AngleDiff(m.rot2, kPi)));
  return m;
}

Pose2 SampleOdometryMotion(const Pose2& pose, const OdometryMotion& m,
                           const OdometryMotionOptions& o, Random& rng) {
  const double t2 = m.trans * m.trans;
  const double r1 = m.rot1_noise * m.rot1_noise, r2 = m.rot2_noise * m.rot2_noise;
  const double rot1 = AngleDiff(m.rot1, rng.Normal(0, std::sqrt(o.alpha1 * r1 + o.alpha2 * t2)));
  const double trans = m.trans - rng.Normal(0, std::sqrt(o.alpha3 * t2 + o.alpha4 * (r1 + r2)));
  const double rot2 = AngleDiff(m.rot2, rng.Normal(0, std::sqrt(o.alpha1 * r2 + o.alpha2 * t2)));
  Pose2 out;
  out.x = pose.x + trans * std::cos(pose.yaw + rot1);
  out.y = pose.y + trans * std::sin(pose.yaw + rot1);
  out.yaw = AngleDiff(pose.yaw + rot1 + rot2, 0.0);
  return out;
}

}  // namespace millimap::mapping
