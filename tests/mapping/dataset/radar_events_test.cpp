// CountRadarEventsAgainstLidar on the synthetic box-room run (synthetic_run.h), whose radar points
// are every 8th lidar ray within 6 m: they lie on the lidar's walls.

#include <gtest/gtest.h>

#include <string>

#include "mapping/inverse_model_fit.h"
#include "sim/core/error.h"
#include "synthetic_run.h"
#include "tests/support/test_folder.h"

namespace millimap::mapping {
namespace {

TEST(RadarEvents, ARadarOnTheLidarsWallsHitsItsOccupiedCells) {
  const std::string dir = millimap::testing::TestFolder("radar_events");
  testing::WriteSyntheticRun(dir);
  RecordingMapOptions options;
  options.poses = PoseSource::kTruth;
  const InverseModelCounts counts =
      CountRadarEventsAgainstLidar(RecordingReader::Open(dir), options);
  EXPECT_GT(counts.occupied_cells, 50) << counts.ToString();
  EXPECT_GT(counts.free_cells, 1000) << counts.ToString();
  // Its points all lie on walls, so no free cell holds a hit, and every free cell it saw was
  // crossed at least once.
  EXPECT_EQ(counts.free_hits, 0) << counts.ToString();
  EXPECT_GE(counts.free_passes, counts.free_cells) << counts.ToString();
  // Most events in wall cells are hits; rays along a wall cross some of its cells.
  EXPECT_GT(counts.HitShareOccupied(), 0.5) << counts.ToString();
  EXPECT_GT(counts.occupied_passes, 0) << counts.ToString();
  // A radar that never hits free space fits no model inside OctoMap's clamps: prob_hit -> 1.
  EXPECT_THROW(FitInverseModel(counts, {}), InputError);
}

TEST(RadarEvents, ARunWithoutLidarIsNamed) {
  const std::string dir = millimap::testing::TestFolder("radar_events_no_lidar");
  testing::SyntheticRunOptions no_lidar;
  no_lidar.lidar = false;
  testing::WriteSyntheticRun(dir, no_lidar);
  try {
    CountRadarEventsAgainstLidar(RecordingReader::Open(dir), {});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lidar"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace millimap::mapping
