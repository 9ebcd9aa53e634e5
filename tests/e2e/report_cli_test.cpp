// End to end: `millimap report` on the corridor gathers a run, a stress test, a localisation and
// a second run standing in for a real recording into one page, which Debian's chromium
// (installed by tools/install-deps.sh) opens headless: every figure must load, and a screenshot
// is saved beside the page.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/core/image_io.h"
#include "sim/recording/record_codec.h"
#include "tests/e2e/cli_runner.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {

namespace fs = std::filesystem;
using testing::RunMillimap;
using testing::RunShell;
using testing::TestFolder;

const std::string kCorridor = std::string(MILLIMAP_SOURCE_DIR) + "/scenes/corridor.yaml";

// chromium headless, its log on stderr dropped; `what` is e.g. "--dump-dom".
testing::CliResult Chromium(const std::string& what, const std::string& page) {
  return RunShell("(chromium --headless --no-sandbox --disable-gpu " + what + " file://" +
                  fs::absolute(page).string() + " 2>/dev/null)");
}

// The value of `name="..."` in an HTML tag's text, "" when absent.
std::string Attribute(const std::string& tag, const std::string& name) {
  const size_t at = tag.find(" " + name + "=\"");
  if (at == std::string::npos) return "";
  const size_t begin = at + name.size() + 3;
  return tag.substr(begin, tag.find('"', begin) - begin);
}

TEST(ReportCli, EveryFigureLoadsInAHeadlessBrowser) {
  ASSERT_EQ(RunShell("command -v chromium").exit_code, 0)
      << "chromium is missing: tools/install-deps.sh installs it";
  const std::string dir = TestFolder();
  auto r = RunMillimap("-q simulate --scene " + kCorridor + " --seed 3 --duration 4 --out " +
                       dir + "/run");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunMillimap("-q simulate --scene " + kCorridor + " --seed 4 --duration 3 --no-lidar --out " +
                  dir + "/other");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunMillimap("-q stress --scene " + kCorridor + " --visibility inf,1 --duration 3 --seed 3 " +
                  "--out " + dir + "/stress");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunMillimap("-q scene raster --scene " + kCorridor + " --resolution 0.1 --out " + dir +
                  "/truth.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunMillimap("-q localize --map " + dir + "/truth.yaml --run " + dir + "/run --trials 2 " +
                  "--frames 40 --seed 2 --out " + dir + "/loc");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string page = dir + "/report/index.html";
  r = RunMillimap("-q report --out " + dir + "/report --run " + dir + "/run --stress " + dir +
                  "/stress --localize " + dir + "/loc --real " + dir + "/other " +
                  "--title 'Corridor <1> & 2'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::is_regular_file(page)) << r.output;

  const testing::CliResult dom = Chromium("--dump-dom", page);
  ASSERT_EQ(dom.exit_code, 0) << dom.output;
  EXPECT_NE(dom.output.find("<h1>Corridor &lt;1&gt; &amp; 2</h1>"), std::string::npos)
      << "the title is escaped";
  // Each <img>: its file beside the page, and loaded by the browser (the page's script marks it).
  std::vector<std::string> files;
  for (size_t at = dom.output.find("<img "); at != std::string::npos;
       at = dom.output.find("<img ", at + 1)) {
    const std::string tag = dom.output.substr(at, dom.output.find('>', at) - at);
    const std::string file = Attribute(tag, "src");
    files.push_back(file);
    EXPECT_EQ(Attribute(tag, "data-loaded"), "yes") << file << " did not load";
    EXPECT_TRUE(fs::is_regular_file(dir + "/report/" + file)) << file;
  }
  // Run: truth, lidar, radar; stress curves; localisation CDFs; the other run's radar map and
  // its statistics against the first run's.
  EXPECT_EQ(files.size(), 7u) << dom.output;

  const std::string shot = dir + "/report/screenshot.png";
  const testing::CliResult screenshot =
      Chromium("--window-size=1400,2400 --screenshot=" + fs::absolute(shot).string(), page);
  ASSERT_EQ(screenshot.exit_code, 0) << screenshot.output;
  const cv::Mat picture = ReadImage(shot);
  EXPECT_EQ(picture.cols, 1400);
  EXPECT_EQ(picture.rows, 2400);
}

// The README's main job (tools/main-job.sh, which tools/demo.sh runs after installing and
// building) end to end at its reduced size.
TEST(MainJob, QuickRunEndsWithAReportOfEveryStep) {
  const std::string dir = TestFolder();
  const std::string bin = fs::path(MILLIMAP_BINARY).parent_path().string();
  const testing::CliResult r = RunShell("MILLIMAP_BIN=" + bin + " " + MILLIMAP_SOURCE_DIR +
                                        "/tools/main-job.sh " + dir + "/demo --quick");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Open " + dir + "/demo/report/index.html"), std::string::npos)
      << r.output;
  const std::string html = ReadWholeFile(dir + "/demo/report/index.html");
  // The shipped model's training curve; truth, lidar, radar and its reconstruction, the
  // semantic map, the localisation CDFs, the stress curves.
  size_t images = 0;
  for (size_t at = html.find("<img "); at != std::string::npos; at = html.find("<img ", at + 1)) {
    ++images;
  }
  EXPECT_EQ(images, 8u) << html;
  EXPECT_NE(html.find("_reconstruction_training.png"), std::string::npos) << html;
  EXPECT_NE(html.find("_run_reconstruction.png"), std::string::npos) << html;
  for (const char* section : {"Semantic map", "Localisation on", "Smoke stress test"}) {
    EXPECT_NE(html.find(section), std::string::npos) << section;
  }
}

TEST(ReportCli, NothingToReportOrAMissingInputIsOneLineExitTwo) {
  const std::string dir = TestFolder();
  auto r = RunMillimap("report --out " + dir + "/report");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find("nothing to report"), std::string::npos) << r.output;
  r = RunMillimap("report --out " + dir + "/report --stress " + dir + "/no_such_stress");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no_such_stress/stress.json"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/report/index.html"));
}

}  // namespace
}  // namespace millimap
