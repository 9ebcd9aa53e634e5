#include "tools/config/trajectory_config.h"

#include <optional>
#include <string>
#include <vector>

#include "sim/core/config_node.h"
#include "tools/config/field_table_yaml.h"

namespace millimap::config {
namespace {

// A route map (robot:, handheld.route:): CoverageFields() and the optional start pose.
void ReadRoute(const ConfigNode& n, CoverageOptions* o) {
  ReadFields(n, CoverageFields(), o, {"start"});
  if (n.IsNull() || !n.Has("start")) return;
  const std::vector<double> s = n["start"].As<std::vector<double>>();
  if (s.size() != 3) n["start"].Fail("expected [x, y, yaw] (m, m, rad)");
  o->start = Pose2D{s[0], s[1], s[2]};
}

// The profile sets every value, the keys after it override them; a key of the other model
// (an entry not in use) is an error.
void ReadOdometry(const ConfigNode& n, WheelOdometryOptions* o) {
  ReadFields(n, WheelOdometryFields(), o);
  if (n.IsNull()) return;
  const bool amcl = o->model == WheelOdometryOptions::Model::kAmcl;
  for (const FieldEntry<WheelOdometryOptions>& e : WheelOdometryFields()) {
    if (e.in_use && !e.in_use(*o) && n.Has(e.key)) {
      n[e.key].Fail(amcl ? "applies to the differential-drive profiles, not 'amcl'"
                         : "applies to profile 'amcl' only");
    }
  }
}

void ReadHandheld(const ConfigNode& n, HandheldOptions* o) {
  ReadFields(n, HandheldFields(), o, {"route"});
  if (!n.IsNull()) ReadRoute(n["route"], &o->route);
}

void ReadSurvey(const ConfigNode& n, TrajectoryConfig* c) {
  ReadFields(n, TrajectorySurveyFields(), c, {"targets"});
  if (n.IsNull()) return;
  const ConfigNode t = n["targets"];
  ReadFields(t, SurveyTargetFields(), &c->survey_targets, {"classes"});
  if (t.IsNull() || !t.Has("classes")) return;
  std::vector<SemanticClass>& classes = c->survey_targets.classes;
  classes.clear();
  for (const std::string& name : t["classes"].As<std::vector<std::string>>()) {
    const std::optional<SemanticClass> s = ParseSemanticClass(name);
    if (!s) t["classes"].Fail("expected wall, door, glass, lift or other, got '" + name + "'");
    classes.push_back(*s);
  }
}

}  // namespace

TrajectoryConfig ParseTrajectoryConfig(const ConfigNode& root) {
  root.RequireMap();
  TrajectoryConfig c;
  ReadFields(root, TrajectoryConfigFields(), &c, {"robot", "odometry", "handheld", "survey"});
  ReadRoute(root["robot"], &c.robot);
  ReadOdometry(root["odometry"], &c.odometry);
  ReadHandheld(root["handheld"], &c.handheld);
  ReadSurvey(root["survey"], &c);
  c.survey.route = c.robot;
  std::string error;
  if (!c.IsValid(&error)) FailAtKey(root, error);
  return c;
}

TrajectoryConfig LoadTrajectoryConfig(const std::string& path) {
  return ParseTrajectoryConfig(ConfigNode::LoadFile(path));
}

}  // namespace millimap::config
