#include "mapping/radar_run_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sim/core/error.h"
#include "sim/core/json.h"
#include "sim/recording/recording_writer.h"
#include "tests/support/test_folder.h"

namespace millimap::mapping {
namespace {

// 10 m x 10 m at 0.05 m, all occupied but an L of corridors 1.5 m wide:
// y in [1, 2.5] for x in [1, 9], and x in [7.5, 9] for y in [1, 9]. The bend is at (8.25, 1.75).
RosMap LCorridor() {
  RosMap map;
  map.resolution = 0.05;
  map.image = cv::Mat(200, 200, CV_8UC1, cv::Scalar(kOccupiedPixel));
  for (int row = 0; row < 200; ++row) {
    for (int col = 0; col < 200; ++col) {
      const Eigen::Vector2d c = map.PixelCenter(col, row);
      const bool horizontal = c.x() > 1 && c.x() < 9 && c.y() > 1 && c.y() < 2.5;
      const bool vertical = c.x() > 7.5 && c.x() < 9 && c.y() > 1 && c.y() < 9;
      if (horizontal || vertical) map.image.at<uint8_t>(row, col) = kFreePixel;
    }
  }
  return map;
}

TEST(RadarRunStats, CornerIsAnLBendNotAStraightCorridor) {
  const RosMap map = LCorridor();
  EXPECT_TRUE(IsCornerPosition(map, {8.25, 1.75}));
  EXPECT_FALSE(IsCornerPosition(map, {4.0, 1.75}));  // straight corridor
  EXPECT_FALSE(IsCornerPosition(map, {8.25, 6.0}));  // straight, the other arm
  // Reach along +x from the middle of the straight part: to the end wall at x = 9.
  EXPECT_NEAR(FreeReach(map, {4.0, 1.75}, {1, 0}, 10.0), 5.0, 0.05);
}

// Poses every 5 cm along straight legs between `corners` (x, y), timestamped 0.1 s apart.
std::vector<PoseStamped> Route(const std::vector<Eigen::Vector2d>& corners) {
  std::vector<PoseStamped> poses;
  for (size_t i = 0; i + 1 < corners.size(); ++i) {
    const Eigen::Vector2d d = corners[i + 1] - corners[i];
    const int steps = static_cast<int>(std::lround(d.norm() / 0.05));
    for (int s = 0; s < steps; ++s) {
      const Eigen::Vector2d p = corners[i] + d * (double(s) / steps);
      poses.push_back(PoseStamped{0.1 * poses.size(), p.x(), p.y(), 0.3, 0, 0, 0, 1});
    }
  }
  return poses;
}

size_t NearestIndex(const std::vector<PoseStamped>& poses, const Eigen::Vector2d& xy) {
  size_t best = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    if ((Eigen::Vector2d(poses[i].x, poses[i].y) - xy).norm() <
        (Eigen::Vector2d(poses[best].x, poses[best].y) - xy).norm()) {
      best = i;
    }
  }
  return best;
}

TEST(RadarRunStats, RouteTurningACorridorCornerIsACornerWhereverItTurns) {
  const RosMap map = LCorridor();
  // Along the horizontal arm, cutting the bend on a diagonal from (7.6, 1.75) to (8.25, 2.4),
  // then up the vertical arm: the diagonal lies off the bend's centre.
  const std::vector<PoseStamped> route = Route({{2, 1.75}, {7.6, 1.75}, {8.25, 2.4}, {8.25, 8.5}});
  EXPECT_TRUE(RouteTurnsACorridorCorner(map, route, NearestIndex(route, {7.6, 1.75})));
  EXPECT_TRUE(RouteTurnsACorridorCorner(map, route, NearestIndex(route, {8.25, 2.4})));
  EXPECT_FALSE(RouteTurnsACorridorCorner(map, route, NearestIndex(route, {4.0, 1.75})));
  EXPECT_FALSE(RouteTurnsACorridorCorner(map, route, NearestIndex(route, {8.25, 6.0})));
  // A U-turn in the corridor is no corner.
  const std::vector<PoseStamped> back = Route({{2, 1.75}, {5, 1.75}, {5, 1.8}, {2, 1.8}});
  EXPECT_FALSE(RouteTurnsACorridorCorner(map, back, NearestIndex(back, {5, 1.77})));
  // A right-angle turn in an open room: its arms are not corridors.
  RosMap room = map;
  room.image.setTo(kFreePixel);
  EXPECT_FALSE(RouteTurnsACorridorCorner(room, route, NearestIndex(route, {7.6, 1.75})));
}

TEST(RadarRunStats, Percentile) {
  EXPECT_DOUBLE_EQ(Percentile({3, 1, 2}, 50), 2);
  EXPECT_DOUBLE_EQ(Percentile({0, 0.1, 0.5, 1}, 95), 0.925);  // rank 2.85
  EXPECT_TRUE(std::isnan(Percentile({}, 50)));
}

// `ghosts` points labelled ghosts by the paths, and the last `geometric` by the geometry.
RadarFrame Frame(double t, int points, int ghosts, int geometric) {
  RadarFrame f{t, {}};
  for (int i = 0; i < points; ++i) {
    RadarPoint p;
    p.x = 1.0f + i;
    p.is_ghost = i < ghosts;
    p.is_geometric_ghost = i >= points - geometric;
    f.points.push_back(p);
  }
  return f;
}

TEST(RadarRunStats, FiguresOfASmallRecording) {
  const std::string dir = testing::TestFolder("run");
  {
    RecordingHeader header;
    header.radar.present = header.lidar.present = true;
    RecordingWriter writer(dir, header);
    // Frames 0 and 1 at the bend, 2 and 3 in the straight corridor.
    const int points[4] = {4, 2, 5, 10}, ghosts[4] = {2, 2, 0, 1}, geometric[4] = {4, 1, 1, 0};
    const double x[4] = {8.25, 8.25, 4.0, 4.0};
    for (int i = 0; i < 4; ++i) {
      writer.WriteRadar(Frame(0.1 * i, points[i], ghosts[i], geometric[i]));
      writer.AddTruthPose(PoseStamped{0.1 * i, x[i], 1.75, 0.3, 0, 0, 0, 1});
    }
    LidarScan a{0.0, std::vector<LidarPoint>(100)}, b{0.2, std::vector<LidarPoint>(200)};
    writer.WriteLidar(a);
    writer.WriteLidar(b);
    writer.Finish();
  }
  const RecordingReader run = RecordingReader::Open(dir);
  const RosMap map = LCorridor();
  const RadarRunStats s = ComputeRadarRunStats(run, &map);
  EXPECT_EQ(s.radar_frames, 4u);
  EXPECT_EQ(s.corner_frames, 2u);
  EXPECT_DOUBLE_EQ(s.points_per_frame_median, 4.5);  // of 2, 4, 5, 10
  EXPECT_DOUBLE_EQ(s.ghosts.median, 0.3);            // of 0, 0.1, 0.5, 1
  EXPECT_DOUBLE_EQ(s.ghosts.p95, 0.925);
  EXPECT_DOUBLE_EQ(s.ghosts.corners_p95, 0.975);  // of 0.5, 1: rank 0.95
  EXPECT_DOUBLE_EQ(s.ghosts.max, 1.0);
  EXPECT_DOUBLE_EQ(s.ghosts.over_75pct, 0.25);  // 1 of 4
  // By the geometric label: 1, 0.5, 0.2, 0.
  EXPECT_DOUBLE_EQ(s.geometric_ghosts.median, 0.35);
  EXPECT_DOUBLE_EQ(s.geometric_ghosts.corners_p95, 0.975);  // of 1, 0.5
  EXPECT_DOUBLE_EQ(s.geometric_ghosts.max, 1.0);
  EXPECT_DOUBLE_EQ(s.geometric_ghosts.over_75pct, 0.25);
  EXPECT_DOUBLE_EQ(Json::parse(s.ToJson()).at("geometric_ghost_fraction_median").get<double>(),
                   0.35);
  EXPECT_NEAR(s.lidar_radar_point_ratio, 150.0 / 5.25, 1e-9);
  const RadarRunStats no_truth = ComputeRadarRunStats(run, nullptr);
  EXPECT_TRUE(std::isnan(no_truth.ghosts.corners_p95));
  EXPECT_TRUE(Json::parse(no_truth.ToJson()).at("ghost_fraction_corners_p95").is_null());
  RadarRunStatsOptions bad;
  bad.corner_short_m = 5;
  EXPECT_THROW(ComputeRadarRunStats(run, &map, bad), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace millimap::mapping
