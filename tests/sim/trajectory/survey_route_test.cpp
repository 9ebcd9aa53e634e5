// Survey mode: stops perpendicular to each target at the standoff, sweeps, dwells, labels.

#include "sim/trajectory/survey_route.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/error.h"
#include "tests/sim/trajectory/test_maps.h"

namespace millimap {
namespace {

// Targets in the office map: the left wall of room 0 (normal +x), the glass-labelled top wall
// of room 1 (normal -y), and the corridor's bottom wall (normal +y).
std::vector<SurveyTarget> Targets() {
  return {{{0.5, 5.0, 1.0}, {1, 0, 0}, SemanticClass::kWall, ""},
          {{6.75, 8.5, 1.0}, {0, -1, 0}, SemanticClass::kGlass, ""},
          {{10.0, 0.5, 1.0}, {0, 1, 0}, SemanticClass::kDoor, ""}};
}

TEST(SurveyRouteTest, StopsFacingEachTargetAtTheStandoff) {
  const auto office = testing_util::MakeOfficeMap();
  SurveyOptions o;
  const std::vector<SurveyTarget> targets = Targets();
  const SurveyRun run = PlanSurvey(office.map, Pose2D{6, 1.5, 0}, targets, o, 42);
  ASSERT_EQ(run.stops.size(), 3u);
  for (const SurveyStop& stop : run.stops) {
    SCOPED_TRACE(stop.ToString());
    const SurveyTarget& target = targets[stop.target];
    EXPECT_EQ(stop.label, target.label);
    // Jittered: within 4 standard deviations of the nominal standoff and of perpendicular.
    EXPECT_NEAR(stop.distance_m, o.standoff_m, 4 * o.standoff_jitter_m);
    EXPECT_NEAR(stop.incidence_rad, 0, 4 * o.angle_jitter_rad);
    // During the dwell the pose is fixed and faces the surface.
    const PoseStamped a = run.trajectory.PoseAt(stop.dwell_start);
    const PoseStamped b = run.trajectory.PoseAt(stop.dwell_end);
    EXPECT_NEAR(stop.dwell_end - stop.dwell_start, o.dwell_s, 1e-9);
    EXPECT_NEAR(a.x, b.x, 1e-12);
    EXPECT_NEAR(YawOf(a), YawOf(b), 1e-12);
    const double facing = std::atan2(-target.normal.y(), -target.normal.x());
    EXPECT_NEAR(WrapAngle(YawOf(a) - facing), stop.incidence_rad, 1e-9);
    EXPECT_EQ(StopAt(run, 0.5 * (stop.dwell_start + stop.dwell_end)), &stop);
    // The sweep covers the field of view at the sweep rate.
    EXPECT_NEAR(stop.sweep_end - stop.sweep_start, 2 * o.sweep_half_angle_rad / o.sweep_rate_rps,
                2.0);
  }
  EXPECT_EQ(StopAt(run, 0.0), nullptr);
  // The whole survey keeps the clearance.
  const testing_util::BlockingCells blocking(office.map);
  for (const PoseStamped& p : run.trajectory.Sample(20)) {
    ASSERT_GE(blocking.DistanceTo(p.x, p.y), o.route.planner.clearance_m) << p.ToString();
  }
}

TEST(SurveyRouteTest, JitterIsSeededAndRealistic) {
  const auto office = testing_util::MakeOfficeMap();
  const SurveyRun a = PlanSurvey(office.map, Pose2D{6, 1.5, 0}, Targets(), SurveyOptions{}, 1);
  const SurveyRun b = PlanSurvey(office.map, Pose2D{6, 1.5, 0}, Targets(), SurveyOptions{}, 1);
  const SurveyRun c = PlanSurvey(office.map, Pose2D{6, 1.5, 0}, Targets(), SurveyOptions{}, 2);
  EXPECT_EQ(a.trajectory.keyframes(), b.trajectory.keyframes());
  EXPECT_NE(a.stops[0].distance_m, c.stops[0].distance_m);
}

TEST(SurveyRouteTest, UnreachableTargetIsAnInputErrorNamingIt) {
  const auto office = testing_util::MakeOfficeMap();
  std::vector<SurveyTarget> targets = Targets();
  targets.push_back({{4.5, 5.0, 1.0}, {1, 0, 0}, SemanticClass::kWall, ""});  // inside a wall
  targets.back().point = {-3, 5, 1};                                      // outside the map
  try {
    PlanSurvey(office.map, Pose2D{6, 1.5, 0}, targets, SurveyOptions{}, 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("survey target 3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace millimap
