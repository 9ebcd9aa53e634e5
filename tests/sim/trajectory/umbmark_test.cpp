// The odometry profiles against the measurements they come from: Borenstein & Feng's UMBmark
// (IEEE Trans. Robotics and Automation 12(6), 1996), the 4 m x 4 m square driven five times
// clockwise and five times counter-clockwise with four on-the-spot 90 degree turns. E_max,syst is
// the larger of the two distances from the start to the centre of gravity of a direction's
// return positions; the paper measured their TRC LabMate at 317 mm before calibration (232 to
// 423 mm over eight runs) and 21 mm after it (12 to 35 mm), with a return scatter of about
// 25 mm per run (standard error 11.2 mm over five runs).
// Then a 60 s run on a generated office floor, whose end error must stay inside what those
// figures allow for its length.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sim/scene/generator/building_generator.h"
#include "sim/scene/mesh/extrude.h"
#include "sim/scene/truth/ground_truth.h"
#include "sim/trajectory/coverage_route.h"
#include "sim/trajectory/wheel_odometry.h"
#include "tools/config/construction_config.h"

namespace millimap {
namespace {

// The UMBmark square from (0, 0) heading +x: legs of 4 m (1 cm keyframes), turns of 90 degrees
// (1 degree keyframes), left turns counter-clockwise, right turns clockwise.
Trajectory Square(bool clockwise) {
  Trajectory t;
  double x = 0, y = 0, yaw = 0, time = 0;
  t.Append(MakePose(time, Pose2D{x, y, yaw}));
  const double turn = clockwise ? -M_PI / 180 : M_PI / 180;
  for (int leg = 0; leg < 4; ++leg) {
    for (int i = 0; i < 400; ++i) {
      x += 0.01 * std::cos(yaw);
      y += 0.01 * std::sin(yaw);
      t.Append(MakePose(time += 0.05, Pose2D{x, y, yaw}));
    }
    for (int i = 0; i < 90; ++i) t.Append(MakePose(time += 0.05, Pose2D{x, y, yaw += turn}));
  }
  return t;
}

struct Umbmark {
  double e_max_syst_m = 0;  // larger centre-of-gravity distance of the two directions
  double scatter_m = 0;     // RMS distance of the return positions from their centre of gravity
};

Umbmark RunUmbmark(const WheelOdometryOptions& options, int runs_per_direction) {
  Umbmark result;
  double scatter2 = 0;
  for (bool clockwise : {true, false}) {
    const Trajectory truth = Square(clockwise);
    std::vector<Eigen::Vector2d> ends;
    Eigen::Vector2d centre(0, 0);
    for (int r = 0; r < runs_per_direction; ++r) {
      const PoseStamped end =
          SimulateWheelOdometry(truth, options, 7000 + r + (clockwise ? 0 : 500))
              .keyframes()
              .back();
      // The return error: odometry end against the true end, the start (0, 0).
      ends.emplace_back(end.x - truth.keyframes().back().x, end.y - truth.keyframes().back().y);
      centre += ends.back() / runs_per_direction;
    }
    result.e_max_syst_m = std::max(result.e_max_syst_m, centre.norm());
    for (const Eigen::Vector2d& e : ends) scatter2 += (e - centre).squaredNorm();
  }
  result.scatter_m = std::sqrt(scatter2 / (2.0 * runs_per_direction - 2));
  return result;
}

TEST(UmbmarkTest, UncalibratedProfileIsTheLabMateBeforeCalibration) {
  const Umbmark u = RunUmbmark(OdometryProfile("uncalibrated"), 200);
  EXPECT_GE(u.e_max_syst_m, 0.232);
  EXPECT_LE(u.e_max_syst_m, 0.423);
  EXPECT_NEAR(u.e_max_syst_m, 0.317, 0.317 * 0.05);
  std::printf("uncalibrated: E_max,syst %.1f mm, scatter %.1f mm\n", 1e3 * u.e_max_syst_m,
              1e3 * u.scatter_m);
}

TEST(UmbmarkTest, CalibratedDefaultIsTheLabMateAfterCalibration) {
  const Umbmark u = RunUmbmark(WheelOdometryOptions{}, 200);
  EXPECT_GE(u.e_max_syst_m, 0.012);
  EXPECT_LE(u.e_max_syst_m, 0.035);
  // Scatter: about 25 mm per run (the paper's standard error 11.2 mm times sqrt 5).
  EXPECT_GE(u.scatter_m, 0.015);
  EXPECT_LE(u.scatter_m, 0.040);
  std::printf("calibrated: E_max,syst %.1f mm, scatter %.1f mm\n", 1e3 * u.e_max_syst_m,
              1e3 * u.scatter_m);
}

// The route of `simulate --mode robot --duration 60` on floor 0 of the generated office of
// seed 1 (bundled constructions, 5 cm raster, default coverage options), cut at 60 s.
Trajectory OfficeRun() {
  const ConstructionLibrary library = config::LoadConstructionLibrary(
      std::string(MILLIMAP_SOURCE_DIR) + "/configs/constructions.yaml");
  GeneratorOptions generator;
  generator.style = BuildingStyle::kOffice;
  generator.floors = 1;
  generator.seed = 1;
  const TriangleMesh mesh = ExtrudeFloorPlan(GenerateBuilding(generator).front(), library);
  const RosMap map = RasteriseGroundTruth(mesh, GroundTruthOptions{}).occupancy;
  const CoverageRoute route = PlanCoverageRoute(map, CoverageOptions{});
  std::vector<PoseStamped> kept;
  for (const PoseStamped& p : route.trajectory.keyframes()) {
    if (p.t <= 60) kept.push_back(p);
  }
  return Trajectory(kept);
}

struct EndError {
  double position_m = 0, heading_deg = 0;
};

EndError EndErrorOf(const Trajectory& truth, const WheelOdometryOptions& options, uint64_t seed) {
  const PoseStamped a = SimulateWheelOdometry(truth, options, seed).keyframes().back();
  const PoseStamped& b = truth.keyframes().back();
  return {std::hypot(a.x - b.x, a.y - b.y), std::abs(WrapAngle(YawOf(a) - YawOf(b))) * 180 / M_PI};
}

TEST(UmbmarkTest, SixtySecondOfficeRunEndsWithinWhatTheCalibratedLabMateAllows) {
  // The cited figures scaled to the run's length L: the systematic error at most 35 mm per 16 m
  // (the worst calibrated UMBmark run), plus three times the random scatter, 25 mm per 16 m
  // growing as L^1.5 (a heading random walk: lateral variance grows with the cube of the
  // distance).
  const Trajectory truth = OfficeRun();
  const double length = truth.Length();
  ASSERT_GT(length, 30.0);
  const double allowed = 0.035 * length / 16 + 3 * 0.025 * std::pow(length / 16, 1.5);
  double sum = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const EndError e = EndErrorOf(truth, WheelOdometryOptions{}, seed);
    EXPECT_LE(e.position_m, allowed) << "seed " << seed;
    sum += e.position_m;
    const EndError u = EndErrorOf(truth, OdometryProfile("uncalibrated"), seed);
    const EndError m = EndErrorOf(truth, OdometryProfile("amcl"), seed);
    std::printf(
        "seed %2d over %.1f m: calibrated %.3f m %.2f deg, uncalibrated %.3f m %.2f deg, "
        "amcl %.2f m %.1f deg (allowed %.3f m)\n",
        static_cast<int>(seed), length, e.position_m, e.heading_deg, u.position_m, u.heading_deg,
        m.position_m, m.heading_deg, allowed);
  }
  // It drifts: the odometry is not the truth.
  EXPECT_GT(sum / 10, 0.002);
}

TEST(UmbmarkTest, AmclAlphasAreFarWorseThanAnyMeasuredLabMate) {
  const Umbmark u = RunUmbmark(OdometryProfile("amcl"), 50);
  EXPECT_GT(u.scatter_m, 1.0);  // metres, not millimetres
}

}  // namespace
}  // namespace millimap
