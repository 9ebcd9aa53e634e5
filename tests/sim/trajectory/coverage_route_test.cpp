// Robot mode: the coverage route keeps its clearance, enters every room, respects the limits.

#include "sim/trajectory/coverage_route.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/core/error.h"
#include "tests/sim/trajectory/test_maps.h"

namespace millimap {
namespace {

using testing_util::MakeOfficeMap;

const CoverageRoute& OfficeRoute() {
  static const CoverageRoute route = PlanCoverageRoute(MakeOfficeMap().map, CoverageOptions{});
  return route;
}

TEST(CoverageRouteTest, KeepsClearanceEverywhere) {
  const auto office = MakeOfficeMap();
  const testing_util::BlockingCells blocking(office.map);
  const CoverageRoute& route = OfficeRoute();
  ASSERT_GT(route.trajectory.duration(), 10.0);
  double least = 1e9;
  for (const PoseStamped& p : route.trajectory.Sample(20)) {
    least = std::min(least, blocking.DistanceTo(p.x, p.y));
  }
  EXPECT_GE(least, CoverageOptions{}.planner.clearance_m);
}

TEST(CoverageRouteTest, VisitsEveryRoomAndTheCorridor) {
  const auto office = MakeOfficeMap();
  const CoverageRoute& route = OfficeRoute();
  EXPECT_EQ(route.covered, route.candidates);
  const auto poses = route.trajectory.Sample(10);
  for (size_t i = 0; i < office.rooms.size(); ++i) {
    // Deep inside the room: more than a metre past its walls.
    const bool entered = std::any_of(poses.begin(), poses.end(), [&](const PoseStamped& p) {
      return office.rooms[i].Contains(p.x, p.y, 1.0);
    });
    EXPECT_TRUE(entered) << "room " << i;
  }
  // Both ends of the corridor, to within the coverage radius plus a lattice step (the last
  // candidates are seen from there).
  const CoverageOptions defaults;
  const double reach = defaults.coverage_radius_m + defaults.goal_spacing_m;
  auto reaches_x = [&](auto pred) {
    return std::any_of(poses.begin(), poses.end(), [&](const PoseStamped& p) {
      return office.corridor.Contains(p.x, p.y) && pred(p.x);
    });
  };
  EXPECT_TRUE(reaches_x([&](double x) { return x < office.corridor.x0 + reach; }));
  EXPECT_TRUE(reaches_x([&](double x) { return x > office.corridor.x1 - reach; }));
}

TEST(CoverageRouteTest, RespectsSpeedTurnRateAndAcceleration) {
  const MotionLimits limits;
  const auto& k = OfficeRoute().trajectory.keyframes();
  double max_speed = 0, max_turn = 0, max_accel = 0;
  double previous_speed = 0, previous_mid = k.front().t;
  for (size_t i = 1; i < k.size(); ++i) {
    const double dt = k[i].t - k[i - 1].t;
    ASSERT_GT(dt, 0) << i;
    const double speed = std::hypot(k[i].x - k[i - 1].x, k[i].y - k[i - 1].y) / dt;
    const double turn = std::abs(WrapAngle(YawOf(k[i]) - YawOf(k[i - 1]))) / dt;
    // Acceleration between the midpoints of consecutive intervals.
    const double mid = 0.5 * (k[i].t + k[i - 1].t);
    if (i > 1)
      max_accel = std::max(max_accel, std::abs(speed - previous_speed) / (mid - previous_mid));
    previous_speed = speed;
    previous_mid = mid;
    max_speed = std::max(max_speed, speed);
    max_turn = std::max(max_turn, turn);
  }
  EXPECT_LE(max_speed, limits.max_speed_mps * (1 + 1e-9));
  EXPECT_GT(max_speed, 0.9 * limits.max_speed_mps);  // it does reach cruising speed
  EXPECT_LE(max_turn, limits.max_turn_rate_rps * (1 + 1e-6));
  EXPECT_LE(max_accel, limits.max_accel_mps2 * 1.05);
  // Nonholonomic: between keyframes the body moves along its heading (or turns on the spot).
  for (size_t i = 1; i < k.size(); ++i) {
    const double dx = k[i].x - k[i - 1].x, dy = k[i].y - k[i - 1].y;
    if (std::hypot(dx, dy) < 1e-6) continue;
    const double mean_yaw = YawOf(k[i - 1]) + 0.5 * WrapAngle(YawOf(k[i]) - YawOf(k[i - 1]));
    ASSERT_LT(std::abs(WrapAngle(std::atan2(dy, dx) - mean_yaw)), 0.02) << i;
  }
}

TEST(CoverageRouteTest, PoseAtInterpolatesAndSamplesAnyRate) {
  const Trajectory& t = OfficeRoute().trajectory;
  EXPECT_DOUBLE_EQ(t.start_time(), 0);
  const auto at_10 = t.Sample(10), at_25 = t.Sample(25);
  EXPECT_NEAR(double(at_10.size()), t.duration() * 10 + 1, 1.0);
  EXPECT_NEAR(double(at_25.size()), t.duration() * 25 + 1, 1.0);
  // Samples at the same time agree (t = 0.2 s: index 2 at 10 Hz, 5 at 25 Hz).
  EXPECT_NEAR(at_10[2].x, at_25[5].x, 1e-12);
  // Half-way in time between two keyframes of one straight interval: the mean position.
  const auto& k = t.keyframes();
  const size_t i = k.size() / 2;
  const PoseStamped mid = t.PoseAt(0.5 * (k[i].t + k[i + 1].t));
  EXPECT_NEAR(mid.x, 0.5 * (k[i].x + k[i + 1].x), 1e-9);
  EXPECT_NEAR(mid.y, 0.5 * (k[i].y + k[i + 1].y), 1e-9);
}

TEST(CoverageRouteTest, SameOptionsSameRoute) {
  const CoverageRoute again = PlanCoverageRoute(MakeOfficeMap().map, CoverageOptions{});
  EXPECT_EQ(again.trajectory.keyframes(), OfficeRoute().trajectory.keyframes());
}

// A 5 m x 5 m map at 5 cm, all occupied but for `free`.
RosMap MapWithFreeRect(const testing_util::Rect& free) {
  RosMap map;
  map.resolution = 0.05;
  map.image = cv::Mat(100, 100, CV_8UC1, cv::Scalar(kOccupiedPixel));
  testing_util::Paint(map, free, kFreePixel);
  return map;
}

// The InputError PlanCoverageRoute throws on `map` ("" when it does not).
std::string RouteError(const RosMap& map) {
  try {
    PlanCoverageRoute(map, CoverageOptions{});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CoverageRouteTest, MapWithoutRoomIsAnInputError) {
  const std::string error = RouteError(MapWithFreeRect({1, 1, 1.5, 4}));  // a 0.5 m slot
  EXPECT_NE(error.find("no room"), std::string::npos) << error;
}

TEST(CoverageRouteTest, ARobotThatCannotMoveIsAnInputError) {
  // A 1.6 m x 1.6 m closet: the robot fits, but the start sees the whole of it within the
  // coverage radius, so the route would be empty; a run must not succeed with nothing in it.
  const std::string error = RouteError(MapWithFreeRect({1, 1, 2.6, 2.6}));
  EXPECT_NE(error.find("cannot move"), std::string::npos) << error;
}

TEST(CoverageRouteTest, StartsInTheLargestRegionTheRobotFitsIn) {
  // Two rooms with no way between them: 3 m x 3 m and 6 m x 3 m. The route starts in the
  // larger and covers it alone, and says how much area it could reach.
  RosMap map;
  map.resolution = 0.05;
  map.image = cv::Mat(100, 220, CV_8UC1, cv::Scalar(kOccupiedPixel));
  testing_util::Paint(map, {0.5, 0.5, 3.5, 3.5}, kFreePixel);
  testing_util::Paint(map, {4.5, 0.5, 10.5, 3.5}, kFreePixel);
  const CoverageRoute route = PlanCoverageRoute(map, CoverageOptions{});
  EXPECT_GT(route.start.x, 4.5);
  EXPECT_EQ(route.covered, route.candidates);
  for (const PoseStamped& p : route.trajectory.keyframes()) ASSERT_GT(p.x, 4.5);
  // The centre's free area: (6 - 2 c) x (3 - 2 c) m^2 for clearance c, to a planning cell.
  const double c = CoverageOptions{}.planner.clearance_m;
  EXPECT_NEAR(route.reachable_area_m2, (6 - 2 * c) * (3 - 2 * c), 0.1 * (6 + 3));
}

TEST(CoverageRouteTest, StartInAWallIsAnInputError) {
  CoverageOptions options;
  options.start = Pose2D{4.5, 5, 0};
  EXPECT_THROW(PlanCoverageRoute(MakeOfficeMap().map, options), InputError);
}

}  // namespace
}  // namespace millimap
