// The trajectory config: the bundled file parses to the struct defaults; errors name the key.

#include "tools/config/trajectory_config.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "tests/support/input_error.h"
#include "tests/support/test_folder.h"

namespace millimap::config {
namespace {

TrajectoryConfig Parse(const std::string& text) {
  return ParseTrajectoryConfig(ConfigNode::FromString(text, "t.yaml"));
}

std::string ErrorOf(const std::string& text) {
  return testing::InputErrorOf([&] { Parse(text); });
}

TEST(TrajectoryConfigTest, BundledDefaultMatchesTheStructs) {
  const TrajectoryConfig c =
      LoadTrajectoryConfig(std::string(MILLIMAP_SOURCE_DIR) + "/configs/trajectory/default.yaml");
  const TrajectoryConfig d;
  EXPECT_EQ(c.mode, "robot");
  EXPECT_EQ(c.robot.planner.clearance_m, d.robot.planner.clearance_m);
  EXPECT_EQ(c.robot.motion.max_speed_mps, d.robot.motion.max_speed_mps);
  EXPECT_EQ(c.odometry.model, WheelOdometryOptions::Model::kDifferentialDrive);
  EXPECT_EQ(c.odometry.wheels.diameter_ratio, d.odometry.wheels.diameter_ratio);
  EXPECT_EQ(c.odometry.wheels.wheelbase_ratio, d.odometry.wheels.wheelbase_ratio);
  EXPECT_EQ(c.odometry.wheels.wheel_noise_m_per_sqrt_m, d.odometry.wheels.wheel_noise_m_per_sqrt_m);
  EXPECT_EQ(c.handheld.route.motion.max_speed_mps, d.handheld.route.motion.max_speed_mps);
  EXPECT_EQ(c.handheld.route.planner.clearance_m, 0.25);
  EXPECT_NEAR(c.survey.sweep_half_angle_rad, d.survey.sweep_half_angle_rad, 1e-4);
  EXPECT_FALSE(c.robot.start.has_value());
  EXPECT_EQ(c.survey_profile_rate_hz, d.survey_profile_rate_hz);
  EXPECT_EQ(c.survey_targets.classes, d.survey_targets.classes);
  EXPECT_EQ(c.survey_targets.spacing_m, d.survey_targets.spacing_m);
  EXPECT_EQ(c.survey_targets.min_face_width_m, d.survey_targets.min_face_width_m);
  EXPECT_EQ(c.survey_targets.max_per_class, d.survey_targets.max_per_class);
}

// The main job's survey (tools/demo.sh): the bundled defaults but for two stops a class.
TEST(TrajectoryConfigTest, SurveySampleIsTheDefaultSurveyCappedAtTwoStopsAClass) {
  const std::string dir = std::string(MILLIMAP_SOURCE_DIR) + "/configs/trajectory/";
  const TrajectoryConfig sample = LoadTrajectoryConfig(dir + "survey_sample.yaml");
  const TrajectoryConfig bundled = LoadTrajectoryConfig(dir + "default.yaml");
  EXPECT_EQ(sample.mode, "survey");
  EXPECT_EQ(sample.survey_targets.max_per_class, 2);
  EXPECT_EQ(sample.survey_targets.classes, bundled.survey_targets.classes);
  EXPECT_EQ(sample.survey.dwell_s, bundled.survey.dwell_s);
  EXPECT_EQ(sample.survey.standoff_m, bundled.survey.standoff_m);
  EXPECT_EQ(sample.survey_profile_rate_hz, bundled.survey_profile_rate_hz);
  EXPECT_EQ(sample.robot.planner.clearance_m, bundled.robot.planner.clearance_m);
}

TEST(TrajectoryConfigTest, SurveyTargetsParseAndBadClassesNameTheKey) {
  const std::string path = millimap::testing::TestFolder() + "/survey.yaml";
  WriteFileAtomic(path,
                  "survey:\n  profile_rate_hz: 5\n  targets:\n    classes: [door, glass]\n"
                  "    max_per_class: 3\n");
  const TrajectoryConfig c = LoadTrajectoryConfig(path);
  EXPECT_EQ(c.survey_profile_rate_hz, 5);
  EXPECT_EQ(c.survey_targets.classes,
            (std::vector<SemanticClass>{SemanticClass::kDoor, SemanticClass::kGlass}));
  EXPECT_EQ(c.survey_targets.max_per_class, 3);
  WriteFileAtomic(path, "survey:\n  targets:\n    classes: [window]\n");
  try {
    LoadTrajectoryConfig(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("survey.targets.classes"), std::string::npos) << e.what();
  }
  WriteFileAtomic(path, "survey:\n  targets:\n    spacing_m: 0\n");
  EXPECT_THROW(LoadTrajectoryConfig(path), InputError);
}

TEST(TrajectoryConfigTest, OdometryProfilesAndTheirKeys) {
  const std::string path = millimap::testing::TestFolder() + "/odometry.yaml";
  WriteFileAtomic(path, "odometry:\n  profile: amcl\n  alpha3: 0.05\n");
  TrajectoryConfig c = LoadTrajectoryConfig(path);
  EXPECT_EQ(c.odometry.model, WheelOdometryOptions::Model::kAmcl);
  EXPECT_EQ(c.odometry.amcl.alpha3, 0.05);
  EXPECT_EQ(c.odometry.amcl.alpha1, 0.2);
  WriteFileAtomic(path, "odometry:\n  profile: uncalibrated\n  wheel_noise_m_per_sqrt_m: 0\n");
  c = LoadTrajectoryConfig(path);
  EXPECT_EQ(c.odometry.wheels.diameter_ratio, 1.00084);
  EXPECT_EQ(c.odometry.wheels.wheel_noise_m_per_sqrt_m, 0);
  // A key of the other model, or an unknown profile, names the key.
  for (const char* text :
       {"odometry:\n  alpha1: 0.1\n", "odometry:\n  profile: amcl\n  diameter_ratio: 1.01\n",
        "odometry:\n  profile: sloppy\n"}) {
    WriteFileAtomic(path, text);
    try {
      LoadTrajectoryConfig(path);
      FAIL() << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("odometry."), std::string::npos) << e.what();
    }
  }
}

TEST(TrajectoryConfigTest, ErrorsNameFileLineAndKey) {
  const std::string path = millimap::testing::TestFolder() + "/bad.yaml";
  WriteFileAtomic(path, "mode: robot\nrobot:\n  max_speed_mps: -1\n");
  try {
    LoadTrajectoryConfig(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_speed_mps"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  WriteFileAtomic(path, "mode: flying\n");
  EXPECT_THROW(LoadTrajectoryConfig(path), InputError);
  WriteFileAtomic(path, "robot:\n  clearence_m: 0.3\n");  // typo
  EXPECT_THROW(LoadTrajectoryConfig(path), InputError);
  WriteFileAtomic(path, "robot:\n  start: [1, 2]\n");
  EXPECT_THROW(LoadTrajectoryConfig(path), InputError);
}

// Every map reads through its struct's table: a value in each lands in its member.
TEST(TrajectoryConfigTest, EveryTableFillsItsStruct) {
  const TrajectoryConfig c = Parse(
      "mode: handheld\npose_rate_hz: 20\n"
      "robot:\n  cell_m: 0.05\n  min_radius_m: 0.1\n  max_turn_rate_rps: 0.5\n"
      "  body_height_m: 0.1\n  start: [1, 2, 0.5]\n"
      "odometry:\n  profile: uncalibrated\n  distance_scale: 1.01\n"
      "handheld:\n  step_length_m: 0.6\n  route:\n    max_speed_mps: 1.1\n"
      "survey:\n  dwell_s: 2\n  profile_rate_hz: 20\n  targets:\n    spacing_m: 1.5\n");
  EXPECT_EQ(c.mode, "handheld");
  EXPECT_EQ(c.pose_rate_hz, 20);
  EXPECT_EQ(c.robot.planner.cell_m, 0.05);
  EXPECT_EQ(c.robot.smoothing.min_radius_m, 0.1);
  EXPECT_EQ(c.robot.motion.max_turn_rate_rps, 0.5);
  EXPECT_EQ(c.robot.body_height_m, 0.1);
  ASSERT_TRUE(c.robot.start.has_value());
  EXPECT_EQ(c.robot.start->yaw, 0.5);
  EXPECT_EQ(c.odometry.wheels.diameter_ratio, 1.00084);  // the profile's
  EXPECT_EQ(c.odometry.wheels.distance_scale, 1.01);
  EXPECT_EQ(c.handheld.step_length_m, 0.6);
  EXPECT_EQ(c.handheld.route.motion.max_speed_mps, 1.1);
  EXPECT_EQ(c.handheld.route.motion.max_accel_mps2,
            HandheldOptions::WalkingRoute().motion.max_accel_mps2);
  EXPECT_EQ(c.survey.dwell_s, 2);
  EXPECT_EQ(c.survey.route.planner.cell_m, 0.05);  // the robot's route
  EXPECT_EQ(c.survey_profile_rate_hz, 20);
  EXPECT_EQ(c.survey_targets.spacing_m, 1.5);
}

TEST(TrajectoryConfigTest, UnknownKeysNameFileLineAndKey) {
  EXPECT_EQ(ErrorOf("mode: robot\nrobot:\n  clearence_m: 0.3\n"),
            "t.yaml:3: key 'robot.clearence_m': unknown key; expected one of: clearance_m, "
            "cell_m, preferred_clearance_m, clearance_weight, max_radius_m, min_radius_m, "
            "max_fillet_turn_rad, max_speed_mps, max_accel_mps2, max_turn_rate_rps, "
            "max_angular_accel_rps2, goal_spacing_m, coverage_radius_m, body_height_m, start");
  EXPECT_EQ(ErrorOf("survey:\n  targets:\n    spacing: 1\n"),
            "t.yaml:3: key 'survey.targets.spacing': unknown key; expected one of: spacing_m, "
            "min_face_width_m, max_per_class, classes");
  EXPECT_EQ(ErrorOf("odometry:\n  profile: sloppy\n"),
            "t.yaml:2: key 'odometry.profile': unknown odometry profile 'sloppy'; expected "
            "calibrated, uncalibrated or amcl");
  EXPECT_EQ(ErrorOf("odometry:\n  profile: amcl\n  wheelbase_m: 0.3\n"),
            "t.yaml:3: key 'odometry.wheelbase_m': applies to the differential-drive profiles, "
            "not 'amcl'");
}

TEST(TrajectoryConfigTest, RuleErrorsNameFileLineAndKey) {
  EXPECT_EQ(ErrorOf("mode: robot\nrobot:\n  max_speed_mps: -1\n"),
            "t.yaml:3: key 'robot.max_speed_mps': must be > 0 m/s");
  EXPECT_EQ(ErrorOf("robot:\n  max_fillet_turn_rad: 4\n"),
            "t.yaml:2: key 'robot.max_fillet_turn_rad': must be in (0, 3.14159) rad");
  EXPECT_EQ(ErrorOf("robot:\n  max_radius_m: 0.1\n  min_radius_m: 0.2\n"),
            "t.yaml:2: key 'robot.max_radius_m': expected >= min_radius_m");
  EXPECT_EQ(ErrorOf("handheld:\n  route:\n    goal_spacing_m: 0\n"),
            "t.yaml:3: key 'handheld.route.goal_spacing_m': must be > 0 m");
  EXPECT_EQ(ErrorOf("handheld:\n  step_length_bias: -1\n"),
            "t.yaml:2: key 'handheld.step_length_bias': must be > -1");
  EXPECT_EQ(ErrorOf("odometry:\n  wheelbase_m: .inf\n"),
            "t.yaml:2: key 'odometry.wheelbase_m': must be > 0 m");
  EXPECT_EQ(ErrorOf("odometry:\n  profile: amcl\n  update_min_a: 0\n"),
            "t.yaml:3: key 'odometry.update_min_a': must be > 0 rad");
  EXPECT_EQ(ErrorOf("survey:\n  sweep_half_angle_rad: -0.1\n"),
            "t.yaml:2: key 'survey.sweep_half_angle_rad': must be in [0, 3.14159] rad");
  EXPECT_EQ(ErrorOf("survey:\n  profile_rate_hz: 0\n"),
            "t.yaml:2: key 'survey.profile_rate_hz': must be > 0 Hz");
  EXPECT_EQ(ErrorOf("survey:\n  targets:\n    max_per_class: -2\n"),
            "t.yaml:3: key 'survey.targets.max_per_class': must be >= 0 (0: no cap)");
  EXPECT_EQ(ErrorOf("\nmode: flying\n"),
            "t.yaml:2: key 'mode': expected robot, handheld or survey, got 'flying'");
  EXPECT_EQ(ErrorOf("pose_rate_hz: 0\n"), "t.yaml:1: key 'pose_rate_hz': must be > 0 Hz");
}

}  // namespace
}  // namespace millimap::config
