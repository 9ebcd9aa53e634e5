// The RadarHD dataset job (tools/pipeline/radarhd_set_job.h): the held-out runs go to the test
// split after the others, a pair cap leaves an incomplete set that a second job completes, the
// statistics measure the set written against the real split, and bad options name the flag.

#include "tools/pipeline/radarhd_set_job.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/input_error.h"
#include "tests/support/radarhd_run.h"
#include "tests/support/test_folder.h"

namespace millimap::pipeline {
namespace {

namespace fs = std::filesystem;

TEST(WriteRadarhdSet, PutsTheTestRunsInTheTestSplitAndResumesAfterThePairCap) {
  const std::string root = testing::TestFolder();
  RadarhdSetOptions o;
  o.runs = {testing::WriteRadarhdRun(root + "/run_a")};
  o.dataset.test_runs = {testing::WriteRadarhdRun(root + "/run_b")};
  o.out = root + "/ds";
  o.dataset.stop_after_pairs = 4;
  const mapping::RadarhdDatasetResult first = WriteRadarhdSet(o);
  EXPECT_FALSE(first.complete);
  EXPECT_EQ(first.written, 4u);
  o.dataset.stop_after_pairs = 0;
  const mapping::RadarhdDatasetResult second = WriteRadarhdSet(o);
  EXPECT_TRUE(second.complete);
  EXPECT_EQ(second.runs, 2u);
  EXPECT_EQ(second.train_pairs, 3u);
  EXPECT_EQ(second.test_pairs, 3u);
  EXPECT_EQ(second.written, 2u);
  EXPECT_TRUE(fs::exists(o.out + "/train/radar/R_1_0.png"));
  EXPECT_TRUE(fs::exists(o.out + "/test/lidar/L_2_2.png"));

  const RadarhdSetStatistics s = MeasureRadarhdSet(o.out, "test");
  EXPECT_EQ(s.simulated.pairs, 3u);
  EXPECT_EQ(s.real.pairs, mapping::RealRadarhdStatistics().pairs);
  EXPECT_EQ(s.table, mapping::CompareRadarhdStatistics(s.simulated, s.real));
}

TEST(WriteRadarhdSet, NamesTheMissingRunsOrFolderAndBadOptions) {
  RadarhdSetOptions o;
  o.out = testing::TestFolder() + "/ds";
  EXPECT_NE(testing::InputErrorOf([&] { WriteRadarhdSet(o); }).find("--runs"), std::string::npos);
  o.runs = {"run"};
  o.out.clear();
  EXPECT_NE(testing::InputErrorOf([&] { WriteRadarhdSet(o); }).find("--out"), std::string::npos);
  o.out = "ds";
  o.dataset.test_fraction = 1;
  EXPECT_NE(testing::InputErrorOf([&] { WriteRadarhdSet(o); }).find("dataset options"),
            std::string::npos);
}

}  // namespace
}  // namespace millimap::pipeline
