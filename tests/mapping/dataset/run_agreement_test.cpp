// Whether a run's pair lines up: odometry drift against known offsets, and the lidar map's
// agreement with the truth for a run mapped with true poses and with odometry 0.5 m off.

#include "mapping/dataset/run_agreement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "mapping/dataset/dataset_runs.h"
#include "sim/core/ros_map_io.h"
#include "tests/mapping/dataset/synthetic_run.h"
#include "tests/support/test_folder.h"
#include "tools/fixtures/box_room.h"

namespace millimap::mapping {
namespace {

PoseStamped Planar(double t, double x, double y, double yaw) {
  return PoseStamped{t, x, y, 0, 0, 0, std::sin(yaw / 2), std::cos(yaw / 2)};
}

TEST(RunAgreementTest, DriftIsTheLargestAndLastOffsetFromTheTruth) {
  // Truth along +x at 1 m/s; odometry drifting 0.1 m sideways per s, turned 1 degree per s,
  // back to 0.1 m at the end.
  std::vector<PoseStamped> truth, odom;
  for (int i = 0; i <= 10; ++i) truth.push_back(Planar(i, i, 0, 0));
  for (int i = 0; i <= 8; ++i) odom.push_back(Planar(i + 0.5, i + 0.5, 0.1 * i, i * M_PI / 180));
  odom.push_back(Planar(9.5, 9.5, 0.1, 0));
  const OdometryDrift d = MeasureOdometryDrift(truth, odom);
  ASSERT_TRUE(d.measured);
  EXPECT_NEAR(d.max_position_m, 0.8, 1e-9);
  EXPECT_NEAR(d.end_position_m, 0.1, 1e-9);
  EXPECT_NEAR(d.max_heading_rad, 8 * M_PI / 180, 1e-9);
  EXPECT_NEAR(d.end_heading_rad, 0, 1e-9);
  EXPECT_TRUE(DriftExceeds(d, DriftTolerance{}));
  DriftTolerance loose;
  loose.position_m = 1;
  loose.heading_deg = 10;
  EXPECT_FALSE(DriftExceeds(d, loose));
  // Odometry outside the truth's time span, or none at all, measures nothing.
  EXPECT_FALSE(MeasureOdometryDrift(truth, {Planar(20, 0, 0, 0)}).measured);
  EXPECT_FALSE(DriftExceeds(MeasureOdometryDrift(truth, {}), DriftTolerance{}));
}

TEST(RunAgreementTest, LidarMapAgreesWithTheTruthWithTruePosesNotWithDriftedOnes) {
  namespace fs = std::filesystem;
  const fs::path dir = millimap::testing::TestFolder();
  const testing::SyntheticRunOptions o;  // odometry 0.5 m off in x
  testing::WriteSyntheticRun((dir / "run").string(), o);
  SaveRosMap((dir / "truth.yaml").string(), fixtures::BoxRoomRaster(o.room, 0.1), "png");
  DatasetRunOptions options;
  options.truth = {(dir / "truth.yaml").string()};
  options.poses = PoseSource::kTruth;
  const DatasetRun true_poses =
      BuildDatasetRuns({(dir / "run").string()}, options, nullptr).front();
  options.poses = PoseSource::kOdometry;
  const DatasetRun odometry = BuildDatasetRuns({(dir / "run").string()}, options, nullptr).front();
  ASSERT_TRUE(true_poses.lidar_agreement && odometry.lidar_agreement);
  // The box room's walls are one cell thick faces the scans reach from inside: with the true
  // poses nearly every lidar wall cell is a truth face; shifted 0.5 m (five cells) two of the
  // four walls miss theirs.
  EXPECT_GT(true_poses.lidar_agreement->iou_occupied, 0.8)
      << true_poses.lidar_agreement->ToString();
  EXPECT_LT(odometry.lidar_agreement->iou_occupied, 0.6) << odometry.lidar_agreement->ToString();
  EXPECT_LT(true_poses.lidar_agreement->chamfer_m, 0.1);
  EXPECT_GT(odometry.lidar_agreement->chamfer_m, 0.15);
  // The drift is the odometry's, whatever poses the maps were built with.
  EXPECT_NEAR(odometry.odometry_drift.max_position_m, 0.5, 1e-6);
  EXPECT_NEAR(true_poses.odometry_drift.max_position_m, 0.5, 1e-6);
  EXPECT_TRUE(DriftExceeds(odometry.odometry_drift, DriftTolerance{}));
}

}  // namespace
}  // namespace millimap::mapping
