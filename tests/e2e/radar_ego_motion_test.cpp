// Radar ego-motion (mapping/ego_motion) on simulated runs, measured against their ground truth:
// the velocity error and the drift per metre of route, with the yaw rate from the lever arm of
// the robot's radar and from a simulated gyro. The figures are printed for the report.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "mapping/ego_motion/radar_odometry.h"
#include "mapping/recording_mapper.h"
#include "sim/core/random.h"
#include "sim/recording/recording_update.h"
#include "tests/e2e/cli_runner.h"
#include "tests/support/test_folder.h"
#include "tools/config/radar_config_loader.h"

namespace millimap {
namespace {

namespace fs = std::filesystem;
using testing::RunMillimap;

mapping::RadarOdometryOptions OptionsForBundledRadar() {
  const RadarConfig radar =
      config::LoadRadarConfig(std::string(MILLIMAP_SOURCE_DIR) + "/configs/radar/awr1443.yaml");
  mapping::RadarOdometryOptions options;
  options.ego =
      mapping::EgoVelocityOptionsForRadar(radar.MaxVelocity(), radar.VelocityResolution());
  return options;
}

// A gyro on the body: the truth's yaw rate at 100 Hz plus white noise of 0.01 rad/s, seeded.
// (Bosch's BMI088 datasheet gives a gyro noise density of 0.014 deg/s/sqrt(Hz): 0.0024 rad/s
// over 100 Hz; this gyro is four times noisier.)
std::vector<ImuSample> SimulatedGyro(const std::vector<PoseStamped>& truth, uint64_t seed) {
  Random random(seed);
  std::vector<ImuSample> imu;
  const double inf = std::numeric_limits<double>::infinity();
  auto yaw = [&](double t) {
    Eigen::Isometry3d pose;
    mapping::InterpolatePose(truth, t, inf, &pose);
    return std::atan2(pose.linear()(1, 0), pose.linear()(0, 0));
  };
  for (double t = truth.front().t; t <= truth.back().t; t += 0.01) {
    const double dyaw = std::remainder(yaw(t + 0.005) - yaw(t - 0.005), 2 * M_PI);
    imu.push_back(ImuSample{t, 0, 0, dyaw / 0.01 + random.Normal(0, 0.01), 0, 0, 9.81});
  }
  return imu;
}

TEST(RadarEgoMotion, SimulatedRobotRunVelocityAndDrift) {
  const std::string run_dir = testing::TestFolder() + "/robot";
  const auto r = RunMillimap(std::string("-q simulate --scene ") + MILLIMAP_SOURCE_DIR +
                             "/scenes/corridor.yaml --seed 5 --duration 12 --no-lidar --out " +
                             run_dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const mapping::RadarOdometryOptions options = OptionsForBundledRadar();
  const RecordingReader run = RecordingReader::Open(run_dir);
  const mapping::RadarOdometry lever = mapping::EstimateRadarOdometry(run, options);
  EXPECT_EQ(lever.yaw_rate_source, mapping::YawRateSource::kLeverArm);
  const mapping::OdometryError lever_error = mapping::CompareWithTruth(run, lever);
  std::cout << "[ego-motion] robot run, lever-arm yaw: " << lever_error.ToString() << ", "
            << lever.frames_without_fit << "/" << lever.frames.size() << " frames without a fit\n";

  ReplaceImuSamples(run_dir, SimulatedGyro(run.truth_poses(), 11));
  const RecordingReader with_imu = RecordingReader::Open(run_dir);
  const mapping::RadarOdometry gyro = mapping::EstimateRadarOdometry(with_imu, options);
  EXPECT_EQ(gyro.yaw_rate_source, mapping::YawRateSource::kImu);
  const mapping::OdometryError gyro_error = mapping::CompareWithTruth(with_imu, gyro);
  std::cout << "[ego-motion] robot run, gyro yaw: " << gyro_error.ToString() << "\n";

  EXPECT_GT(lever_error.path_length_m, 3.0);
  // Bounds from the measured figures with margin (see the report); the Doppler bin of the
  // bundled profile is 0.63 m/s, so the velocity error is a fraction of a bin.
  EXPECT_LT(gyro_error.velocity_rmse_mps, 0.25);
  EXPECT_LT(gyro_error.drift_per_m, 0.25);
  EXPECT_LE(gyro_error.end_error_m, lever_error.end_error_m + 0.5);
  fs::remove_all(run_dir);
}

}  // namespace
}  // namespace millimap
