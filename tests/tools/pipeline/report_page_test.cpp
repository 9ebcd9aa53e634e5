// The report page (tools/pipeline/report_page.h) from a stress test's output folder made by
// hand: its table with numbers rounded for people, its figure copied, its provenance; the
// shipped model's training curve; and a failed report leaves the previous page whole.

#include "tools/pipeline/report_page.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/core/atomic_file.h"
#include "sim/core/image_io.h"
#include "tests/support/input_error.h"
#include "tests/support/test_folder.h"

namespace millimap::pipeline {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The three files of `millimap stress`, small.
std::string StressFolder(const std::string& dir) {
  fs::create_directories(dir);
  WriteFileAtomic(dir + "/stress.csv",
                  "visibility_m,sensor,fscore_0.1\ninf,lidar,0.87654321\n0.5,radar,0.25\n");
  WriteFileAtomic(dir + "/stress.json",
                  R"({"scene": "corridor.yaml", "duration_s": 4, "mode": "robot", )"
                  R"("poses": "truth", "radar_map": "radar", "provenance": )"
                  R"({"seeds": [3], "millimap_version": "9.9", "git_hash": "abc", )"
                  R"("config_hash": "fnv1a64:00ff"}})");
  WriteImage(dir + "/stress.png", cv::Mat(20, 30, CV_8UC3, cv::Scalar(10, 200, 30)));
  return dir;
}

TEST(WriteReport, GathersAStressTestsTableFigureAndProvenance) {
  const std::string dir = testing::TestFolder();
  ReportOptions o;
  o.out = dir + "/report";
  o.title = "Nightly <smoke>";
  o.stress = {StressFolder(dir + "/stress")};
  WriteReport(o);
  const std::string html = ReadText(o.out + "/index.html");
  EXPECT_NE(html.find("<title>Nightly &lt;smoke&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("millimap stress --scene corridor.yaml --duration 4 --mode robot "
                      "--poses truth"),
            std::string::npos);
  EXPECT_NE(html.find("<td>inf</td><td>lidar</td><td>0.877</td>"), std::string::npos)
      << "more than 3 decimals rounded to 3";
  EXPECT_NE(html.find("<td>0.5</td><td>radar</td><td>0.25</td>"), std::string::npos);
  EXPECT_NE(html.find("seeds 3; millimap 9.9 (git abc), settings fnv1a64:00ff"), std::string::npos);
  EXPECT_NE(html.find("the raw radar grid"), std::string::npos);
  // The figure is copied beside the page, and the page names it relative to itself.
  EXPECT_NE(html.find("figures/01_stress_stress.png"), std::string::npos);
  EXPECT_EQ(ReadImage(o.out + "/figures/01_stress_stress.png").size(), cv::Size(30, 20));
}

TEST(WriteReport, AModelBringsItsTrainingCurve) {
  const std::string dir = testing::TestFolder();
  ReportOptions o;
  o.out = dir + "/report";
  o.stress = {StressFolder(dir + "/stress")};
  o.model = std::string(MILLIMAP_SOURCE_DIR) + "/models/pretrained/reconstruction";
  o.reconstruct = [](const std::string&, const std::string&, mapping::PoseSource,
                     const std::string&) -> RosMap {
    ADD_FAILURE() << "no run to reconstruct";
    return {};
  };
  WriteReport(o);
  const std::string html = ReadText(o.out + "/index.html");
  EXPECT_NE(html.find("Reconstruction model " + o.model), std::string::npos);
  EXPECT_NE(html.find("training pairs"), std::string::npos);
  // The curve comes first, drawn from the sidecar's epochs.
  ASSERT_NE(html.find("figures/01_reconstruction_training.png"), std::string::npos);
  EXPECT_GT(ReadImage(o.out + "/figures/01_reconstruction_training.png").cols, 0);
}

TEST(WriteReport, AFailedReportLeavesThePreviousPageWhole) {
  const std::string dir = testing::TestFolder();
  ReportOptions o;
  o.out = dir + "/report";
  o.stress = {StressFolder(dir + "/stress")};
  WriteReport(o);
  const std::string before = ReadText(o.out + "/index.html");
  o.stress.push_back(dir + "/not_a_stress_folder");
  EXPECT_NE(testing::InputErrorOf([&] { WriteReport(o); }), "");
  EXPECT_EQ(ReadText(o.out + "/index.html"), before);
}

TEST(WriteReport, NothingToReportOrAModelWithoutAReconstructorIsAnInputError) {
  ReportOptions o;
  o.out = testing::TestFolder();
  EXPECT_NE(testing::InputErrorOf([&] { WriteReport(o); }).find("nothing to report"),
            std::string::npos);
  o.runs = {"run"};
  o.model = "models/pretrained/reconstruction";
  EXPECT_NE(testing::InputErrorOf([&] { WriteReport(o); }).find("reconstructor"),
            std::string::npos);
}

}  // namespace
}  // namespace millimap::pipeline
