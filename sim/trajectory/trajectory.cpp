#include "sim/core/error.h"
#include "sim/trajectory/trajectory.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace millimap {

std::string Pose2D::ToString() const {
  std::ostringstream s;
  s << "Pose2D(" << x << ", " << y << ", yaw " << yaw << ")";
  return s.str();
}

double WrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

PoseStamped MakePose(double t, const Pose2D& pose, double z) {
  return PoseStamped{t, pose.x, pose.y, z, 0, 0, std::sin(pose.yaw / 2), std::cos(pose.yaw / 2)};
}

double YawOf(const PoseStamped& p) {
  // Heading of the body x axis projected on the floor.
  const Eigen::Quaterniond q(p.qw, p.qx, p.qy, p.qz);
  const Eigen::Vector3d forward = q * Eigen::Vector3d::UnitX();
  return std::atan2(forward.y(), forward.x());
}

Eigen::Isometry3d ToIsometry(const PoseStamped& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.qw, p.qx, p.qy, p.qz).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.x, p.y, p.z);
  return t;
}

PoseStamped FromIsometry(double t, const Eigen::Isometry3d& transform) {
  const Eigen::Quaterniond q(transform.rotation());
  const Eigen::Vector3d x = transform.translation();
  return PoseStamped{t, x.x(), x.y(), x.z(), q.x(), q.y(), q.z(), q.w()};
}

PoseStamped SensorPose(const PoseStamped& body, const SensorExtrinsic& extrinsic) {
  return FromIsometry(body.t, ToIsometry(body) * extrinsic.Isometry());
}

Trajectory::Trajectory(std::vector<PoseStamped> keyframes) {
  for (const PoseStamped& k : keyframes) Append(k);
}

void Trajectory::Append(const PoseStamped& keyframe) {
  if (!keyframes_.empty() && keyframe.t < keyframes_.back().t) {
    throw std::invalid_argument("Trajectory: keyframe time goes back: " + keyframe.ToString());
  }
  keyframes_.push_back(keyframe);
}

double Trajectory::start_time() const {
  if (empty()) throw std::logic_error("Trajectory: empty");
  return keyframes_.front().t;
}

double Trajectory::end_time() const {
  if (empty()) throw std::logic_error("Trajectory: empty");
  return keyframes_.back().t;
}

PoseStamped Trajectory::PoseAt(double t) const {
  if (empty()) throw std::logic_error("Trajectory: empty");
  if (t <= keyframes_.front().t) {
    PoseStamped p = keyframes_.front();
    p.t = t;
    return p;
  }
  if (t >= keyframes_.back().t) {
    PoseStamped p = keyframes_.back();
    p.t = t;
    return p;
  }
  // First keyframe after t; the one before it is at or before t.
  const auto after = std::upper_bound(keyframes_.begin(), keyframes_.end(), t,
                                      [](double time, const PoseStamped& k) { return time < k.t; });
  const PoseStamped& b = *after;
  const PoseStamped& a = *(after - 1);
  const double span = b.t - a.t;
  const double u = span > 0 ? (t - a.t) / span : 1.0;
  const Eigen::Quaterniond qa(a.qw, a.qx, a.qy, a.qz), qb(b.qw, b.qx, b.qy, b.qz);
  const Eigen::Quaterniond q = qa.slerp(u, qb).normalized();
  return PoseStamped{t,
                     a.x + u * (b.x - a.x),
                     a.y + u * (b.y - a.y),
                     a.z + u * (b.z - a.z),
                     q.x(),
                     q.y(),
                     q.z(),
                     q.w()};
}

std::vector<PoseStamped> Trajectory::Sample(double rate_hz) const {
  if (!(rate_hz > 0)) ThrowInputError("rate_hz", "expected a rate above 0 Hz");
  std::vector<PoseStamped> poses;
  if (empty()) return poses;
  const double t0 = start_time();
  const size_t n = static_cast<size_t>(std::floor(duration() * rate_hz + 1e-9)) + 1;
  for (size_t i = 0; i < n; ++i) poses.push_back(PoseAt(t0 + static_cast<double>(i) / rate_hz));
  return poses;
}

double Trajectory::Length() const {
  double length = 0;
  for (size_t i = 1; i < keyframes_.size(); ++i) {
    const auto& a = keyframes_[i - 1];
    const auto& b = keyframes_[i];
    length += std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) +
                        (b.z - a.z) * (b.z - a.z));
  }
  return length;
}

}  // namespace millimap
