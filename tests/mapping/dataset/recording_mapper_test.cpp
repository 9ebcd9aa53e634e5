// MapRecording on synthetic Recordings of a box room (synthetic_run.h): maps against the room's
// raster, pose sources, extrinsics, interpolation, and errors naming the run.

#include "mapping/recording_mapper.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "mapping/metrics.h"
#include "sim/core/error.h"
#include "synthetic_run.h"
#include "tests/support/test_folder.h"
#include "tools/fixtures/box_room.h"

namespace millimap::mapping {
namespace {

std::string TempDir(const std::string& name) { return millimap::testing::TestFolder(name); }

TEST(RecordingMapper, LidarRunWithTruePosesMatchesTheRoom) {
  const std::string dir = TempDir("lidar_truth");
  testing::WriteSyntheticRun(dir);
  RecordingMapOptions options;
  options.sensor = MapSensor::kLidar;
  options.poses = PoseSource::kTruth;
  const RecordingMap map = MapRecording(RecordingReader::Open(dir), options);
  EXPECT_EQ(map.frames_inserted, 40u);
  EXPECT_EQ(map.frames_skipped, 0u);
  // Every cell seen lies within the room's raster (walls at cells -50 and 49).
  const CellBox box = map.grid.ObservedBox();
  EXPECT_GE(box.min_x, -50);
  EXPECT_LE(box.max_x, 49);
  EXPECT_GE(box.min_y, -50);
  EXPECT_LE(box.max_y, 49);
  const MapMetrics m = CompareMaps(
      map.grid.ToRosMap(), fixtures::BoxRoomRaster(testing::SyntheticRunOptions().room, 0.1));
  EXPECT_GE(m.iou_occupied, 0.9) << m.ToString();
  EXPECT_GE(m.miou, 0.9) << m.ToString();
}

TEST(RecordingMapper, RadarRunKeepsTheSensingRadius) {
  const std::string dir = TempDir("radar_truth");
  testing::WriteSyntheticRun(dir);
  RecordingMapOptions options;
  options.sensor = MapSensor::kRadar;
  options.poses = PoseSource::kTruth;
  options.radar_sensing_radius = 3.0;  // the loop is 1.5 m inside the walls: near walls stay
  const RecordingMap map = MapRecording(RecordingReader::Open(dir), options);
  ASSERT_EQ(map.trajectory.size(), 40u);
  // Every occupied cell lies within 3 m (+ a cell diagonal) of some sensor position.
  const RosMap ros = map.grid.ToRosMap();
  int occupied = 0;
  for (int row = 0; row < ros.height(); ++row) {
    for (int col = 0; col < ros.width(); ++col) {
      if (ros.Cell(col, row) != CellState::kOccupied) continue;
      ++occupied;
      double nearest = 1e9;
      for (const Eigen::Vector2d& p : map.trajectory) {
        nearest = std::min(nearest, (ros.PixelCenter(col, row) - p).norm());
      }
      EXPECT_LE(nearest, 3.0 + 0.15);
    }
  }
  EXPECT_GT(occupied, 50);
}

// Each stream's grid takes its own inverse sensor model; a bad one is named by its key.
TEST(RecordingMapper, EachSensorMapsWithItsOwnInverseModel) {
  const std::string dir = TempDir("models");
  testing::WriteSyntheticRun(dir);
  RecordingMapOptions options;
  options.poses = PoseSource::kTruth;
  options.sensor = MapSensor::kRadar;
  const RecordingMap radar = MapRecording(RecordingReader::Open(dir), options);
  EXPECT_EQ(radar.grid.options().model.prob_hit, RadarOccupancyModel().prob_hit);
  EXPECT_EQ(radar.grid.options().model.prob_miss, RadarOccupancyModel().prob_miss);
  options.sensor = MapSensor::kLidar;
  const RecordingMap lidar = MapRecording(RecordingReader::Open(dir), options);
  EXPECT_EQ(lidar.grid.options().model.prob_hit, OccupancyModel().prob_hit);
  EXPECT_EQ(lidar.grid.options().model.prob_miss, OccupancyModel().prob_miss);

  std::string error;
  options.radar_model.prob_miss = 0.6;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("radar_model.prob_miss"), std::string::npos) << error;
  options.radar_model = RadarOccupancyModel();
  options.lidar_model.prob_hit = 0.4;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("lidar_model.prob_hit"), std::string::npos) << error;
}

TEST(RecordingMapper, TrajectoryAppliesExtrinsicAndInterpolatesPoses) {
  const std::string dir = TempDir("trajectory");
  const testing::SyntheticRunOptions o;
  testing::WriteSyntheticRun(dir, o);
  RecordingMapOptions options;
  options.sensor = MapSensor::kRadar;
  options.poses = PoseSource::kTruth;
  const RecordingMap truth = MapRecording(RecordingReader::Open(dir), options);
  options.poses = PoseSource::kOdometry;
  const RecordingMap odom = MapRecording(RecordingReader::Open(dir), options);
  // Frame 0 lies half-way between poses 0 and 2 of the loop's first side (heading +x, 0.34 m
  // apart): body at the loop's pose 1, radar 0.2 m ahead of it.
  const Eigen::Isometry3d body = fixtures::BoxRoomLoop(o.room, o.poses, 1.5)[1];
  const Eigen::Vector2d expected = body.translation().head<2>() + Eigen::Vector2d(0.2, 0.0);
  ASSERT_FALSE(truth.trajectory.empty());
  EXPECT_NEAR(truth.trajectory[0].x(), expected.x(), 1e-9);
  EXPECT_NEAR(truth.trajectory[0].y(), expected.y(), 1e-9);
  // The odometry is the truth shifted by odom_dx in x.
  ASSERT_EQ(odom.trajectory.size(), truth.trajectory.size());
  for (size_t i = 0; i < odom.trajectory.size(); ++i) {
    EXPECT_NEAR(odom.trajectory[i].x() - truth.trajectory[i].x(), o.odom_dx, 1e-9);
    EXPECT_NEAR(odom.trajectory[i].y(), truth.trajectory[i].y(), 1e-9);
  }
}

TEST(RecordingMapper, InterpolatePoseIsLinearAndSlerps) {
  PoseStamped a, b;
  a.t = 1.0;
  b.t = 3.0;
  b.x = 2.0;
  b.qz = std::sin(M_PI / 4);  // yaw 90 degrees
  b.qw = std::cos(M_PI / 4);
  Eigen::Isometry3d pose;
  ASSERT_TRUE(InterpolatePose({a, b}, 1.5, 0.0, &pose));
  EXPECT_NEAR(pose.translation().x(), 0.5, 1e-12);
  const Eigen::Vector3d heading = pose.linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::atan2(heading.y(), heading.x()), M_PI / 8, 1e-12);  // a quarter of 90 deg
  EXPECT_TRUE(InterpolatePose({a, b}, 3.04, 0.05, &pose));
  EXPECT_FALSE(InterpolatePose({a, b}, 3.06, 0.05, &pose));
  EXPECT_FALSE(InterpolatePose({}, 1.0, 0.05, &pose));
}

TEST(RecordingMapper, RunWithoutFramesNamesTheRun) {
  const std::string dir = TempDir("no_frames");
  testing::SyntheticRunOptions o;
  o.lidar = false;
  o.radar = false;
  testing::WriteSyntheticRun(dir, o);
  RecordingMapOptions options;
  try {
    MapRecording(RecordingReader::Open(dir), options);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no lidar frames"), std::string::npos) << e.what();
  }
}

TEST(RecordingMapper, ParsesSensorAndPoseNames) {
  EXPECT_EQ(ParseMapSensor("radar", "--sensor"), MapSensor::kRadar);
  EXPECT_EQ(ParsePoseSource("truth", "--poses"), PoseSource::kTruth);
  EXPECT_THROW(ParseMapSensor("sonar", "--sensor"), InputError);
  EXPECT_THROW(ParsePoseSource("gps", "--poses"), InputError);
}

}  // namespace
}  // namespace millimap::mapping
