// Hand-held mode: chest height with bob, steps at the walking cadence, PDR drift.

#include <gtest/gtest.h>

#include <cmath>

#include "sim/trajectory/pedestrian_dead_reckoning.h"
#include "tests/sim/trajectory/test_maps.h"

namespace millimap {
namespace {

// A straight 20 m walk along +x at 1.26 m/s, keyframes every 2 cm.
Trajectory StraightWalk() {
  Trajectory t;
  for (int i = 0; i <= 1000; ++i) t.Append(MakePose(i * 0.02 / 1.26, Pose2D{i * 0.02, 0, 0}));
  return t;
}

TEST(HandheldTest, ChestHeightBobAndCadence) {
  const HandheldOptions o;
  const Trajectory truth = AddWalkingMotion(StraightWalk(), o);
  double zmin = 1e9, zmax = -1e9;
  for (const auto& p : truth.keyframes()) {
    zmin = std::min(zmin, p.z);
    zmax = std::max(zmax, p.z);
  }
  EXPECT_NEAR(0.5 * (zmin + zmax), o.chest_height_m, 1e-3);
  EXPECT_NEAR(zmax - zmin, 2 * o.bob_amplitude_m, 1e-3);
  // One bob per step: z is back at its top after every 0.7 m (phase = s / L).
  EXPECT_NEAR(truth.keyframes()[35].z, o.chest_height_m + o.bob_amplitude_m, 1e-9);
  std::vector<double> steps;
  DeadReckon(StraightWalk(), o, 1, &steps);
  // 20 m / 0.7 m = 28 steps, at 1.26 / 0.7 = 1.8 Hz.
  ASSERT_EQ(steps.size(), 28u);
  const double cadence = (steps.size() - 1) / (steps.back() - steps.front());
  EXPECT_NEAR(cadence, 1.8, 0.01);
}

TEST(HandheldTest, StepLengthNoiseGivesTheExpectedAlongTrackSpread) {
  // Only step-length noise: 28 steps of 0.7 m each scaled by (1 + N(0, 0.05)), heading exact,
  // so var(x error) = 28 (0.05 * 0.7)^2 = 0.0343 m^2.
  HandheldOptions o;
  o.heading_noise_rad = 0;
  o.heading_random_walk_rad_per_sqrt_s = 0;
  const Trajectory walk = StraightWalk();
  std::vector<double> errors;
  for (int s = 0; s < 1000; ++s) {
    const PoseStamped end = DeadReckon(walk, o, s, nullptr).keyframes().back();
    errors.push_back(end.x - 28 * 0.7);
    ASSERT_NEAR(end.y, 0, 1e-12);
  }
  double mean = 0, var = 0;
  for (double e : errors) mean += e / errors.size();
  for (double e : errors) var += (e - mean) * (e - mean) / (errors.size() - 1);
  EXPECT_NEAR(var, 28 * std::pow(0.05 * 0.7, 2), 0.0343 * 0.15);
}

TEST(HandheldTest, HeadingRandomWalkMakesDriftGrow) {
  // Only the gyro random walk: heading error after time t has variance sigma^2 t, so the
  // lateral spread at the end exceeds that at the middle.
  HandheldOptions o;
  o.step_length_noise = 0;
  o.heading_noise_rad = 0;
  o.heading_random_walk_rad_per_sqrt_s = 0.02;
  const Trajectory walk = StraightWalk();
  double var_mid = 0, var_end = 0;
  for (int s = 0; s < 400; ++s) {
    const Trajectory estimate = DeadReckon(walk, o, s, nullptr);
    const auto& k = estimate.keyframes();
    var_mid += k[k.size() / 2].y * k[k.size() / 2].y / 400;
    var_end += k.back().y * k.back().y / 400;
  }
  EXPECT_GT(var_end, 4 * var_mid);  // ~ t^3 growth: (2)^3 = 8 to first order
}

TEST(HandheldTest, WalksTheOfficeAtChestHeight) {
  const auto office = testing_util::MakeOfficeMap();
  const HandheldRun run = SimulateHandheld(office.map, HandheldOptions{}, 3);
  ASSERT_FALSE(run.truth.empty());
  ASSERT_GT(run.step_times.size(), 20u);
  EXPECT_NEAR(run.truth.keyframes()[10].z, 1.3, 0.03);
  EXPECT_EQ(run.pdr.keyframes().size(), run.step_times.size() + 1);
  // Same seed, same estimate.
  EXPECT_EQ(SimulateHandheld(office.map, HandheldOptions{}, 3).pdr.keyframes(),
            run.pdr.keyframes());
}

}  // namespace
}  // namespace millimap
