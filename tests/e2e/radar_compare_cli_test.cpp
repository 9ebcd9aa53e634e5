// End-to-end: `millimap radar compare` tells apart two simulated runs whose CFAR thresholds
// differ, and finds a run the same as itself.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/core/image_io.h"
#include "tests/e2e/cli_runner.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {

namespace fs = std::filesystem;
using testing::RunMillimap;

// The bundled radar YAML with the range CFAR's threshold set to `threshold_ti` (Q9 log2).
std::string RadarWithThreshold(const std::string& dir, int threshold_ti) {
  std::ifstream in(std::string(MILLIMAP_SOURCE_DIR) + "/configs/radar/awr1443.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string bundled = "threshold_ti: 768";
  const size_t at = yaml.find(bundled);
  EXPECT_NE(at, std::string::npos) << "the bundled radar YAML has no '" << bundled << "'";
  if (at != std::string::npos) {
    yaml.replace(at, bundled.size(), "threshold_ti: " + std::to_string(threshold_ti));
  }
  const std::string path = dir + "/radar_" + std::to_string(threshold_ti) + ".yaml";
  std::ofstream(path) << yaml;
  return path;
}

std::string Simulate(const std::string& radar, const std::string& out) {
  return std::string("-q simulate --scene ") + MILLIMAP_SOURCE_DIR +
         "/scenes/corridor.yaml --seed 2 --duration 3 --no-lidar --radar " + radar + " --out " +
         out;
}

TEST(RadarCompareCli, DifferentCfarThresholdsDifferAndARunMatchesItself) {
  const std::string dir = testing::TestFolder("cfar");
  fs::create_directories(dir);
  const std::string low = dir + "/low", high = dir + "/high";
  auto r = RunMillimap(Simulate(RadarWithThreshold(dir, 768), low));  // 9 dB
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunMillimap(Simulate(RadarWithThreshold(dir, 1536), high));  // 18 dB
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const std::string plot = dir + "/compare.png";
  r = RunMillimap("radar compare --sim " + low + " --real " + high + " --json --plot " + plot);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json c = testing::LastJsonObject(r.output);
  ASSERT_FALSE(c.is_null()) << r.output;
  const Json& q = c["quantities"];
  std::cout << "[radar compare] CFAR 9 dB vs 18 dB: " << q.dump() << "\n";
  // A higher threshold keeps fewer, stronger detections.
  EXPECT_GT(q["points_per_frame"]["ks_distance"].get<double>(), 0.5);
  EXPECT_GT(q["points_per_frame"]["sim_median"].get<double>(),
            q["points_per_frame"]["real_median"].get<double>());
  EXPECT_GT(q["snr_db"]["ks_distance"].get<double>(), 0.2);
  EXPECT_LT(q["snr_db"]["sim_median"].get<double>(), q["snr_db"]["real_median"].get<double>());
  const cv::Mat figure = ReadImage(plot);
  EXPECT_GT(figure.cols, 400);

  r = RunMillimap("radar compare --sim " + low + " --real " + low + " --json --max-range 5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json same = testing::LastJsonObject(r.output)["quantities"];
  for (const char* name : {"points_per_frame", "range_m", "abs_azimuth_deg", "snr_db",
                           "radial_velocity_mps"}) {
    EXPECT_EQ(same[name]["ks_distance"].get<double>(), 0.0) << name;
  }
  r = RunMillimap("radar compare --sim " + low + " --real " + dir + "/missing");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace millimap
