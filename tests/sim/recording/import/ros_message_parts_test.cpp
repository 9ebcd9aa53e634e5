// The pieces of the ROS importers with known answers: the tf tree, PointCloud2 decoding, topic
// choice and the CDR reader.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "sim/core/error.h"
#include "sim/recording/import/cdr_reader.h"
#include "sim/recording/import/point_cloud2.h"
#include "sim/recording/import/ros_topic_selection.h"
#include "sim/recording/import/tf_tree.h"
#include "tests/sim/recording/import/ros2_fixtures.h"

namespace millimap {
namespace {

RosTransformStamped Edge(const std::string& parent, const std::string& child, double x,
                         double yaw) {
  RosTransformStamped t;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation = {x, 0, 0};
  t.transform.rotation = {0, 0, std::sin(yaw / 2), std::cos(yaw / 2)};
  return t;
}

TEST(TfTree, ComposesAcrossBranchesAndInterpolatesDynamicEdges) {
  TfTree tf;
  tf.Add(Edge("base_link", "radar", 0.5, M_PI / 2), true, 0);
  tf.Add(Edge("/base_link", "lidar", -0.5, 0), true, 0);  // a leading slash names the same frame
  tf.Add(Edge("odom", "base_link", 0, 0), false, 1.0);
  tf.Add(Edge("odom", "base_link", 2, 0), false, 2.0);
  // A point 1 m ahead of the radar (turned 90 degrees) in the lidar frame: (0.5 + 0.5, 1).
  const Eigen::Vector3d p = *tf.Lookup("lidar", "radar", 0) * Eigen::Vector3d(1, 0, 0);
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 1.0, 1e-12);
  EXPECT_NEAR(tf.Lookup("odom", "base_link", 1.5)->translation().x(), 1.0, 1e-12);
  EXPECT_NEAR(tf.Lookup("odom", "base_link", 9.0)->translation().x(), 2.0, 1e-12);  // held
  EXPECT_FALSE(tf.Lookup("odom", "camera", 0).has_value());
  EXPECT_EQ(tf.DynamicTimes("odom", "radar"), (std::vector<double>{1.0, 2.0}));
  EXPECT_TRUE(tf.DynamicTimes("base_link", "radar").empty());
}

// A one-row cloud of `count` points with the given fields and raw point bytes.
RosPointCloud2 Cloud(std::vector<RosPointField> fields, uint32_t step,
                     const std::string& data, bool big_endian = false) {
  RosPointCloud2 c;
  c.fields = std::move(fields);
  c.point_step = step;
  c.height = 1;
  c.width = static_cast<uint32_t>(data.size() / step);
  c.row_step = c.width * step;
  c.data = data;
  c.is_bigendian = big_endian;
  return c;
}

TEST(PointCloud2, ReadsAnyDatatypeAndByteOrderAndDropsNonFinitePoints) {
  // Big-endian float64 x, y, z and an int16 velocity... (fields of mixed types).
  auto be64 = [](double v) {
    uint64_t bits;
    std::memcpy(&bits, &v, 8);
    std::string s(8, '\0');
    for (int i = 0; i < 8; ++i) s[i] = static_cast<char>(bits >> (8 * (7 - i)));
    return s;
  };
  const std::vector<RosPointField> fields = {
      {"x", 0, 8, 1}, {"y", 8, 8, 1}, {"z", 16, 8, 1}, {"velocity", 24, 8, 1}};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::string data = be64(1.5) + be64(-2) + be64(0.25) + be64(-0.5) + be64(nan) + be64(1) +
                           be64(1) + be64(0);
  const std::vector<RadarPoint> points =
      RadarPointsFromCloud(Cloud(fields, 32, data, true), {}, "test");
  ASSERT_EQ(points.size(), 1u);  // the NaN point dropped
  EXPECT_FLOAT_EQ(points[0].x, 1.5f);
  EXPECT_FLOAT_EQ(points[0].y, -2.0f);
  EXPECT_FLOAT_EQ(points[0].velocity, -0.5f);
  EXPECT_THROW(RadarPointsFromCloud(Cloud({{"x", 0, 7, 1}}, 4, std::string(4, '\0')), {}, "t"),
               InputError);  // no y, z
  EXPECT_THROW(RadarPointsFromCloud(Cloud(fields, 16, std::string(32, '\0')), {}, "t"),
               InputError);  // fields beyond point_step
}

TEST(PointCloud2, LaserScanBecomesPointsInItsPlane) {
  RosLaserScan scan;
  scan.angle_min = 0;
  scan.angle_increment = M_PI / 2;
  scan.range_min = 0.1f;
  scan.range_max = 10;
  scan.ranges = {1, 2, 50, std::numeric_limits<float>::infinity()};
  const std::vector<LidarPoint> points = LidarPointsFromScan(scan, "scan");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_NEAR(points[1].x, 0, 1e-6);
  EXPECT_NEAR(points[1].y, 2, 1e-6);
}

std::vector<RosTopic> Topics() {
  return {{"/radar/points", kPointCloud2Type, 5, 0, 1},
          {"/velodyne_points", kPointCloud2Type, 5, 0, 1},
          {"/scan", kLaserScanType, 5, 0, 1},
          {"/odom", kOdometryType, 5, 0, 1},
          {"/ti_mmwave/radar_odom", kOdometryType, 5, 0, 1},
          {"/tf", kTfMessageType, 5, 0, 1},
          {"/tf_static", kTfMessageType, 1, 0, 0}};
}

TEST(RosTopicSelection, PicksTheOnlyCandidateAndNamesTheFlagOtherwise) {
  RosTopicRequest request;
  request.lidar = "/scan";
  const RosTopicChoice choice = ChooseRosTopics(Topics(), request, "bag");
  EXPECT_EQ(choice.radar, "/radar/points");
  EXPECT_EQ(choice.lidar_type, kLaserScanType);
  EXPECT_EQ(choice.odom, "/odom");  // not the radar's twist-only odometry
  EXPECT_EQ(choice.tf_static, std::vector<std::string>{"/tf_static"});
  EXPECT_EQ(choice.tf_dynamic, std::vector<std::string>{"/tf"});
  try {
    ChooseRosTopics(Topics(), {}, "bag");
    FAIL() << "two lidar candidates chosen between";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--lidar-topic"), std::string::npos) << what;
    EXPECT_NE(what.find("/velodyne_points, /scan"), std::string::npos) << what;
  }
  EXPECT_THROW(ChooseRosTopics({{"/chatter", "std_msgs/String", 1, 0, 0}}, {}, "bag"),
               InputError);
}

TEST(CdrReader, AlignsAfterTheEncapsulationHeaderAndRefusesShortBuffers) {
  testing::CdrWriter w;
  w.U8(7);
  w.F64(2.5);  // aligned to 8 counted from byte 4: 7 bytes of padding
  w.String("abc");
  w.U32(9);
  ASSERT_EQ(w.bytes().size(), 4u + 1 + 7 + 8 + 4 + 4 + 4);
  CdrReader r(w.bytes(), "buffer");
  EXPECT_EQ(r.U8(), 7);
  EXPECT_EQ(r.F64(), 2.5);
  EXPECT_EQ(r.String(), "abc");
  EXPECT_EQ(r.U32(), 9u);
  EXPECT_THROW(r.U32(), InputError);
  try {
    CdrReader short_buffer(std::string("\x00\x01", 2), "file: offset 7");
    FAIL() << "a 2-byte CDR buffer read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "file: offset 7: CDR buffer of 2 bytes, shorter than its 4-byte encapsulation "
              "header");
  }
  EXPECT_THROW(CdrReader(std::string("\x00\x07\x00\x00", 4), "x"), InputError);  // XCDR2
}

}  // namespace
}  // namespace millimap
