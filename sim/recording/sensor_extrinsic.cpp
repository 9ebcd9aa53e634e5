#include "sim/recording/sensor_extrinsic.h"

#include <cmath>

#include "sim/core/error.h"
#include "sim/core/number_text.h"

namespace millimap {
namespace {

// Why `e` is no extrinsic, or "" when it is one.
std::string Check(const std::vector<double>& e) {
  if (e.size() != 7) {
    return "expected 7 numbers x y z qx qy qz qw, got " + std::to_string(e.size());
  }
  for (const double v : e) {
    if (!std::isfinite(v)) return "expected finite numbers x y z qx qy qz qw";
  }
  const double norm = std::sqrt(e[3] * e[3] + e[4] * e[4] + e[5] * e[5] + e[6] * e[6]);
  if (!(std::abs(norm - 1) < SensorExtrinsic::kUnitTolerance)) {
    return "expected a unit quaternion qx qy qz qw, its norm is " + FormatNumber(norm);
  }
  return "";
}

}  // namespace

SensorExtrinsic SensorExtrinsic::FromNumbers(const std::vector<double>& e,
                                             const std::string& where) {
  const std::string error = Check(e);
  if (!error.empty()) ThrowInputError(where, error);
  // Eigen's constructor takes w first; the stored coefficients are x y z w.
  return SensorExtrinsic(Eigen::Vector3d(e[0], e[1], e[2]),
                         Eigen::Quaterniond(e[6], e[3], e[4], e[5]));
}

SensorExtrinsic SensorExtrinsic::FromIsometry(const Eigen::Isometry3d& body_T_sensor) {
  return SensorExtrinsic(body_T_sensor.translation(), Eigen::Quaterniond(body_T_sensor.linear()));
}

std::vector<double> SensorExtrinsic::Numbers() const {
  const Eigen::Vector3d& t = translation_;
  const Eigen::Quaterniond& q = rotation_;
  return {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
}

Eigen::Isometry3d SensorExtrinsic::Isometry() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rotation_.normalized().toRotationMatrix();
  t.translation() = translation_;
  return t;
}

bool SensorExtrinsic::operator==(const SensorExtrinsic& o) const {
  return translation_ == o.translation_ && rotation_.coeffs() == o.rotation_.coeffs();
}

}  // namespace millimap
