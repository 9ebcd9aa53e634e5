#include "tools/config/trajectory_config.h"

#include <optional>
#include <string>
#include <vector>

#include "sim/core/config_node.h"

namespace millimap::config {
namespace {

// Reads `key` into `value` when present.
template <typename T>
void Read(const ConfigNode& node, const char* key, T* value) {
  *value = node.Get<T>(key, *value);
}

template <typename Options>
void Validate(const ConfigNode& node, const Options& options) {
  std::string error;
  if (!options.IsValid(&error)) node.Fail(error);
}

void ReadCoverage(const ConfigNode& n, CoverageOptions* o) {
  if (n.IsNull()) return;
  n.RequireMap();
  n.RejectUnknownKeys({"clearance_m", "cell_m", "preferred_clearance_m", "clearance_weight",
                       "max_radius_m", "min_radius_m", "max_fillet_turn_rad", "max_speed_mps",
                       "max_accel_mps2", "max_turn_rate_rps", "max_angular_accel_rps2",
                       "goal_spacing_m", "coverage_radius_m", "body_height_m", "start"});
  Read(n, "clearance_m", &o->planner.clearance_m);
  Read(n, "cell_m", &o->planner.cell_m);
  Read(n, "preferred_clearance_m", &o->planner.preferred_clearance_m);
  Read(n, "clearance_weight", &o->planner.clearance_weight);
  Read(n, "max_radius_m", &o->smoothing.max_radius_m);
  Read(n, "min_radius_m", &o->smoothing.min_radius_m);
  Read(n, "max_fillet_turn_rad", &o->smoothing.max_fillet_turn_rad);
  Read(n, "max_speed_mps", &o->motion.max_speed_mps);
  Read(n, "max_accel_mps2", &o->motion.max_accel_mps2);
  Read(n, "max_turn_rate_rps", &o->motion.max_turn_rate_rps);
  Read(n, "max_angular_accel_rps2", &o->motion.max_angular_accel_rps2);
  Read(n, "goal_spacing_m", &o->goal_spacing_m);
  Read(n, "coverage_radius_m", &o->coverage_radius_m);
  Read(n, "body_height_m", &o->body_height_m);
  if (n.Has("start")) {
    const std::vector<double> s = n["start"].As<std::vector<double>>();
    if (s.size() != 3) n["start"].Fail("expected [x, y, yaw] (m, m, rad)");
    o->start = Pose2D{s[0], s[1], s[2]};
  }
  Validate(n, *o);
}

void ReadOdometry(const ConfigNode& n, WheelOdometryOptions* o) {
  if (n.IsNull()) return;
  n.RequireMap();
  n.RejectUnknownKeys({"profile", "wheelbase_m", "diameter_ratio", "wheelbase_ratio",
                       "distance_scale", "wheel_noise_m_per_sqrt_m", "alpha1", "alpha2", "alpha3",
                       "alpha4", "update_min_d", "update_min_a"});
  const std::vector<std::string> wheel_keys{"wheelbase_m", "diameter_ratio", "wheelbase_ratio",
                                            "distance_scale", "wheel_noise_m_per_sqrt_m"};
  const std::vector<std::string> amcl_keys{"alpha1", "alpha2", "alpha3", "alpha4",
                                           "update_min_d", "update_min_a"};
  if (n.Has("profile")) {
    const std::string profile = n["profile"].As<std::string>();
    bool known_profile = false;
    for (const std::string& name : OdometryProfileNames()) known_profile |= name == profile;
    if (!known_profile) {
      n["profile"].Fail("expected calibrated, uncalibrated or amcl, got '" + profile + "'");
    }
    *o = OdometryProfile(profile);
  }
  const bool amcl = o->model == WheelOdometryOptions::Model::kAmcl;
  for (const std::string& key : amcl ? wheel_keys : amcl_keys) {
    if (n.Has(key)) {
      n[key].Fail(amcl ? "applies to the differential-drive profiles, not 'amcl'"
                       : "applies to profile 'amcl' only");
    }
  }
  Read(n, "wheelbase_m", &o->wheels.wheelbase_m);
  Read(n, "diameter_ratio", &o->wheels.diameter_ratio);
  Read(n, "wheelbase_ratio", &o->wheels.wheelbase_ratio);
  Read(n, "distance_scale", &o->wheels.distance_scale);
  Read(n, "wheel_noise_m_per_sqrt_m", &o->wheels.wheel_noise_m_per_sqrt_m);
  Read(n, "alpha1", &o->amcl.alpha1);
  Read(n, "alpha2", &o->amcl.alpha2);
  Read(n, "alpha3", &o->amcl.alpha3);
  Read(n, "alpha4", &o->amcl.alpha4);
  Read(n, "update_min_d", &o->amcl.update_min_d);
  Read(n, "update_min_a", &o->amcl.update_min_a);
  Validate(n, *o);
}

void ReadHandheld(const ConfigNode& n, HandheldOptions* o) {
  if (n.IsNull()) return;
  n.RequireMap();
  n.RejectUnknownKeys({"route", "step_length_m", "chest_height_m", "bob_amplitude_m",
                       "sway_amplitude_m", "step_length_bias", "step_length_noise",
                       "heading_noise_rad", "heading_random_walk_rad_per_sqrt_s"});
  ReadCoverage(n["route"], &o->route);
  Read(n, "step_length_m", &o->step_length_m);
  Read(n, "chest_height_m", &o->chest_height_m);
  Read(n, "bob_amplitude_m", &o->bob_amplitude_m);
  Read(n, "sway_amplitude_m", &o->sway_amplitude_m);
  Read(n, "step_length_bias", &o->step_length_bias);
  Read(n, "step_length_noise", &o->step_length_noise);
  Read(n, "heading_noise_rad", &o->heading_noise_rad);
  Read(n, "heading_random_walk_rad_per_sqrt_s", &o->heading_random_walk_rad_per_sqrt_s);
  Validate(n, *o);
}

void ReadSurveyTargets(const ConfigNode& n, SurveyTargetOptions* o) {
  if (n.IsNull()) return;
  n.RequireMap();
  n.RejectUnknownKeys({"classes", "spacing_m", "min_face_width_m", "max_per_class"});
  if (n.Has("classes")) {
    o->classes.clear();
    for (const std::string& name : n["classes"].As<std::vector<std::string>>()) {
      const std::optional<SemanticClass> c = ParseSemanticClass(name);
      if (!c) n["classes"].Fail("expected wall, door, glass, lift or other, got '" + name + "'");
      o->classes.push_back(*c);
    }
  }
  Read(n, "spacing_m", &o->spacing_m);
  Read(n, "min_face_width_m", &o->min_face_width_m);
  Read(n, "max_per_class", &o->max_per_class);
  Validate(n, *o);
}

void ReadSurvey(const ConfigNode& n, TrajectoryConfig* c) {
  if (n.IsNull()) return;
  n.RequireMap();
  n.RejectUnknownKeys({"standoff_m", "standoff_jitter_m", "angle_jitter_rad",
                       "sweep_half_angle_rad", "sweep_rate_rps", "dwell_s", "snap_radius_m",
                       "profile_rate_hz", "targets"});
  SurveyOptions* o = &c->survey;
  Read(n, "standoff_m", &o->standoff_m);
  Read(n, "standoff_jitter_m", &o->standoff_jitter_m);
  Read(n, "angle_jitter_rad", &o->angle_jitter_rad);
  Read(n, "sweep_half_angle_rad", &o->sweep_half_angle_rad);
  Read(n, "sweep_rate_rps", &o->sweep_rate_rps);
  Read(n, "dwell_s", &o->dwell_s);
  Read(n, "snap_radius_m", &o->snap_radius_m);
  Validate(n, *o);
  Read(n, "profile_rate_hz", &c->survey_profile_rate_hz);
  if (!(c->survey_profile_rate_hz > 0)) n["profile_rate_hz"].Fail("expected a rate > 0 Hz");
  ReadSurveyTargets(n["targets"], &c->survey_targets);
}

}  // namespace

TrajectoryConfig LoadTrajectoryConfig(const std::string& path) {
  const ConfigNode root = ConfigNode::LoadFile(path);
  root.RequireMap();
  root.RejectUnknownKeys({"mode", "pose_rate_hz", "robot", "odometry", "handheld", "survey"});
  TrajectoryConfig c;
  Read(root, "mode", &c.mode);
  if (c.mode != "robot" && c.mode != "handheld" && c.mode != "survey") {
    root["mode"].Fail("expected robot, handheld or survey, got '" + c.mode + "'");
  }
  Read(root, "pose_rate_hz", &c.pose_rate_hz);
  if (!(c.pose_rate_hz > 0)) root["pose_rate_hz"].Fail("expected a rate > 0 Hz");
  ReadCoverage(root["robot"], &c.robot);
  ReadOdometry(root["odometry"], &c.odometry);
  ReadHandheld(root["handheld"], &c.handheld);
  ReadSurvey(root["survey"], &c);
  c.survey.route = c.robot;
  return c;
}

}  // namespace millimap::config
