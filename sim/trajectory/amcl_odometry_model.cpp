#include "sim/trajectory/amcl_odometry_model.h"

#include <algorithm>
#include <cmath>

namespace millimap {

const FieldTable<AmclOdometryNoise>& AmclOdometryFields() {
  using A = AmclOdometryNoise;
  static const FieldTable<AmclOdometryNoise> table = {
      Field("alpha1", &A::alpha1, AtLeast(0), "rotation noise from rotation, rad^2/rad^2"),
      Field("alpha2", &A::alpha2, AtLeast(0), "rotation noise from translation, rad^2/m^2"),
      Field("alpha3", &A::alpha3, AtLeast(0), "translation noise from translation, m^2/m^2"),
      Field("alpha4", &A::alpha4, AtLeast(0), "translation noise from rotation, m^2/rad^2"),
      Field("update_min_d", &A::update_min_d, Above(0, "m"), "m moved between increments"),
      Field("update_min_a", &A::update_min_a, Above(0, "rad"), "rad turned between increments"),
  };
  return table;
}

bool AmclOdometryNoise::IsValid(std::string* error) const {
  return CheckFields(AmclOdometryFields(), *this, error);
}

OdometryIncrement IncrementBetween(const Pose2D& from, const Pose2D& to) {
  OdometryIncrement d;
  const double dx = to.x - from.x, dy = to.y - from.y;
  d.trans = std::hypot(dx, dy);
  // AMCL: no rotation before a translation shorter than 1 cm (its direction is noise).
  d.rot1 = d.trans < 0.01 ? 0.0 : WrapAngle(std::atan2(dy, dx) - from.yaw);
  d.rot2 = WrapAngle(to.yaw - from.yaw - d.rot1);
  return d;
}

Pose2D ApplyIncrement(const Pose2D& pose, const OdometryIncrement& d) {
  return Pose2D{pose.x + d.trans * std::cos(pose.yaw + d.rot1),
                pose.y + d.trans * std::sin(pose.yaw + d.rot1),
                WrapAngle(pose.yaw + d.rot1 + d.rot2)};
}

namespace {

Pose2D Planar(const PoseStamped& p) { return Pose2D{p.x, p.y, YawOf(p)}; }

// Rotation folded so that driving backwards counts as a small rotation (amcl_odom.cpp).
double FoldedRotation(double rot) {
  return std::min(std::abs(WrapAngle(rot)), std::abs(WrapAngle(rot - M_PI)));
}

OdometryIncrement Perturb(const OdometryIncrement& d, const AmclOdometryNoise& o, Random& random) {
  const double r1 = FoldedRotation(d.rot1), r2 = FoldedRotation(d.rot2);
  const double t2 = d.trans * d.trans;
  OdometryIncrement n;
  n.rot1 = WrapAngle(d.rot1 - random.Normal(0, std::sqrt(o.alpha1 * r1 * r1 + o.alpha2 * t2)));
  n.trans = d.trans - random.Normal(0, std::sqrt(o.alpha3 * t2 + o.alpha4 * (r1 * r1 + r2 * r2)));
  n.rot2 = WrapAngle(d.rot2 - random.Normal(0, std::sqrt(o.alpha1 * r2 * r2 + o.alpha2 * t2)));
  return n;
}

}  // namespace

Trajectory SimulateAmclOdometry(const Trajectory& truth, const AmclOdometryNoise& noise,
                                Random& random) {
  Trajectory odom;
  if (truth.empty()) return odom;
  const auto& k = truth.keyframes();
  Pose2D last_truth = Planar(k.front());
  Pose2D estimate = last_truth;  // odometry starts at the true pose
  odom.Append(MakePose(k.front().t, estimate, k.front().z));
  double moved = 0, turned = 0;
  for (size_t i = 1; i < k.size(); ++i) {
    moved += std::hypot(k[i].x - k[i - 1].x, k[i].y - k[i - 1].y);
    turned += std::abs(WrapAngle(YawOf(k[i]) - YawOf(k[i - 1])));
    const bool last = i + 1 == k.size();
    // (A nanometre of slack, so keyframes exactly update_min_d apart trigger every time.)
    const bool due = moved + 1e-9 >= noise.update_min_d || turned + 1e-9 >= noise.update_min_a;
    if (!due && !last) continue;
    const Pose2D now = Planar(k[i]);
    estimate = ApplyIncrement(estimate, Perturb(IncrementBetween(last_truth, now), noise, random));
    odom.Append(MakePose(k[i].t, estimate, k[i].z));
    last_truth = now;
    moved = turned = 0;
  }
  return odom;
}

}  // namespace millimap
