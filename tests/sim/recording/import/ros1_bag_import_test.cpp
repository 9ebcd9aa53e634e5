// ROS 1 bags written by an independent writer (Debian's python3-rosbag, make_ros1_bags.py) and
// read through rosbag_storage into Recordings.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sim/core/error.h"
#include "sim/recording/import/ros1/ros1_bag_source.h"
#include "sim/recording/import/ros_bag_import.h"
#include "sim/recording/recording_reader.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {

namespace fs = std::filesystem;

class Ros1BagImport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = (testing::ProcessTestRoot() / "Ros1BagImport").string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const std::string command = std::string(MILLIMAP_PYTHON3) + " " + MILLIMAP_SOURCE_DIR +
                                "/tests/sim/recording/import/make_ros1_bags.py " + dir_;
    ASSERT_EQ(std::system(command.c_str()), 0) << command << " (python3-rosbag installed?)";
  }

  static std::string Bag(const std::string& name) { return dir_ + "/" + name + ".bag"; }
  static std::string Out(const std::string& name) { return dir_ + "/out_" + name; }

  static RosImportResult Import(const std::string& bag, const std::string& out,
                                RosImportOptions options = {}) {
    std::unique_ptr<RosBagSource> source = OpenRos1Bag(Bag(bag));
    return ImportRosBag(*source, options, Out(out));
  }

  static std::string dir_;
};
std::string Ros1BagImport::dir_;

TEST_F(Ros1BagImport, EveryChunkCompressionGivesTheSameRecording) {
  RosImportOptions options;
  options.radar.intensity_is_snr_db = true;
  std::vector<std::vector<RadarFrame>> radar;
  for (const char* compression : {"none", "bz2", "lz4"}) {
    SCOPED_TRACE(compression);
    const std::string name = std::string("sensors_") + compression;
    const RosImportResult result = Import(name, name, options);
    EXPECT_EQ(result.chosen.radar, "/ti_mmwave/radar_scan_pcl");
    EXPECT_EQ(result.chosen.lidar, "/velodyne_points");
    EXPECT_EQ(result.chosen.odom, "/odom");
    EXPECT_EQ(result.chosen.imu, "/imu/data");
    EXPECT_EQ(result.body_frame, "base_link");
    EXPECT_EQ(result.topics.size(), 6u);
    EXPECT_TRUE(result.radar_has_velocity);
    EXPECT_EQ(result.dropped_messages, 0u);
    const RecordingReader run = RecordingReader::Open(Out(name));
    EXPECT_EQ(run.header().source, "ros1 bag import " + Bag(name));
    ASSERT_EQ(run.num_radar_frames(), 5u);
    EXPECT_NEAR(run.radar_time(0), 0.0, 1e-6);  // the header stamps, from the first message
    EXPECT_NEAR(run.radar_time(4), 0.4, 1e-6);
    EXPECT_NEAR(run.header().radar.rate_hz, 10.0, 1e-3);
    const std::vector<double> radar_extrinsic{0.2, 0, 0.3, 0, 0, 0, 1};
    EXPECT_EQ(run.header().radar.extrinsic.Numbers(), radar_extrinsic);
    std::vector<RadarFrame> frames;
    for (size_t i = 0; i < run.num_radar_frames(); ++i) frames.push_back(run.ReadRadar(i));
    ASSERT_EQ(frames[1].points.size(), 3u);
    EXPECT_FLOAT_EQ(frames[1].points[0].x, 2.0f);
    EXPECT_FLOAT_EQ(frames[1].points[0].y, 0.5f);
    EXPECT_FLOAT_EQ(frames[1].points[0].velocity, -0.25f);
    EXPECT_FLOAT_EQ(frames[1].points[0].snr_db, 13.5f);
    radar.push_back(frames);

    ASSERT_EQ(run.num_lidar_scans(), 3u);
    const LidarScan scan = run.ReadLidar(2);
    ASSERT_EQ(scan.points.size(), 2u);
    EXPECT_FLOAT_EQ(scan.points[0].intensity, 1.0f);  // 255 of Velodyne's 0..255
    EXPECT_FLOAT_EQ(scan.points[1].intensity, 0.2f);
    EXPECT_EQ(scan.points[1].ring, 15);
    EXPECT_NEAR(run.header().lidar.extrinsic.translation().z(), 0.5, 1e-12);

    ASSERT_EQ(run.odom_poses().size(), 10u);
    EXPECT_NEAR(run.odom_poses()[9].x, 0.45, 1e-12);
    EXPECT_NEAR(run.odom_poses()[9].t, 0.45, 1e-6);
    EXPECT_TRUE(run.truth_poses().empty());
    ASSERT_EQ(run.imu_samples().size(), 4u);
    // The IMU is turned 90 degrees about z: its x acceleration is the body's y.
    EXPECT_NEAR(run.imu_samples()[0].ay, 1.0, 1e-9);
    EXPECT_NEAR(run.imu_samples()[0].ax, 0.0, 1e-9);
    EXPECT_NEAR(run.imu_samples()[0].wz, 0.1, 1e-12);
  }
  EXPECT_EQ(radar[0], radar[1]);
  EXPECT_EQ(radar[0], radar[2]);
}

TEST_F(Ros1BagImport, IntensityIsNotTakenForSnrUnlessSaid) {
  Import("sensors_lz4", "no_snr");
  const RecordingReader run = RecordingReader::Open(Out("no_snr"));
  for (const FieldSpec& f : run.header().radar.fields) EXPECT_NE(f.name, "snr_db");
}

TEST_F(Ros1BagImport, ZeroHeaderStampsTakeTheRecordTime) {
  const RosImportResult result = Import("zero_stamps", "zero");
  EXPECT_EQ(result.chosen.radar, "/ti_mmwave/radar_scan_pcl");
  EXPECT_TRUE(result.chosen.lidar.empty());
  EXPECT_EQ(result.record_time_frames, 40u);
  EXPECT_EQ(result.body_frame, "ti_mmwave_0");  // no tf, no odometry: the radar is the body
  const RecordingReader run = RecordingReader::Open(Out("zero"));
  ASSERT_EQ(run.num_radar_frames(), 40u);
  EXPECT_NEAR(run.radar_time(39), 3.9, 1e-6);
  EXPECT_TRUE(run.odom_poses().empty());
}

TEST_F(Ros1BagImport, AnImuInBaseLinkMakesItTheBodyWithoutTfOrOdometry) {
  // The radar's clouds name no frame and the IMU's is base_link: with neither tf nor odometry,
  // base_link (the --help default) is the body, and both sensors sit at its origin.
  const RosImportResult result = Import("imu_base_link", "imu_base_link");
  EXPECT_EQ(result.body_frame, "base_link");
  const RecordingReader run = RecordingReader::Open(Out("imu_base_link"));
  ASSERT_EQ(run.num_radar_frames(), 5u);
  EXPECT_EQ(run.header().radar.extrinsic.Numbers(), (std::vector<double>{0, 0, 0, 0, 0, 0, 1}));
  ASSERT_EQ(run.imu_samples().size(), 10u);
  EXPECT_DOUBLE_EQ(run.imu_samples()[3].wz, 0.2);  // not rotated: the IMU is the body
}

TEST_F(Ros1BagImport, TopicsThatAreMissingOrOfOtherTypesAreNamed) {
  RosImportOptions options;
  options.topics.radar = "/nope";
  try {
    Import("sensors_none", "missing", options);
    FAIL() << "a missing topic imported";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no topic '/nope'"), std::string::npos) << what;
    EXPECT_NE(what.find("/velodyne_points [sensor_msgs/PointCloud2]"), std::string::npos) << what;
  }
  options.topics.radar = "/chatter";
  try {
    Import("sensors_none", "wrong_type", options);
    FAIL() << "a String topic imported as radar";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("std_msgs/String"), std::string::npos) << e.what();
  }
}

TEST_F(Ros1BagImport, TruncatedBagIsRefusedWithTheWayOut) {
  try {
    OpenRos1Bag(Bag("truncated"));
    FAIL() << "a truncated bag opened";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(Bag("truncated"), 0), 0u) << what;
    EXPECT_NE(what.find("rosbag reindex"), std::string::npos) << what;
  }
}

TEST_F(Ros1BagImport, UnknownCompressionIsRefusedOrItsChunkDropped) {
  try {
    Import("unknown_compression", "xz2");
    FAIL() << "an unknown compression imported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("xz2"), std::string::npos) << e.what();
  }
  RosImportOptions salvage;
  salvage.salvage = true;
  const RosImportResult result = Import("unknown_compression", "xz2_salvaged", salvage);
  EXPECT_GT(result.dropped_messages, 0u);
  EXPECT_NE(result.first_drop.find("xz2"), std::string::npos) << result.first_drop;
  const RecordingReader run = RecordingReader::Open(Out("xz2_salvaged"));
  EXPECT_LT(run.num_radar_frames() + run.num_lidar_scans() + run.odom_poses().size(),
            5u + 3u + 10u);
}

}  // namespace
}  // namespace millimap
