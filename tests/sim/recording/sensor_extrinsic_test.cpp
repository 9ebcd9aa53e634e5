// SensorExtrinsic: the 7 numbers in and out, the errors for numbers that are no mount, and the
// transform against one computed by hand.

#include "sim/recording/sensor_extrinsic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/core/error.h"
#include "tests/support/input_error.h"

namespace millimap {
namespace {

using testing::InputErrorOf;

TEST(SensorExtrinsic, TheSevenNumbersComeBackBitExactly) {
  const double h = std::sqrt(0.5);  // cos and sin of 45 degrees: a 90 degree yaw
  const std::vector<double> numbers{0.2, -0.1, 0.35, 0, 0, h, h};
  EXPECT_EQ(SensorExtrinsic::FromNumbers(numbers, "test").Numbers(), numbers);
  // As given, not renormalised: a hand-rounded quaternion is written back unchanged.
  const std::vector<double> rounded{1, 2, 3, 0, 0, 0.7071, 0.7071};
  EXPECT_EQ(SensorExtrinsic::FromNumbers(rounded, "test").Numbers(), rounded);
}

TEST(SensorExtrinsic, DefaultsToTheIdentity) {
  const SensorExtrinsic identity;
  EXPECT_EQ(identity.Numbers(), (std::vector<double>{0, 0, 0, 0, 0, 0, 1}));
  EXPECT_TRUE(identity.Isometry().matrix() == Eigen::Matrix4d::Identity());
  EXPECT_EQ(identity, SensorExtrinsic::FromNumbers({0, 0, 0, 0, 0, 0, 1}, "test"));
}

TEST(SensorExtrinsic, NumbersThatAreNoMountAreInputErrorsNamingTheirSource) {
  const std::string where = "run/recording.yaml:20: key 'streams.radar.extrinsic'";
  const auto error = [&](const std::vector<double>& numbers) {
    return InputErrorOf([&] { SensorExtrinsic::FromNumbers(numbers, where); });
  };
  EXPECT_EQ(error({0, 0, 0, 0, 0, 0, 2}),
            where + ": expected a unit quaternion qx qy qz qw, its norm is 2");
  EXPECT_EQ(error({0, 0, 0, 0, 0, 0, 0}),
            where + ": expected a unit quaternion qx qy qz qw, its norm is 0");
  EXPECT_EQ(error({0, 0, 0, 0, 0, 1}), where + ": expected 7 numbers x y z qx qy qz qw, got 6");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error({nan, 0, 0, 0, 0, 0, 1}), where + ": expected finite numbers x y z qx qy qz qw");
  EXPECT_EQ(error({0, 0, 0, 0, 0, 0, 1.0005}), "");  // within the pose files' 1e-3
}

TEST(SensorExtrinsic, IsometryMovesAPointAsComputedByHand) {
  // 90 degrees about z (qz = qw = sqrt(1/2)), then 1 m forward, 2 m left, 0.5 m up: the sensor's
  // x axis is the body's y axis, its y axis the body's -x.
  const double h = std::sqrt(0.5);
  const Eigen::Isometry3d body_T_sensor =
      SensorExtrinsic::FromNumbers({1, 2, 0.5, 0, 0, h, h}, "test").Isometry();
  EXPECT_TRUE((body_T_sensor * Eigen::Vector3d(3, 0, 0)).isApprox(Eigen::Vector3d(1, 5, 0.5)));
  EXPECT_TRUE((body_T_sensor * Eigen::Vector3d(0, 3, 1)).isApprox(Eigen::Vector3d(-2, 2, 1.5)));
  // A rounded quaternion gives a rotation all the same (normalised).
  const Eigen::Matrix3d r =
      SensorExtrinsic::FromNumbers({0, 0, 0, 0, 0, 0.7071, 0.7071}, "test").Isometry().linear();
  EXPECT_TRUE((r * r.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

TEST(SensorExtrinsic, FromIsometryKeepsTheTransform) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0.1, 0, 0.35);
  t.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  const SensorExtrinsic e = SensorExtrinsic::FromIsometry(t);
  EXPECT_TRUE(e.Isometry().isApprox(t, 1e-12));
  EXPECT_NEAR(e.rotation().norm(), 1, 1e-12);
  EXPECT_EQ(e, SensorExtrinsic::FromNumbers(e.Numbers(), "test"));
  EXPECT_NE(e, SensorExtrinsic());
}

}  // namespace
}  // namespace millimap
