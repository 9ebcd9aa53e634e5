// amcl's pieces against known answers: the odometry motion model, the KLD bound, the likelihood
// field, the radar scan, and the filter on a perfect map with perfect scans.

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <vector>

#include "mapping/localization/amcl_filter.h"
#include "mapping/localization/likelihood_field.h"
#include "mapping/localization/localization_trials.h"
#include "mapping/localization/odometry_motion_model.h"
#include "mapping/localization/radar_scan.h"
#include "mapping/map_alignment.h"
#include "sim/core/random.h"

namespace millimap::mapping {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(OdometryMotionModel, DecomposesAndReplaysWithoutNoise) {
  const Pose2 from{1, 2, 0.3}, to{2, 3, 1.2};
  const OdometryMotion m = DecomposeOdometry(from, to);
  EXPECT_NEAR(m.trans, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(m.rot1, kPi / 4 - 0.3, 1e-12);
  EXPECT_NEAR(m.rot2, 1.2 - kPi / 4, 1e-12);
  OdometryMotionOptions none;
  none.alpha1 = none.alpha2 = none.alpha3 = none.alpha4 = 0;
  Random rng(1);
  const Pose2 moved = SampleOdometryMotion({5, 5, 0.3}, m, none, rng);
  EXPECT_NEAR(moved.x, 6, 1e-12);
  EXPECT_NEAR(moved.y, 6, 1e-12);
  EXPECT_NEAR(moved.yaw, 1.2, 1e-12);
}

TEST(OdometryMotionModel, BackwardsIsNotAHalfTurnForTheNoise) {
  const OdometryMotion m = DecomposeOdometry({0, 0, 0}, {-1, 0, 0});
  EXPECT_NEAR(std::abs(m.rot1), kPi, 1e-12);
  EXPECT_NEAR(m.rot1_noise, 0, 1e-12);
  EXPECT_NEAR(m.rot2_noise, 0, 1e-12);
}

TEST(OdometryMotionModel, NoiseGrowsWithTheMotion) {
  // The spread of 2000 samples of a 1 m straight move: the translation's variance is
  // alpha3 * trans^2 = 0.2 m^2 (sigma 0.447 m) with amcl's defaults.
  const OdometryMotion m = DecomposeOdometry({0, 0, 0}, {1, 0, 0});
  Random rng(7);
  double sum = 0, sum2 = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const Pose2 p = SampleOdometryMotion({0, 0, 0}, m, OdometryMotionOptions{}, rng);
    const double d = std::hypot(p.x, p.y) * (p.x >= 0 ? 1 : -1);
    sum += d;
    sum2 += d * d;
  }
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 1.0, 0.05);
  EXPECT_NEAR(sigma, std::sqrt(0.2), 0.05);
}

TEST(Kld, ParticleBoundMatchesHandComputedValues) {
  const AmclOptions o;  // kld_err 0.01, kld_z 0.99, 100 to 5000 particles
  EXPECT_EQ(KldParticleLimit(1, o), 5000);
  EXPECT_EQ(KldParticleLimit(2, o), 100);  // 97, raised to min_particles
  EXPECT_EQ(KldParticleLimit(5, o), 327);
  EXPECT_EQ(KldParticleLimit(50, o), 2936);
  EXPECT_EQ(KldParticleLimit(100, o), 5000);  // 5644, capped at max_particles
}

// An 8 m x 6 m room at 0.1 m with two pillars, so that no pose looks like another.
RosMap PillarRoom() {
  cv::Mat states(60, 80, CV_8UC1, cv::Scalar(static_cast<uint8_t>(CellState::kFree)));
  const cv::Scalar occupied(static_cast<uint8_t>(CellState::kOccupied));
  cv::rectangle(states, cv::Rect(0, 0, 80, 60), occupied, 1);
  states(cv::Rect(20, 10, 6, 4)).setTo(occupied);  // x 2.0-2.6, y 4.6-5.0
  states(cv::Rect(55, 35, 3, 10)).setTo(occupied);  // x 5.5-5.8, y 1.5-2.5
  RosMap map;
  map.image = PixelsOf(states);
  map.resolution = 0.1;
  return map;
}

// A perfect scan of `map` from `sensor`: `beams` rays all round, marched in 5 mm steps to the
// first occupied cell.
RangeScan PerfectScan(const RosMap& map, const Pose2& sensor, int beams, double range_max) {
  RangeScan scan;
  scan.angle_min = -kPi;
  scan.angle_increment = 2 * kPi / beams;
  scan.range_max = range_max;
  for (int i = 0; i < beams; ++i) {
    const double a = sensor.yaw + scan.BeamAngle(static_cast<size_t>(i));
    double r = 0;
    for (; r < range_max; r += 0.005) {
      const Eigen::Vector2i px =
          map.WorldToPixel({sensor.x + r * std::cos(a), sensor.y + r * std::sin(a)});
      if (!map.Contains(px) || map.Cell(px.x(), px.y()) == CellState::kOccupied) break;
    }
    scan.ranges.push_back(r);
  }
  return scan;
}

TEST(LikelihoodField, DistancesAndScanWeights) {
  const RosMap map = PillarRoom();
  const LikelihoodField field(map);
  EXPECT_NEAR(field.DistanceAt(0.05, 3.0), 0.0, 1e-6);  // in the left wall's cells
  EXPECT_NEAR(field.DistanceAt(0.55, 3.05), 0.5, 1e-6);  // five cells from it
  EXPECT_NEAR(field.DistanceAt(-50, -50), 2.0, 1e-12);   // off the map: max_dist
  const Pose2 truth{4.0, 3.0, 0.2};
  const RangeScan scan = PerfectScan(map, truth, 60, 8.0);
  const double right = field.ScanWeight(scan, truth);
  // 30 beams (60 strided by 2), each pz ~ z_hit + z_rand / range_max at the true pose.
  EXPECT_NEAR(right, 1 + 30 * std::pow(0.95 + 0.05 / 8.0, 3), 1.5);
  // The weight peaks at the truth: every pose 0.2 m or 0.1 rad off or more weighs less.
  for (const double dx : {-0.4, -0.2, 0.0, 0.2, 0.4}) {
    for (const double dy : {-0.4, -0.2, 0.0, 0.2, 0.4}) {
      for (const double dyaw : {-0.1, 0.0, 0.1}) {
        if (dx == 0 && dy == 0 && dyaw == 0) continue;
        EXPECT_LT(field.ScanWeight(scan, {truth.x + dx, truth.y + dy, truth.yaw + dyaw}), right)
            << dx << ", " << dy << ", " << dyaw;
      }
    }
  }
}

TEST(RadarScan, NearestPointPerBeamOverTheFieldOfView) {
  RadarScanOptions o;
  o.beams = 4;
  o.half_fov_rad = kPi / 4;  // beams of 22.5 degrees centred at -33.75, -11.25, 11.25, 33.75
  const RangeScan scan = RadarPointsToScan(
      {{2, 0.1}, {3, 0.2}, {1, -0.3}, {-1, 0}, {7, 0.5}, {2, 5}}, o);
  ASSERT_EQ(scan.ranges.size(), 4u);
  EXPECT_NEAR(scan.angle_min, -kPi / 4 + kPi / 16, 1e-12);
  EXPECT_EQ(scan.ranges[0], o.range_max);  // nothing below -22.5 degrees
  EXPECT_NEAR(scan.ranges[1], std::hypot(1, -0.3), 1e-12);
  EXPECT_NEAR(scan.ranges[2], std::hypot(2, 0.1), 1e-12);  // the nearer of two
  EXPECT_EQ(scan.ranges[3], o.range_max);  // (2, 5) is outside the sector, (7, .5) too far
  EXPECT_EQ(scan.Returns(), 2u);
}

TEST(AmclFilter, PerfectMapAndPerfectScansConvergeWithinFiveCentimetres) {
  const RosMap map = PillarRoom();
  const LikelihoodField field(map);
  AmclOptions options;
  AmclFilter filter(field, options, 11);
  // The belief starts 0.3 m and 0.1 rad off, with amcl's default spread.
  const Pose2 start{1.5, 3.0, 0.0};
  filter.Initialize({start.x + 0.3, start.y - 0.2, start.yaw + 0.1},
                    Eigen::Vector3d(0.5, 0.5, kPi / 12));
  Pose2 truth = start;
  for (int i = 0; i <= 100; ++i) {  // 5 m along x in 5 cm steps, odometry = truth
    truth.x = start.x + 0.05 * i;
    filter.Update(truth, PerfectScan(map, truth, 60, 8.0));
  }
  const Pose2 estimate = filter.Estimate();
  EXPECT_LT(std::hypot(estimate.x - truth.x, estimate.y - truth.y), 0.05)
      << estimate.x << ", " << estimate.y << " vs " << truth.x << ", " << truth.y;
  EXPECT_LT(std::abs(AngleDiff(estimate.yaw, truth.yaw)), 0.05);
  EXPECT_GT(filter.updates(), 20);
  EXPECT_LT(filter.particle_count(), 5000u);  // KLD sampling shrank the set
}

// A cloud heading -x straddles the +-pi seam: its histogram bins at 170..180 and -180..-170
// degrees are neighbours, so it is one cluster (pf.c never wraps a sample's heading, so its
// clusters never split there) and the estimate is the whole cloud's mean, not one half's.
TEST(AmclFilter, ACloudAcrossThePiSeamIsOneCluster) {
  const RosMap map = PillarRoom();
  const LikelihoodField field(map);
  for (const double yaw : {kPi, -kPi + 0.02, kPi - 0.02}) {
    AmclFilter filter(field, AmclOptions{}, 5);
    filter.Initialize({4.0, 3.0, yaw}, Eigen::Vector3d(0.5, 0.5, kPi / 12));
    const Pose2 estimate = filter.Estimate();
    // 5000 draws: the mean's standard errors are 7 mm and 0.004 rad; half the cloud's mean
    // heading is ~0.2 rad (sigma sqrt(2 / pi)) off.
    EXPECT_LT(std::abs(AngleDiff(estimate.yaw, yaw)), 0.02) << yaw << " -> " << estimate.yaw;
    EXPECT_LT(std::hypot(estimate.x - 4.0, estimate.y - 3.0), 0.03) << yaw;
  }
}

// The filter keeps amcl's odom_alpha1..4 (0.2); the trials calibrate them to the simulated
// robot's odometry (localization_trials.h), everything else amcl's.
TEST(LocalizationTrials, OdometryAlphasAreCalibratedTheRestAmcls) {
  const OdometryMotionOptions amcl;
  EXPECT_EQ(amcl.alpha1, 0.2);
  EXPECT_EQ(amcl.alpha4, 0.2);
  const LocalizationTrialOptions trials;
  for (const double a : {trials.amcl.motion.alpha1, trials.amcl.motion.alpha2,
                         trials.amcl.motion.alpha3, trials.amcl.motion.alpha4}) {
    EXPECT_EQ(a, 0.02);
  }
  const AmclOptions defaults;
  EXPECT_EQ(trials.amcl.max_particles, defaults.max_particles);
  EXPECT_EQ(trials.amcl.update_min_d, defaults.update_min_d);
  EXPECT_EQ(trials.amcl.recovery_alpha_fast, defaults.recovery_alpha_fast);
}

}  // namespace
}  // namespace millimap::mapping
