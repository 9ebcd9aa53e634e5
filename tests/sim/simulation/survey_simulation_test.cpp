// Survey mode of RunSimulation: labelled profiles in front of the surveyed surfaces, the same
// bytes on 1 and 2 threads, --duration keeps whole dwells, and a Recording the reader reads.

#include "sim/simulation/survey_simulation.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "models/features/soi.h"
#include "sim/core/error.h"
#include "sim/radar/synthesis/survey_profiles.h"
#include "sim/recording/range_profile_unit.h"
#include "sim/recording/recording_reader.h"
#include "tests/sim/trajectory/survey_scenes.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {

namespace fs = std::filesystem;
using testing_util::SurveyScene;

// Every file of a directory tree, by relative path.
std::map<std::string, std::string> Files(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    files[fs::relative(entry.path(), dir).string()] = bytes.str();
  }
  return files;
}

// The box room (a closed door in its south wall): one wall stop and one door stop, 1 s dwells
// (11 profiles each at 10 Hz), a coarse 3-degree beam grid to keep the test fast.
SimulationOptions Options(int threads) {
  SimulationOptions o;
  o.scene_path = "box_room";
  o.trajectory.mode = "survey";
  o.trajectory.survey.dwell_s = 1.0;
  o.trajectory.survey_targets.max_per_class = 1;
  o.range_profiles.tracer.beam.spacing_deg = 3.0;
  o.with_lidar = false;
  o.threads = threads;
  o.seed = 11;
  return o;
}

class SurveySimulationTest : public ::testing::Test {
 protected:
  SurveySimulationTest() : room_(testing_util::MakeSurveyScene(testing_util::BoxRoomPlan())) {}
  SimulationSummary Run(const SimulationOptions& options, const std::string& dir) {
    return RunSimulation(room_.mesh, *room_.scene, testing::TestLibrary(), options, dir);
  }
  SurveyScene room_;
};

TEST_F(SurveySimulationTest, ProfilesAreLabelledWithTheSurfaceInFrontAtTheStandoff) {
  const std::string dir = testing::TestFolder() + "/run";
  const SimulationSummary summary = Run(Options(2), dir);
  SCOPED_TRACE(summary.ToString());
  EXPECT_EQ(summary.survey_stops, 2u);
  EXPECT_EQ(summary.range_profiles, 22u);
  EXPECT_EQ(summary.profiles_per_class[0], 11u);  // wall
  EXPECT_EQ(summary.profiles_per_class[1], 11u);  // door
  EXPECT_EQ(summary.radar_frames + summary.lidar_scans, 0u);

  const RecordingReader run = RecordingReader::Open(dir);
  const RecordingHeader& header = run.header();
  EXPECT_TRUE(header.complete);
  EXPECT_EQ(header.mode, "survey");
  EXPECT_FALSE(header.radar.present);
  EXPECT_FALSE(header.lidar.present);
  ASSERT_TRUE(header.profiles.present);
  EXPECT_EQ(header.profiles.unit, kRangeProfileUnit);
  EXPECT_DOUBLE_EQ(header.profiles.bin_size_m, RadarConfig{}.RangeBinSize());
  EXPECT_EQ(header.profiles.extrinsic, Options(1).radar_extrinsic);
  ASSERT_EQ(run.num_profiles(), 22u);
  ASSERT_FALSE(run.truth_poses().empty());
  EXPECT_EQ(run.truth_poses().size(), run.odom_poses().size());

  const SimulationOptions o = Options(1);
  const SurveyOptions& survey = o.trajectory.survey;
  for (size_t i = 0; i < run.num_profiles(); ++i) {
    const RangeProfile profile = run.ReadProfile(i);
    SCOPED_TRACE(i);
    ASSERT_EQ(profile.bins.size(), 256u);
    // The body pose at the profile (fixed during the dwell; poses every 20 ms): nearest one.
    const PoseStamped body = *std::min_element(
        run.truth_poses().begin(), run.truth_poses().end(), [&](const auto& a, const auto& b) {
          return std::abs(a.t - profile.time) < std::abs(b.t - profile.time);
        });
    // Straight ahead of the radar lies a surface of the profile's class, facing it: the body
    // stops standoff_m from the surface, jittered (4 sigma) and turned by up to 4 sigma of
    // angle jitter, so the ray along the boresight runs (0.5 +- 0.12) / cos(0.2) - 0.1 m
    // (the radar sits 0.1 m ahead of the body centre).
    const Eigen::Isometry3d sensor = ToIsometry(SensorPose(body, o.radar_extrinsic));
    Ray ray;
    ray.origin = sensor.translation().cast<float>();
    ray.direction = (sensor.linear() * Eigen::Vector3d::UnitX()).cast<float>();
    const RayHit hit = room_.scene->Intersect(ray);
    ASSERT_TRUE(hit.hit);
    EXPECT_EQ(hit.semantic_class, profile.label);
    const double along_normal = hit.distance * std::abs(hit.normal.dot(ray.direction)) + 0.1;
    EXPECT_NEAR(along_normal, survey.standoff_m, 4 * survey.standoff_jitter_m + 0.01);
    EXPECT_GT(-hit.normal.dot(ray.direction), std::cos(4 * survey.angle_jitter_rad));
    // The profile's SOI starts at the surface's echo: the radar is about 0.4 m from the face,
    // 0.4 / 0.0409 m = 9.8 bins; the Hann main lobe rises over the two bins before the peak.
    const int soi = SoiStart(profile.bins);
    EXPECT_GE(soi, 5);
    EXPECT_LE(soi, 12);
  }
}

TEST_F(SurveySimulationTest, SameBytesOnOneAndTwoThreadsAndDurationKeepsWholeDwells) {
  const std::string root = testing::TestFolder();
  const std::string a = root + "/t1", b = root + "/t2", cut = root + "/cut";
  Run(Options(1), a);
  Run(Options(2), b);
  const auto files_a = Files(a);
  EXPECT_EQ(files_a, Files(b));
  EXPECT_GT(files_a.count("profiles/000021.bin"), 0u);

  // Cut just after the first stop's last profile: only its 11 profiles, the same bytes.
  const RecordingReader full = RecordingReader::Open(a);
  SimulationOptions o = Options(2);
  o.duration_s = full.profile_time(10) + 0.05 - full.truth_poses().front().t;
  const SimulationSummary summary = Run(o, cut);
  EXPECT_EQ(summary.survey_stops, 1u);
  const RecordingReader part = RecordingReader::Open(cut);
  ASSERT_EQ(part.num_profiles(), 11u);
  for (size_t i = 0; i < part.num_profiles(); ++i) {
    EXPECT_EQ(part.ReadProfile(i), full.ReadProfile(i));
  }
  EXPECT_LE(part.truth_poses().back().t, o.duration_s + 1e-9);
}

TEST_F(SurveySimulationTest, SmokeAndNoRadarAreInputErrorsNamingTheFlag) {
  auto message = [this](const SimulationOptions& o) {
    try {
      Run(o, testing::TestFolder() + "/run");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SimulationOptions smoky = Options(1);
  smoky.smoke.kind = SmokeOptions::Kind::kUniform;
  smoky.smoke.uniform.visibility_m = 5;
  EXPECT_NE(message(smoky).find("--smoke"), std::string::npos) << message(smoky);
  SimulationOptions deaf = Options(1);
  deaf.with_radar = false;
  deaf.with_lidar = true;
  EXPECT_NE(message(deaf).find("--no-radar"), std::string::npos) << message(deaf);
}

}  // namespace
}  // namespace millimap
