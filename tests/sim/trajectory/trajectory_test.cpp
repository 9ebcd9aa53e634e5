// Trajectory interpolation and pose composition.

#include "sim/trajectory/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/error.h"

namespace millimap {
namespace {

TEST(TrajectoryTest, InterpolatesPositionAndSlerpsYaw) {
  // From (0, 0) heading 0 to (2, 4) heading pi/2 in 2 s: at 0.5 s, a quarter of the way,
  // (0.5, 1) and heading pi/8.
  const Trajectory t({MakePose(0, {0, 0, 0}), MakePose(2, {2, 4, M_PI / 2}, 1.0)});
  const PoseStamped p = t.PoseAt(0.5);
  EXPECT_NEAR(p.x, 0.5, 1e-12);
  EXPECT_NEAR(p.y, 1.0, 1e-12);
  EXPECT_NEAR(p.z, 0.25, 1e-12);
  EXPECT_NEAR(YawOf(p), M_PI / 8, 1e-12);
  // Clamped outside the span.
  EXPECT_EQ(t.PoseAt(-1).x, 0);
  EXPECT_EQ(t.PoseAt(5).y, 4);
  EXPECT_EQ(t.Sample(2).size(), 5u);  // 0, 0.5, 1, 1.5, 2
  EXPECT_NEAR(t.Length(), std::sqrt(4 + 16 + 1), 1e-12);
  EXPECT_THROW(Trajectory({MakePose(1, {}), MakePose(0, {})}), std::invalid_argument);
}

TEST(TrajectoryTest, SensorPoseComposesTheExtrinsic) {
  // Body at (1, 2, 0) facing +y (yaw pi/2); sensor 0.2 m ahead and 0.3 m up in the body:
  // in the world it is at (1, 2.2, 0.3), facing +y too.
  const PoseStamped body = MakePose(3, {1, 2, M_PI / 2});
  const PoseStamped s =
      SensorPose(body, SensorExtrinsic::FromNumbers({0.2, 0, 0.3, 0, 0, 0, 1}, "test"));
  EXPECT_NEAR(s.x, 1, 1e-12);
  EXPECT_NEAR(s.y, 2.2, 1e-12);
  EXPECT_NEAR(s.z, 0.3, 1e-12);
  EXPECT_NEAR(YawOf(s), M_PI / 2, 1e-12);
  EXPECT_EQ(s.t, 3);
  EXPECT_THROW(SensorPose(body, SensorExtrinsic::FromNumbers({0, 0, 0, 0, 0, 0, 2}, "test")),
               InputError);
}

TEST(TrajectoryTest, WrapAngle) {
  EXPECT_NEAR(WrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(-5 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(0.25), 0.25, 1e-15);
}

}  // namespace
}  // namespace millimap
