#include "sim/trajectory/pedestrian_dead_reckoning.h"

#include <cmath>
#include <stdexcept>

#include "sim/core/error.h"
#include "sim/core/random.h"

namespace millimap {

CoverageOptions HandheldOptions::WalkingRoute() {
  CoverageOptions o;
  o.planner.clearance_m = 0.25;  // as the robot: passes 0.80 m doors on the 0.1 m grid
  o.motion.max_speed_mps = 1.26;  // 1.8 Hz x 0.7 m
  o.motion.max_accel_mps2 = 1.0;
  o.motion.max_turn_rate_rps = 1.5;
  o.motion.max_angular_accel_rps2 = 4.0;
  return o;
}

const FieldTable<HandheldOptions>& HandheldFields() {
  using H = HandheldOptions;
  static const FieldTable<HandheldOptions> table = {
      Field("step_length_m", &H::step_length_m, Above(0, "m"),
            "true step length, m (1.8 Hz at 1.26 m/s)"),
      Field("chest_height_m", &H::chest_height_m, Above(0, "m"), "rig height, m"),
      Field("bob_amplitude_m", &H::bob_amplitude_m, AtLeast(0, "m"),
            "vertical bob once per step, m"),
      Field("sway_amplitude_m", &H::sway_amplitude_m, AtLeast(0, "m"),
            "sideways sway once per stride, m"),
      Field("step_length_bias", &H::step_length_bias, Above(-1),
            "relative bias of the PDR step length"),
      Field("step_length_noise", &H::step_length_noise, AtLeast(0),
            "relative std of the PDR step length per step"),
      Field("heading_noise_rad", &H::heading_noise_rad, AtLeast(0, "rad"),
            "PDR heading noise per step, rad"),
      Field("heading_random_walk_rad_per_sqrt_s", &H::heading_random_walk_rad_per_sqrt_s,
            AtLeast(0, "rad/sqrt(s)"), "gyro bias random walk, rad/sqrt(s)"),
  };
  return table;
}

// An error of the route names its key under route: ("route.max_speed_mps: ...").
bool HandheldOptions::IsValid(std::string* error) const {
  std::string route_error;
  if (!route.IsValid(&route_error)) {
    if (error) *error = "route." + route_error;
    return false;
  }
  return CheckFields(HandheldFields(), *this, error);
}

Trajectory AddWalkingMotion(const Trajectory& planar, const HandheldOptions& o) {
  Trajectory out;
  double walked = 0;
  const auto& k = planar.keyframes();
  for (size_t i = 0; i < k.size(); ++i) {
    if (i > 0) walked += std::hypot(k[i].x - k[i - 1].x, k[i].y - k[i - 1].y);
    const double yaw = YawOf(k[i]);
    const double phase = walked / o.step_length_m;  // steps taken
    const double side = o.sway_amplitude_m * std::sin(M_PI * phase);
    const double z = o.chest_height_m + o.bob_amplitude_m * std::cos(2 * M_PI * phase);
    // Sideways is +90 degrees from the heading (REP-103: y left).
    out.Append(MakePose(
        k[i].t, Pose2D{k[i].x - side * std::sin(yaw), k[i].y + side * std::cos(yaw), yaw}, z));
  }
  return out;
}

Trajectory DeadReckon(const Trajectory& planar, const HandheldOptions& o, uint64_t seed,
                      std::vector<double>* step_times) {
  Trajectory estimate;
  if (planar.empty()) return estimate;
  constexpr uint64_t kPdrStream = 0x9d2;
  Random random(seed, kPdrStream);
  const auto& k = planar.keyframes();
  Pose2D at{k.front().x, k.front().y, YawOf(k.front())};  // starts at the true pose
  estimate.Append(MakePose(k.front().t, at, o.chest_height_m));
  Eigen::Vector2d last_step(k.front().x, k.front().y);
  double walked = 0, next_step = o.step_length_m, last_time = k.front().t, gyro_bias = 0;
  for (size_t i = 1; i < k.size(); ++i) {
    const double segment = std::hypot(k[i].x - k[i - 1].x, k[i].y - k[i - 1].y);
    walked += segment;
    if (walked + 1e-9 < next_step) continue;
    // A step: from the last step's position to here (keyframes are a few cm apart).
    const Eigen::Vector2d here(k[i].x, k[i].y);
    const Eigen::Vector2d stride = here - last_step;
    const double true_length = stride.norm();
    const double true_heading = std::atan2(stride.y(), stride.x());
    const double dt = k[i].t - last_time;
    gyro_bias += random.Normal(0, o.heading_random_walk_rad_per_sqrt_s * std::sqrt(dt));
    const double heading = true_heading + gyro_bias + random.Normal(0, o.heading_noise_rad);
    const double length =
        true_length * (1 + o.step_length_bias + random.Normal(0, o.step_length_noise));
    at = Pose2D{at.x + length * std::cos(heading), at.y + length * std::sin(heading),
                WrapAngle(YawOf(k[i]) + gyro_bias)};
    estimate.Append(MakePose(k[i].t, at, o.chest_height_m));
    if (step_times) step_times->push_back(k[i].t);
    last_step = here;
    last_time = k[i].t;
    next_step += o.step_length_m;
  }
  return estimate;
}

HandheldRun SimulateHandheld(const RosMap& map, const HandheldOptions& options, uint64_t seed) {
  std::string error;
  if (!options.IsValid(&error)) ThrowInputError("HandheldOptions", error);
  HandheldRun run;
  run.route = PlanCoverageRoute(map, options.route);
  run.truth = AddWalkingMotion(run.route.trajectory, options);
  run.pdr = DeadReckon(run.route.trajectory, options, seed, &run.step_times);
  return run;
}

}  // namespace millimap
