// Differential-drive wheel odometry (Borenstein & Feng 1996): each error source against its
// closed form, and the random wheel error's variance against its prediction.

#include "sim/trajectory/wheel_odometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/core/error.h"

namespace millimap {
namespace {

// Straight along +x, `length` m in keyframes `step` m apart.
Trajectory Straight(double length, double step = 0.01) {
  Trajectory t;
  const int n = static_cast<int>(std::lround(length / step));
  for (int i = 0; i <= n; ++i) t.Append(MakePose(i * 0.1, Pose2D{i * step, 0, 0}));
  return t;
}

// Turning on the spot by `angle` rad (counter-clockwise when positive), 1 degree a keyframe.
Trajectory Spin(double angle) {
  Trajectory t;
  const int n = static_cast<int>(std::lround(std::abs(angle) / (M_PI / 180)));
  for (int i = 0; i <= n; ++i) t.Append(MakePose(i * 0.1, Pose2D{0, 0, angle * i / n}));
  return t;
}

DifferentialDriveErrors Exact() {
  DifferentialDriveErrors e;
  e.diameter_ratio = e.wheelbase_ratio = e.distance_scale = 1;
  e.wheel_noise_m_per_sqrt_m = 0;
  return e;
}

Pose2D End(const Trajectory& truth, const DifferentialDriveErrors& e, uint64_t seed = 1) {
  Random random(seed);
  const PoseStamped p = SimulateDifferentialDriveOdometry(truth, e, random).keyframes().back();
  return Pose2D{p.x, p.y, YawOf(p)};
}

TEST(WheelOdometryTest, ExactWheelsFollowTheTruth) {
  const Pose2D end = End(Straight(5), Exact());
  EXPECT_NEAR(end.x, 5, 1e-9);
  EXPECT_NEAR(end.y, 0, 1e-12);
  EXPECT_NEAR(End(Spin(M_PI / 2), Exact()).yaw, M_PI / 2, 1e-9);
}

TEST(WheelOdometryTest, UnequalDiametersBendAStraightRunIntoAnArc) {
  // Straight truth, Ed = 1.01, b = 0.34 m: the encoders report s (Ed + 1) / (2 Ed) on the right
  // and s (Ed + 1) / 2 on the left, so over L = 10 m the odometry turns by
  //   L (Ed + 1) (1 / Ed - 1) / (2 b) = L (1 - Ed^2) / (2 Ed b) = -0.29267 rad
  // along an arc of length L (Ed + 1)^2 / (4 Ed) = 10.000248 m, ending at the chord
  //   (l / T) (sin T, 1 - cos T).
  DifferentialDriveErrors e = Exact();
  e.diameter_ratio = 1.01;
  const double turn = 10 * (1 - 1.01 * 1.01) / (2 * 1.01 * 0.34);
  const double arc = 10 * 2.01 * 2.01 / (4 * 1.01);
  const Pose2D end = End(Straight(10), e);
  EXPECT_NEAR(end.yaw, turn, 1e-9);
  EXPECT_NEAR(end.x, arc / turn * std::sin(turn), 1e-4);
  EXPECT_NEAR(end.y, arc / turn * (1 - std::cos(turn)), 1e-4);
  // Borenstein & Feng: unequal diameters do not change an on-the-spot turn, to first order in
  // Ed - 1; exactly, the wheels' mean encoder gain scales it by (Ed + 1)^2 / (4 Ed).
  EXPECT_NEAR(End(Spin(M_PI / 2), e).yaw, M_PI / 2 * 2.01 * 2.01 / (4 * 1.01), 1e-9);
  EXPECT_NEAR(End(Spin(M_PI / 2), e).yaw, M_PI / 2, 1e-4);
}

TEST(WheelOdometryTest, WheelbaseErrorScalesEveryTurnByEb) {
  // The wheels roll Eb b / 2 per radian; dividing by the nominal b reports Eb times the turn.
  DifferentialDriveErrors e = Exact();
  e.wheelbase_ratio = 336.17 / 340;
  EXPECT_NEAR(End(Spin(M_PI / 2), e).yaw, e.wheelbase_ratio * M_PI / 2, 1e-9);
  EXPECT_NEAR(End(Spin(-M_PI / 2), e).yaw, -e.wheelbase_ratio * M_PI / 2, 1e-9);
  // A straight run does not involve the wheelbase.
  const Pose2D end = End(Straight(4), e);
  EXPECT_NEAR(end.x, 4, 1e-9);
  EXPECT_NEAR(end.yaw, 0, 1e-12);
}

TEST(WheelOdometryTest, DiameterScaleScalesDistances) {
  DifferentialDriveErrors e = Exact();
  e.distance_scale = 1.02;  // wheels 2 % larger than nominal: the odometry under-reports
  EXPECT_NEAR(End(Straight(6), e).x, 6 / 1.02, 1e-9);
}

TEST(WheelOdometryTest, RandomWheelErrorsGiveThePredictedVariances) {
  // Straight L = 8 m, each wheel's travel with variance k L (k = sigma^2 per metre):
  //   distance var((s_R + s_L) / 2) = k L / 2,   heading var((s_R - s_L) / b) = 2 k L / b^2.
  // (The distance is the odometry path's length; its x also loses L <theta^2> / 2 to the
  // wandering heading.)
  DifferentialDriveErrors e = Exact();
  e.wheel_noise_m_per_sqrt_m = 0.003;
  const double k = 0.003 * 0.003, L = 8, b = e.wheelbase_m;
  const Trajectory truth = Straight(L, 0.05);
  constexpr int kRuns = 2000;  // relative std of a variance estimate: 3.2 %
  double sum_x = 0, sum_x2 = 0, sum_yaw = 0, sum_yaw2 = 0;
  for (int s = 0; s < kRuns; ++s) {
    Random random(100 + s);
    const Trajectory odom = SimulateDifferentialDriveOdometry(truth, e, random);
    const Pose2D end{odom.keyframes().back().x, 0, YawOf(odom.keyframes().back())};
    const double distance = odom.Length() - L;
    sum_x += distance;
    sum_x2 += distance * distance;
    sum_yaw += end.yaw;
    sum_yaw2 += end.yaw * end.yaw;
  }
  const double var_x = sum_x2 / kRuns - (sum_x / kRuns) * (sum_x / kRuns);
  const double var_yaw = sum_yaw2 / kRuns - (sum_yaw / kRuns) * (sum_yaw / kRuns);
  EXPECT_NEAR(var_x, k * L / 2, k * L / 2 * 0.12);
  EXPECT_NEAR(var_yaw, 2 * k * L / (b * b), 2 * k * L / (b * b) * 0.12);
}

TEST(WheelOdometryTest, SameSeedSamePosesAndOtherSeedOthers) {
  const Trajectory truth = Straight(3);
  const WheelOdometryOptions defaults;
  EXPECT_EQ(SimulateWheelOdometry(truth, defaults, 5).keyframes(),
            SimulateWheelOdometry(truth, defaults, 5).keyframes());
  EXPECT_NE(SimulateWheelOdometry(truth, defaults, 5).keyframes(),
            SimulateWheelOdometry(truth, defaults, 6).keyframes());
}

TEST(WheelOdometryTest, ProfilesAndBadValues) {
  EXPECT_EQ(OdometryProfile("calibrated").wheels.diameter_ratio,
            WheelOdometryOptions{}.wheels.diameter_ratio);
  EXPECT_EQ(OdometryProfile("uncalibrated").wheels.diameter_ratio, 1.00084);
  EXPECT_EQ(OdometryProfile("amcl").model, WheelOdometryOptions::Model::kAmcl);
  EXPECT_THROW(OdometryProfile("fast"), InputError);
  WheelOdometryOptions bad;
  bad.wheels.wheelbase_ratio = 0;
  std::string error;
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_NE(error.find("wheelbase_ratio"), std::string::npos) << error;
  EXPECT_THROW(SimulateWheelOdometry(Straight(1), bad, 1), InputError);
}

}  // namespace
}  // namespace millimap
