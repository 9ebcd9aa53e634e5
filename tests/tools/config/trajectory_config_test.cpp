// The trajectory config: the bundled file parses to the struct defaults; errors name the key.

#include <gtest/gtest.h>

#include <filesystem>

#include "sim/core/atomic_file.h"
#include "tests/support/test_folder.h"
#include "sim/core/error.h"
#include "tools/config/trajectory_config.h"

namespace millimap::config {
namespace {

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
  WriteFileAtomic(path, "survey:\n  profile_rate_hz: 5\n  targets:\n    classes: [door, glass]\n"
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
  for (const char* text : {"odometry:\n  alpha1: 0.1\n",
                           "odometry:\n  profile: amcl\n  diameter_ratio: 1.01\n",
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

}  // namespace
}  // namespace millimap::config
