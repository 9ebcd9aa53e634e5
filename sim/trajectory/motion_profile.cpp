#include "sim/trajectory/motion_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/core/error.h"

namespace millimap {

const FieldTable<MotionLimits>& MotionLimitsFields() {
  using M = MotionLimits;
  static const FieldTable<MotionLimits> table = {
      Field("max_speed_mps", &M::max_speed_mps, Above(0, "m/s"), "speed cap, m/s"),
      Field("max_accel_mps2", &M::max_accel_mps2, Above(0, "m/s^2"),
            "linear acceleration and braking, m/s^2"),
      Field("max_turn_rate_rps", &M::max_turn_rate_rps, Above(0, "rad/s"), "yaw rate cap, rad/s"),
      Field("max_angular_accel_rps2", &M::max_angular_accel_rps2, Above(0, "rad/s^2"),
            "yaw acceleration on turns on the spot, rad/s^2"),
  };
  return table;
}

bool MotionLimits::IsValid(std::string* error) const {
  auto fail = [&](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (!CheckFields(MotionLimitsFields(), *this, error)) return false;
  if (!(sample_step_m > 0)) return fail("sample_step_m: expected > 0 m");
  if (!(sample_step_s > 0)) return fail("sample_step_s: expected > 0 s");
  return true;
}

namespace {

struct Station {
  Eigen::Vector3d pose;  // x, y, heading
  double cap = 0;        // speed cap on the interval that ends here, m/s
  double ds = 0;         // length of that interval, m
  double v = 0;          // speed here, m/s
};

void CheckLimits(const MotionLimits& limits) {
  std::string error;
  if (!limits.IsValid(&error)) ThrowInputError("MotionLimits", error);
}

// Lines and arcs between two turns on the spot: at rest at both ends.
void AppendRun(const std::vector<const DrivePrimitive*>& run, const MotionLimits& limits, double z,
               Trajectory* trajectory) {
  if (run.empty()) return;
  std::vector<Station> st;
  st.push_back(Station{run.front()->At(0), 0, 0, 0});
  for (const DrivePrimitive* p : run) {
    const double cap =
        p->kind == DrivePrimitive::Kind::kArc
            ? std::min(limits.max_speed_mps, limits.max_turn_rate_rps / std::abs(p->curvature))
            : limits.max_speed_mps;
    const int n = std::max(1, static_cast<int>(std::ceil(p->length / limits.sample_step_m)));
    for (int i = 1; i <= n; ++i) {
      st.push_back(Station{p->At(p->length * i / n), cap, p->length / n, 0});
    }
  }
  // Speed at a station: at most the caps of both intervals around it; zero at the ends.
  for (size_t i = 1; i + 1 < st.size(); ++i) st[i].v = std::min(st[i].cap, st[i + 1].cap);
  st.back().v = 0;
  const double a = limits.max_accel_mps2;
  for (size_t i = 1; i < st.size(); ++i) {
    st[i].v = std::min(st[i].v, std::sqrt(st[i - 1].v * st[i - 1].v + 2 * a * st[i].ds));
  }
  for (size_t i = st.size() - 1; i > 0; --i) {
    st[i - 1].v = std::min(st[i - 1].v, std::sqrt(st[i].v * st[i].v + 2 * a * st[i].ds));
  }
  double t = trajectory->end_time();
  for (size_t i = 1; i < st.size(); ++i) {
    // Constant acceleration over the interval: dt = 2 ds / (v0 + v1).
    const double v_sum = st[i - 1].v + st[i].v;
    if (st[i].ds <= 0) continue;
    t += v_sum > 0 ? 2 * st[i].ds / v_sum : std::sqrt(4 * st[i].ds / a);
    trajectory->Append(MakePose(t, Pose2D{st[i].pose.x(), st[i].pose.y(), st[i].pose.z()}, z));
  }
}

}  // namespace

void AppendTurn(double turn, const MotionLimits& limits, Trajectory* trajectory) {
  CheckLimits(limits);
  if (trajectory->empty()) throw std::logic_error("AppendTurn: empty trajectory");
  const PoseStamped from = trajectory->keyframes().back();
  const double yaw0 = YawOf(from);
  const double angle = std::abs(turn), sign = turn < 0 ? -1 : 1;
  if (angle < 1e-12) return;
  // Trapezoid: accelerate at alpha to omega_peak, cruise, brake (a triangle for small turns).
  const double alpha = limits.max_angular_accel_rps2;
  const double peak = std::min(limits.max_turn_rate_rps, std::sqrt(alpha * angle));
  const double t_acc = peak / alpha;
  const double cruise = (angle - peak * t_acc) / peak;
  const double total = 2 * t_acc + cruise;
  auto angle_at = [&](double t) {
    if (t < t_acc) return 0.5 * alpha * t * t;
    if (t < t_acc + cruise) return 0.5 * peak * t_acc + peak * (t - t_acc);
    const double left = total - t;
    return angle - 0.5 * alpha * left * left;
  };
  const int n = std::max(2, static_cast<int>(std::ceil(total / limits.sample_step_s)));
  for (int i = 1; i <= n; ++i) {
    const double t = total * i / n;
    trajectory->Append(
        MakePose(from.t + t, Pose2D{from.x, from.y, yaw0 + sign * angle_at(t)}, from.z));
  }
}

void AppendDwell(double duration_s, const MotionLimits& limits, Trajectory* trajectory) {
  CheckLimits(limits);
  if (trajectory->empty()) throw std::logic_error("AppendDwell: empty trajectory");
  if (duration_s <= 0) return;
  PoseStamped p = trajectory->keyframes().back();
  p.t += duration_s;
  trajectory->Append(p);
}

void AppendDrive(const std::vector<DrivePrimitive>& path, const MotionLimits& limits, double z,
                 double start_time, Trajectory* trajectory) {
  CheckLimits(limits);
  if (path.empty()) return;
  if (trajectory->empty()) {
    const Eigen::Vector3d p0 = path.front().At(0);
    const double h0 = path.front().heading;
    trajectory->Append(MakePose(start_time, Pose2D{p0.x(), p0.y(), h0}, z));
  }
  std::vector<const DrivePrimitive*> run;
  for (const DrivePrimitive& p : path) {
    if (p.kind == DrivePrimitive::Kind::kTurn) {
      AppendRun(run, limits, z, trajectory);
      run.clear();
      AppendTurn(p.turn, limits, trajectory);
    } else if (p.length > 0) {
      run.push_back(&p);
    }
  }
  AppendRun(run, limits, z, trajectory);
}

}  // namespace millimap
