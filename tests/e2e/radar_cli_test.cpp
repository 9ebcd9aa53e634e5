// End-to-end checks of `millimap radar frame`, `millimap bench radar` and `millimap radar stats`.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sim/recording/recording_writer.h"
#include "tests/e2e/cli_runner.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {

namespace fs = std::filesystem;
using testing::RunMillimap;

std::string Scene() { return std::string(MILLIMAP_SOURCE_DIR) + "/scenes/corridor.yaml"; }

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RadarCli, FrameWritesAPcdWithItsHeader) {
  const std::string out = testing::TestFolder() + "/frame.pcd";
  const auto r =
      RunMillimap("radar frame --scene " + Scene() + " --pose 3,1,0 --seed 2 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string pcd = ReadText(out);
  EXPECT_EQ(pcd.rfind("# .PCD v0.7", 0), 0u);
  EXPECT_NE(
      pcd.find("\nFIELDS x y z velocity snr_db is_ghost bounces element class ghost_geometric\n"),
      std::string::npos);
  EXPECT_NE(pcd.find("\nDATA ascii\n"), std::string::npos);
  // The corridor's walls give points: POINTS > 0, and as many lines after DATA.
  const size_t at = pcd.find("\nPOINTS ");
  ASSERT_NE(at, std::string::npos);
  const int points = std::stoi(pcd.substr(at + 8));
  EXPECT_GT(points, 0);
  const std::string body = pcd.substr(pcd.find("DATA ascii\n") + 11);
  EXPECT_EQ(static_cast<int>(std::count(body.begin(), body.end(), '\n')), points);
  fs::remove(out);
}

TEST(RadarCli, FrameBadPoseIsInputError) {
  const auto r = RunMillimap("radar frame --scene " + Scene() + " --pose 3,1 --out /tmp/x.pcd");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--pose"), std::string::npos) << r.output;
}

TEST(RadarCli, BenchJsonHasTheKeys) {
  const auto r = RunMillimap("bench radar --frames 2 --tiles 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* key : {"\"frames_per_s_one_core\"", "\"tracing_ms\"", "\"synthesis_ms\"",
                          "\"fft_cfar_ms\"", "\"ratio_to_bare_embree\"", "\"bare_embree_ms\""}) {
    EXPECT_NE(r.output.find(key), std::string::npos) << key << "\n" << r.output;
  }
}

TEST(RadarCli, StatsOnATinyRecording) {
  const std::string dir = testing::TestFolder("run");
  {
    RecordingHeader header;
    header.scene = Scene();
    header.radar.present = header.lidar.present = true;
    RecordingWriter writer(dir, header);
    for (int i = 0; i < 3; ++i) {
      RadarFrame frame{0.1 * i, std::vector<RadarPoint>(2 + i)};
      frame.points[0].is_ghost = true;
      writer.WriteRadar(frame);
      writer.WriteLidar(LidarScan{0.1 * i, std::vector<LidarPoint>(30)});
      // Along the west-east corridor (y = 0..2), the last pose at its bend (x = 16..18).
      writer.AddTruthPose(PoseStamped{0.1 * i, i == 2 ? 17.0 : 4.0 + i, 1.0, 0.3, 0, 0, 0, 1});
    }
    writer.Finish();
  }
  const auto r = RunMillimap("radar stats --json --run " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json json = testing::LastJsonObject(r.output);
  EXPECT_EQ(json.value("points_per_frame_median", 0.0), 3.0) << r.output;
  EXPECT_EQ(json.value("lidar_radar_point_ratio", 0.0), 10.0) << r.output;
  EXPECT_TRUE(json.contains("ghost_fraction_corners_p95")) << r.output;
  const auto missing = RunMillimap("radar stats --run " + dir + "_missing");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace millimap
