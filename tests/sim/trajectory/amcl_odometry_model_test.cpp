// The `amcl` odometry profile: drift statistics against the analytic prediction of the alpha
// model (Probabilistic Robotics table 5.6).

#include "sim/trajectory/amcl_odometry_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/trajectory/wheel_odometry.h"

namespace millimap {
namespace {

// Straight along +x: keyframes every d = 0.2 m (one odometry increment each), n steps.
Trajectory StraightLine(int n, double d) {
  Trajectory t;
  for (int i = 0; i <= n; ++i) t.Append(MakePose(i * d, Pose2D{i * d, 0, 0}));
  return t;
}

// Turning on the spot: keyframes every pi/6 (one increment each), n increments.
Trajectory SpinOnTheSpot(int n) {
  Trajectory t;
  for (int i = 0; i <= n; ++i) t.Append(MakePose(i, Pose2D{0, 0, i * M_PI / 6}));
  return t;
}

struct Moments {
  double mean_x = 0, var_x = 0, mean_y = 0, var_y = 0, mean_yaw = 0, var_yaw = 0;
};

// Final-pose error statistics over `runs` seeded runs.
Moments FinalErrors(const Trajectory& truth, const AmclOdometryNoise& noise, int runs) {
  WheelOdometryOptions o = OdometryProfile("amcl");
  o.amcl = noise;
  const PoseStamped end = truth.keyframes().back();
  std::vector<double> ex, ey, eyaw;
  for (int s = 0; s < runs; ++s) {
    const PoseStamped odom = SimulateWheelOdometry(truth, o, 1000 + s).keyframes().back();
    ex.push_back(odom.x - end.x);
    ey.push_back(odom.y - end.y);
    eyaw.push_back(WrapAngle(YawOf(odom) - YawOf(end)));
  }
  auto moments = [](const std::vector<double>& v, double* mean, double* var) {
    *mean = 0;
    for (double x : v) *mean += x / v.size();
    *var = 0;
    for (double x : v) *var += (x - *mean) * (x - *mean) / (v.size() - 1);
  };
  Moments m;
  moments(ex, &m.mean_x, &m.var_x);
  moments(ey, &m.mean_y, &m.var_y);
  moments(eyaw, &m.mean_yaw, &m.var_yaw);
  return m;
}

constexpr int kRuns = 2000;  // relative std of a variance estimate: sqrt(2 / 2000) = 3.2 %

TEST(AmclOdometryModelTest, AlongTrackVarianceIsAlpha3TimesSumOfSquaredSteps) {
  // Only alpha3: each of n steps of d adds N(0, alpha3 d^2) to the distance and nothing else,
  // so var(x error) = n alpha3 d^2 = 50 * 0.05 * 0.04 = 0.1 m^2, and y stays exact.
  AmclOdometryNoise o;
  o.alpha1 = o.alpha2 = o.alpha4 = 0;
  o.alpha3 = 0.05;
  const Moments m = FinalErrors(StraightLine(50, 0.2), o, kRuns);
  EXPECT_NEAR(m.var_x, 0.1, 0.1 * 0.12);
  EXPECT_NEAR(m.mean_x, 0, 4 * std::sqrt(0.1 / kRuns));
  EXPECT_NEAR(m.var_y, 0, 1e-20);
}

TEST(AmclOdometryModelTest, CrossTrackVarianceFollowsTheAccumulatedHeadingError) {
  // Only alpha2: step k turns by e1_k ~ N(0, alpha2 d^2) before and e2_k after its
  // translation. To first order the final lateral error is
  //   y = d * sum_k [ e1_k (n - k + 1) + e2_k (n - k) ],
  // var y = alpha2 d^4 [ sum_{m=1..n} m^2 + sum_{m=0..n-1} m^2 ]
  //       = alpha2 d^4 [ n(n+1)(2n+1)/6 + (n-1)n(2n-1)/6 ];
  // n = 50, d = 0.2, alpha2 = 0.01: 0.01 * 0.0016 * (42925 + 40425) = 1.3336 m^2.
  // Final heading: var = 2 n alpha2 d^2 = 0.04 rad^2 (small enough for the linearisation).
  AmclOdometryNoise o;
  o.alpha1 = o.alpha3 = o.alpha4 = 0;
  o.alpha2 = 0.01;
  const Moments m = FinalErrors(StraightLine(50, 0.2), o, kRuns);
  EXPECT_NEAR(m.var_y, 1.3336, 1.3336 * 0.12);
  EXPECT_NEAR(m.var_yaw, 0.04, 0.04 * 0.12);
  EXPECT_NEAR(m.mean_y, 0, 4 * std::sqrt(1.3336 / kRuns));
}

TEST(AmclOdometryModelTest, RotationNoiseScalesWithAlpha1) {
  // Spinning: each increment is rot2 = pi/6 (no translation, so rot1 = 0), with heading noise
  // N(0, alpha1 (pi/6)^2). After 12 increments: var yaw = 12 alpha1 (pi/6)^2 = 0.3290 (alpha1
  // 0.1). alpha4 moves the robot: trans^ = -N(0, alpha4 (pi/6)^2) per increment, along the
  // (unperturbed, rot1 = 0) heading of each step; the displacement's variance summed over x
  // and y is 12 alpha4 (pi/6)^2 = 0.0329 (alpha4 0.01).
  AmclOdometryNoise o;
  o.alpha1 = 0.1;
  o.alpha4 = 0.01;
  o.alpha2 = o.alpha3 = 0;
  const Moments m = FinalErrors(SpinOnTheSpot(12), o, kRuns);
  const double step = M_PI / 6;
  EXPECT_NEAR(m.var_yaw, 12 * 0.1 * step * step, 12 * 0.1 * step * step * 0.12);
  EXPECT_NEAR(m.var_x + m.var_y, 12 * 0.01 * step * step, 12 * 0.01 * step * step * 0.15);
}

TEST(AmclOdometryModelTest, NoNoiseFollowsTheTruthAndSameSeedSamePoses) {
  WheelOdometryOptions exact = OdometryProfile("amcl");
  exact.amcl.alpha1 = exact.amcl.alpha2 = exact.amcl.alpha3 = exact.amcl.alpha4 = 0;
  const Trajectory truth = StraightLine(20, 0.2);
  const PoseStamped end = SimulateWheelOdometry(truth, exact, 1).keyframes().back();
  EXPECT_NEAR(end.x, 4.0, 1e-9);
  EXPECT_NEAR(end.y, 0, 1e-12);
  const WheelOdometryOptions defaults = OdometryProfile("amcl");
  EXPECT_EQ(SimulateWheelOdometry(truth, defaults, 5).keyframes(),
            SimulateWheelOdometry(truth, defaults, 5).keyframes());
  EXPECT_NE(SimulateWheelOdometry(truth, defaults, 5).keyframes(),
            SimulateWheelOdometry(truth, defaults, 6).keyframes());
}

TEST(AmclOdometryModelTest, IncrementsFollowTable5_6) {
  // From (1, 1, 0) to (2, 2, pi): rot1 = atan2(1, 1) - 0 = pi/4, trans = sqrt 2,
  // rot2 = pi - pi/4 = 3 pi/4; applying it to the start gives the end back.
  const OdometryIncrement d = IncrementBetween({1, 1, 0}, {2, 2, M_PI});
  EXPECT_NEAR(d.rot1, M_PI / 4, 1e-12);
  EXPECT_NEAR(d.trans, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(d.rot2, 3 * M_PI / 4, 1e-12);
  const Pose2D back = ApplyIncrement({1, 1, 0}, d);
  EXPECT_NEAR(back.x, 2, 1e-12);
  EXPECT_NEAR(back.y, 2, 1e-12);
  EXPECT_NEAR(std::abs(back.yaw), M_PI, 1e-12);
}

}  // namespace
}  // namespace millimap
