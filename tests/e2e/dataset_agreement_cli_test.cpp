// End to end: training pairs from a simulated robot run line up with the truth. `simulate` with
// the default (calibrated) odometry, then `dataset` mapped with the odometry and with the true
// poses: the log's lidar-against-truth agreement with odometry is nearly that with the truth
// and no drift warning is given; AMCL's alphas (odometry.profile: amcl) drift past the tolerance
// and are warned about.

#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/e2e/cli_runner.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {

namespace fs = std::filesystem;
using testing::RunMillimap;

// The occupied IoU in the log line "<run>: lidar vs truth (<poses> poses): occupied IoU X ...".
double LoggedIou(const std::string& output) {
  const std::string key = "occupied IoU ";
  const size_t at = output.find(key);
  if (at == std::string::npos) return -1;
  return std::stod(output.substr(at + key.size()));
}

TEST(DatasetAgreementCli, SlowDefaultOdometryPairsLineUpWithTheTruth) {
  const std::string d = millimap::testing::TestFolder() + "/";
  const std::string plan = std::string(MILLIMAP_SOURCE_DIR) + "/scenes/three_rooms.yaml";
  auto r =
      RunMillimap("-q simulate --seed 5 --duration 20 --scene " + plan + " --out " + d + "run");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string dataset = "dataset --augment 0 --runs " + d + "run --out " + d;
  r = RunMillimap(dataset + "odom");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double odom_iou = LoggedIou(r.output);
  EXPECT_EQ(r.output.find("drifted"), std::string::npos) << r.output;
  r = RunMillimap(dataset + "truth --poses truth");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double truth_iou = LoggedIou(r.output);
  std::printf("lidar vs truth: occupied IoU %.3f with odometry, %.3f with true poses\n", odom_iou,
              truth_iou);
  EXPECT_GT(truth_iou, 0.5);
  EXPECT_GE(odom_iou, 0.9 * truth_iou);

  {
    std::ofstream amcl(d + "amcl.yaml");
    amcl << "odometry:\n  profile: amcl\n";
  }
  r = RunMillimap("-q simulate --seed 5 --duration 20 --scene " + plan + " --trajectory " + d +
                  "amcl.yaml --out " + d + "amcl_run");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunMillimap("dataset --augment 0 --runs " + d + "amcl_run --out " + d + "amcl_ds");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("drifted"), std::string::npos) << r.output;
  EXPECT_LT(LoggedIou(r.output), odom_iou) << r.output;
  fs::remove_all(d);
}

}  // namespace
}  // namespace millimap
