// Radar ego-velocity on synthetic frames with known answers: static points, outliers, and the
// TDM-MIMO Doppler wrap.

#include "mapping/ego_motion/radar_ego_velocity.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mapping/ego_motion/radar_odometry.h"
#include "sim/core/random.h"

namespace millimap::mapping {
namespace {

// Static points around the sensor moving at `v` (sensor frame), radial velocity -u . v,
// wrapped into [-v_max, v_max) when v_max > 0, plus `movers` points of random velocity.
std::vector<RadarPoint> Frame(const Eigen::Vector2d& v, int statics, int movers, double v_max,
                              uint64_t seed) {
  Random random(seed);
  std::vector<RadarPoint> points;
  for (int i = 0; i < statics + movers; ++i) {
    const double azimuth = random.Uniform(-1.0, 1.0), range = random.Uniform(1.0, 6.0);
    RadarPoint p;
    p.x = static_cast<float>(range * std::cos(azimuth));
    p.y = static_cast<float>(range * std::sin(azimuth));
    double vr = -(std::cos(azimuth) * v.x() + std::sin(azimuth) * v.y());
    if (i >= statics) vr = random.Uniform(-2, 2);
    if (v_max > 0) vr -= 2 * v_max * std::round(vr / (2 * v_max));
    p.velocity = static_cast<float>(vr);
    points.push_back(p);
  }
  return points;
}

TEST(RadarEgoVelocity, RecoversTheVelocityDespiteMovingPoints) {
  const Eigen::Vector2d v(0.8, -0.3);
  const EgoVelocity e = EstimateEgoVelocity(Frame(v, 30, 12, 0, 1), {}, 7);
  ASSERT_TRUE(e.valid);
  // A moving point that happens to lie within the inlier threshold may bias the fit by a
  // fraction of the threshold over the number of inliers.
  EXPECT_NEAR(e.velocity.x(), 0.8, 0.01);
  EXPECT_NEAR(e.velocity.y(), -0.3, 0.01);
  EXPECT_GE(e.inliers, 30);
  EXPECT_LT(e.inliers, 42);
}

TEST(RadarEgoVelocity, UnwrapsTheTdmMimoDopplerAmbiguity) {
  // 1.5 m/s forward with v_max 1 m/s: points ahead measure +0.5 instead of -1.5.
  const Eigen::Vector2d v(1.5, 0.2);
  EgoVelocityOptions options;
  options.max_unambiguous_velocity_mps = 1.0;
  const Eigen::Vector2d prior(1.4, 0.0);
  const EgoVelocity e = EstimateEgoVelocity(Frame(v, 40, 0, 1.0, 2), options, 3, &prior);
  ASSERT_TRUE(e.valid);
  EXPECT_NEAR(e.velocity.x(), 1.5, 1e-4);
  EXPECT_NEAR(e.velocity.y(), 0.2, 1e-4);
  // Without the wrap in the model, the fit lands elsewhere.
  const EgoVelocity naive = EstimateEgoVelocity(Frame(v, 40, 0, 1.0, 2), {}, 3);
  EXPECT_FALSE(naive.valid && std::abs(naive.velocity.x() - 1.5) < 0.05);
}

TEST(RadarEgoVelocity, SlowPlatformWithCoarseDopplerBinsIsNotTakenForAnAlias) {
  // The bundled AWR1443 profile: Doppler bins of 0.633 m/s, v_max 5.06 m/s. A robot at
  // 0.45 m/s measures each static point as 0 or -1 bin; a hypothesis 2 v_max away fits the
  // bins as well, and only the platform's top speed rules it out.
  const double bin = 0.633, v_max = 8 * bin;
  EgoVelocityOptions options = EgoVelocityOptionsForRadar(v_max, bin);
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    std::vector<RadarPoint> frame = Frame({0.45, 0.05}, 25, 5, v_max, seed);
    for (RadarPoint& p : frame) p.velocity = static_cast<float>(bin * std::round(p.velocity / bin));
    const EgoVelocity e = EstimateEgoVelocity(frame, options, seed);
    if (!e.valid) continue;
    EXPECT_LE(e.velocity.norm(), options.max_speed_mps) << "seed " << seed;
    EXPECT_LT((e.velocity - Eigen::Vector2d(0.45, 0.05)).norm(), bin) << "seed " << seed;
  }
  options.max_speed_mps = -1;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("max_speed_mps"), std::string::npos) << error;
}

TEST(RadarEgoVelocity, TooFewPointsGiveNoEstimateAndSameSeedSameAnswer) {
  EXPECT_FALSE(EstimateEgoVelocity(Frame({1, 0}, 3, 0, 0, 4), {}, 1).valid);
  const auto frame = Frame({0.5, 0.1}, 20, 8, 0, 5);
  const EgoVelocity a = EstimateEgoVelocity(frame, {}, 9), b = EstimateEgoVelocity(frame, {}, 9);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.inliers, b.inliers);
}

}  // namespace
}  // namespace millimap::mapping
