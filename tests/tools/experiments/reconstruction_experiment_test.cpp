// The reconstruction experiment's plan, rows and tables (tools/experiments/
// reconstruction_experiment.h, experiment_scoring.h): the paper's rows each change what they
// name and nothing else, and the tables carry every score.

#include "tools/experiments/reconstruction_experiment.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "sim/core/error.h"
#include "sim/core/ros_map.h"
#include "tests/support/test_folder.h"
#include "tools/experiments/experiment_scoring.h"

namespace millimap::experiments {
namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const ExperimentRow& RowNamed(const std::vector<ExperimentRow>& rows, const std::string& name) {
  for (const ExperimentRow& r : rows) {
    if (r.name == name) return r;
  }
  throw std::runtime_error("no row " + name);
}

TEST(ExperimentRows, HoldThePapersRowsEachChangingOnlyWhatItNames) {
  const models::TrainOptions base;
  const std::vector<ExperimentRow> rows = ExperimentRows(base);
  std::set<std::string> names;
  for (const ExperimentRow& r : rows) names.insert(r.name);
  EXPECT_EQ(names.size(), rows.size()) << "names are unique";
  EXPECT_FALSE(RowNamed(rows, "raw radar grid").network);
  EXPECT_FALSE(RowNamed(rows, "line fitting").network);
  // pix2pix (Isola et al. 2017): a U-Net, one PatchGAN, L1 x 100 and no other term.
  const models::TrainOptions& pix2pix = RowNamed(rows, "pix2pix").options;
  EXPECT_EQ(pix2pix.generator.kind, models::GeneratorKind::kUNet);
  EXPECT_EQ(pix2pix.discriminator.scales, 1);
  EXPECT_EQ(pix2pix.loss.l1, 100);
  EXPECT_EQ(pix2pix.loss.prior, 0);
  EXPECT_EQ(pix2pix.loss.perceptual, 0);
  EXPECT_EQ(pix2pix.loss.feature_matching, 0);
  const models::TrainOptions& ours = RowNamed(rows, "ours").options;
  EXPECT_EQ(ours.loss.prior, base.loss.prior);
  EXPECT_EQ(ours.discriminator.scales, base.discriminator.scales);
  EXPECT_EQ(RowNamed(rows, "cGAN without prior").options.loss.prior, 0);
  EXPECT_EQ(RowNamed(rows, "cGAN without prior").options.loss.perceptual, base.loss.perceptual);
  EXPECT_EQ(RowNamed(rows, "ours without feature matching").options.loss.feature_matching, 0);
  EXPECT_EQ(RowNamed(rows, "ours without perceptual loss").options.loss.perceptual, 0);
  EXPECT_EQ(RowNamed(rows, "ours with edge prior").options.loss.prior_kernels,
            models::PriorKernels::kEdge);
  EXPECT_EQ(RowNamed(rows, "ours, K = 1").options.discriminator.scales, 1);
  EXPECT_EQ(RowNamed(rows, "ours, K = 3").options.discriminator.scales, 3);
  EXPECT_EQ(RowNamed(rows, "ours, trained on the truth").options.target,
            models::TrainTarget::kTruth);
  EXPECT_EQ(RowNamed(rows, "ours, K = 3").options.target, base.target);
}

TEST(ExperimentPlan, TheQuickPlanIsValidAndBadPlansSayWhy) {
  std::string error;
  const ExperimentPlan quick = QuickPlan("work", "out");
  EXPECT_TRUE(quick.IsValid(&error)) << error;
  EXPECT_FALSE(quick.real_plans);
  EXPECT_GT(quick.max_steps, 0);
  ExperimentPlan bad = quick;
  bad.office_floors = 1;
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_NE(error.find("office floors"), std::string::npos) << error;
  bad = quick;
  bad.minutes = 0;
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_NE(error.find("--minutes"), std::string::npos) << error;
  bad = quick;
  bad.out.clear();
  EXPECT_FALSE(bad.IsValid(&error));
}

TEST(Slug, KeepsLettersAndDigitsOnly) { EXPECT_EQ(Slug("ours, K = 3"), "ours__K___3"); }

TEST(WithinRadarReach, KeepsTheReferenceWithinTheRadiusOfTheRouteOnly) {
  const uint8_t occupied = static_cast<uint8_t>(CellState::kOccupied);
  const uint8_t unknown = static_cast<uint8_t>(CellState::kUnknown);
  cv::Mat reference(20, 40, CV_8UC1, cv::Scalar(occupied));
  cv::Mat trajectory(20, 40, CV_8UC1, cv::Scalar(0));
  trajectory.at<uint8_t>(10, 5) = 255;  // the route: one cell
  const cv::Mat within = WithinRadarReach(reference, trajectory, 6.0);
  EXPECT_EQ(within.at<uint8_t>(10, 11), occupied);  // 6 cells off
  EXPECT_EQ(within.at<uint8_t>(14, 9), occupied);   // sqrt(32) = 5.7 cells off
  EXPECT_EQ(within.at<uint8_t>(10, 12), unknown);   // 7 cells off
  EXPECT_EQ(within.at<uint8_t>(15, 9), unknown);    // sqrt(41) = 6.4 cells off
  EXPECT_EQ(within.at<uint8_t>(0, 39), unknown);
  EXPECT_THROW(WithinRadarReach(reference, trajectory(cv::Rect(0, 0, 10, 10)), 6.0), InputError);
}

TEST(WriteExperimentTables, WritesEveryScoreOfEveryRowAndSet) {
  ExperimentPlan plan = QuickPlan("work", testing::TestFolder());
  const std::vector<TestSet> tests{{"cross-floor", {}, {}}, {"cross-building", {}, {}}};
  RowScores raw{"raw radar grid", {}};
  Score lidar{0.25, 0.3124, 2.5, 0.125, 7};
  Score truth{0.5, 0.6251, 1.25, std::numeric_limits<double>::infinity(), 9};
  raw.sets = {{lidar, truth}, {truth, lidar}};
  WriteExperimentTables(plan, {raw}, tests);
  const std::string csv = ReadText(plan.out + "/reconstruction.csv");
  EXPECT_EQ(csv,
            "test_set,row,reference,iou_occupied,patch_iou,l1_dm,chamfer_m,patches\n"
            "\"cross-floor\",\"raw radar grid\",lidar,0.2500,0.3124,2.500,0.1250,7\n"
            "\"cross-floor\",\"raw radar grid\",truth,0.5000,0.6251,1.250,inf,9\n"
            "\"cross-building\",\"raw radar grid\",lidar,0.5000,0.6251,1.250,inf,9\n"
            "\"cross-building\",\"raw radar grid\",truth,0.2500,0.3124,2.500,0.1250,7\n");
  const std::string md = ReadText(plan.out + "/reconstruction.md");
  EXPECT_NE(md.find("## cross-building"), std::string::npos);
  EXPECT_NE(md.find("| raw radar grid | 0.250 | 0.312 | 2.50 | 0.125 | 0.500 | 0.625 | 1.25 | "
                    "inf |"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace millimap::experiments
