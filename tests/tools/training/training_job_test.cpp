// The training job's inputs (tools/training/training_job.h): the data-parallel settings from the
// flags with torchrun's environment behind them, and the one-line errors of a job that cannot
// start. No network is trained here (tests/models does that).

#include "tools/training/training_job.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>

#include "tests/support/input_error.h"
#include "tests/support/test_folder.h"

namespace millimap::training {
namespace {

// Sets the torchrun variables for one test and clears them after it.
class TorchrunEnvironment : public ::testing::Test {
 protected:
  void TearDown() override {
    for (const char* name : {"WORLD_SIZE", "RANK", "MASTER_ADDR", "MASTER_PORT"}) unsetenv(name);
  }
};

TEST_F(TorchrunEnvironment, AloneTheJobIsRankZeroOfOneOnTorchrunsDefaultPort) {
  const models::DistributedOptions d = DistributedFromFlags({});
  EXPECT_EQ(d.world_size, 1);
  EXPECT_EQ(d.rank, 0);
  EXPECT_EQ(d.master_addr, "127.0.0.1");
  EXPECT_EQ(d.master_port, 29500);
}

TEST_F(TorchrunEnvironment, FlagsWinOverTheEnvironment) {
  setenv("WORLD_SIZE", "4", 1);
  setenv("RANK", "3", 1);
  setenv("MASTER_ADDR", "10.0.0.2", 1);
  setenv("MASTER_PORT", "29600", 1);
  models::DistributedOptions d = DistributedFromFlags({});
  EXPECT_EQ(d.world_size, 4);
  EXPECT_EQ(d.rank, 3);
  EXPECT_EQ(d.master_addr, "10.0.0.2");
  EXPECT_EQ(d.master_port, 29600);
  TrainingJobOptions o;
  o.world_size = 2;
  o.rank = 1;
  o.master = "node-a:1234";
  d = DistributedFromFlags(o);
  EXPECT_EQ(d.world_size, 2);
  EXPECT_EQ(d.rank, 1);
  EXPECT_EQ(d.master_addr, "node-a");
  EXPECT_EQ(d.master_port, 1234);
}

TEST_F(TorchrunEnvironment, AMalformedValueNamesItsFlagOrVariable) {
  TrainingJobOptions o;
  o.master = "node-a";
  EXPECT_NE(testing::InputErrorOf([&] { DistributedFromFlags(o); }).find("--master"),
            std::string::npos);
  o.master = "node-a:12x";
  EXPECT_NE(testing::InputErrorOf([&] { DistributedFromFlags(o); }).find("--master"),
            std::string::npos);
  setenv("WORLD_SIZE", "two", 1);
  EXPECT_NE(testing::InputErrorOf([&] { DistributedFromFlags({}); }).find("$WORLD_SIZE"),
            std::string::npos);
  unsetenv("WORLD_SIZE");
  o = {};
  o.rank = 2;  // of a world of 1
  EXPECT_NE(testing::InputErrorOf([&] { DistributedFromFlags(o); }), "");
}

TEST(RunTrainingJob, AJobThatCannotStartSaysWhyInOneLine) {
  TrainingJobOptions o;
  o.out = testing::TestFolder() + "/model";
  EXPECT_NE(testing::InputErrorOf([&] { RunTrainingJob(o); }).find("--data"), std::string::npos);
  // A folder without a pix2pixHD or RadarHD layout is not a training set.
  o.data = testing::TestFolder("data");
  EXPECT_NE(testing::InputErrorOf([&] { RunTrainingJob(o); }), "");
  EXPECT_FALSE(std::filesystem::exists(o.out + "/model.yaml")) << "nothing written";
}

}  // namespace
}  // namespace millimap::training
