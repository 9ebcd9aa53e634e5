#include "models/features/soi_dataset.h"

#include <gtest/gtest.h>

#include "models/features/classification_report.h"
#include "models/features/grouped_folds.h"
#include "sim/core/error.h"
#include "sim/recording/recording_writer.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {

// A survey-like Recording: `stops` bursts of 5 profiles at 10 Hz, 4 s apart, alternating wall
// and door; each profile 64 bins at 0.04 m with a rise at bin 12 (0.48 m) and a far echo rise
// at bin 50 (2 m, outside the default search window).
std::string WriteRun(const std::string& name, int stops, double bin_m = 0.04) {
  const std::string dir = testing::TestFolder(name);
  RecordingHeader header;
  header.mode = "survey";
  header.profiles.present = true;
  header.profiles.unit = "dB";
  header.profiles.bin_size_m = bin_m;
  header.profiles.rate_hz = 10;
  RecordingWriter writer(dir, header);
  for (int s = 0; s < stops; ++s) {
    for (int i = 0; i < 5; ++i) {
      RangeProfile p;
      p.time = 4.0 * s + 0.1 * i;
      p.label = s % 2 == 0 ? SemanticClass::kWall : SemanticClass::kDoor;
      p.bins.assign(64, 20.0f);
      p.bins[12] = 30;
      p.bins[13] = 60 + s;
      p.bins[14] = 55;
      p.bins[50] = 20;
      p.bins[51] = 90;  // steeper, but beyond search_max_m
      writer.WriteProfile(p);
    }
  }
  writer.Finish();
  return dir;
}

TEST(SoiDataset, OneSoiPerProfileGroupedByStop) {
  const std::string run = WriteRun("groups", 4);
  const SoiDataset data = LoadSoiDataset({run}, SoiOptions{});
  ASSERT_EQ(data.samples.size(), 20u);
  EXPECT_EQ(data.num_groups, 4);
  EXPECT_DOUBLE_EQ(data.bin_m, 0.04);
  for (size_t i = 0; i < data.samples.size(); ++i) {
    const SoiSample& s = data.samples[i];
    EXPECT_EQ(s.group, static_cast<int>(i / 5));
    EXPECT_EQ(s.start_bin, 12);  // the bin before the steepest rise 12 -> 13, not the far one
    EXPECT_EQ(s.peak_bin, 13);
    ASSERT_EQ(s.soi.size(), static_cast<size_t>(SoiOptions{}.width));
    EXPECT_EQ(s.soi[1], 60.0f + s.group);
  }
  EXPECT_EQ(data.CountByClass()[0], 10u);
  EXPECT_EQ(data.CountByClass()[1], 10u);
  // Widening the window to 3 m finds the far echo instead.
  SoiOptions wide;
  wide.search_max_m = 3.0;
  EXPECT_EQ(LoadSoiDataset({run}, wide).samples[0].start_bin, 50);
}

TEST(SoiDataset, RunsOfAnotherBinSizeOrWithoutProfilesAreBadInput) {
  const std::string a = WriteRun("bin_a", 2, 0.04), b = WriteRun("bin_b", 2, 0.05);
  try {
    LoadSoiDataset({a, b}, SoiOptions{});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m a bin"), std::string::npos) << e.what();
  }
  const std::string empty = WriteRun("none", 0);
  EXPECT_THROW(LoadSoiDataset({empty}, SoiOptions{}), InputError);
}

TEST(GroupedFolds, NoStopOnBothSidesAndEveryClassInEveryFold) {
  // 3 classes with 10, 7 and 5 stops of 4 samples each.
  std::vector<int> group, label;
  int g = 0;
  for (int c = 0; c < 3; ++c) {
    for (int s = 0; s < (c == 0 ? 10 : c == 1 ? 7 : 5); ++s, ++g) {
      for (int i = 0; i < 4; ++i) {
        group.push_back(g);
        label.push_back(c);
      }
    }
  }
  const std::vector<int> folds = GroupedFolds(group, label, 5, 3);
  std::vector<std::vector<int>> stops_per_fold(5, std::vector<int>(3, 0));
  for (size_t i = 0; i < folds.size(); ++i) {
    ASSERT_GE(folds[i], 0);
    ASSERT_LT(folds[i], 5);
    if (i % 4 == 0) ++stops_per_fold[folds[i]][label[i]];
    EXPECT_EQ(folds[i], folds[i - i % 4]) << "a stop split across folds";
  }
  for (int f = 0; f < 5; ++f) {
    EXPECT_EQ(stops_per_fold[f][0], 2);  // 10 stops over 5 folds
    EXPECT_GE(stops_per_fold[f][1], 1);
    EXPECT_EQ(stops_per_fold[f][2], 1);
  }
  EXPECT_EQ(GroupedFolds(group, label, 5, 3), folds);  // deterministic
  EXPECT_NE(GroupedFolds(group, label, 5, 4), folds);
}

TEST(ClassificationReport, KnownConfusion) {
  // truth    wall wall wall door door glass lift
  // predict  wall wall door door ?    glass wall   (? unknown)
  const ClassificationReport r = MakeReport(
      {0, 0, 0, 1, 1, 2, 3}, {0, 0, 1, 1, kUnknownLabel, 2, 0}, {"wall", "door", "glass", "lift"});
  EXPECT_NEAR(r.accuracy, 4.0 / 7, 1e-12);
  EXPECT_EQ(r.unknown, 1);
  EXPECT_EQ(r.confusion[1][4], 1);
  EXPECT_NEAR(r.precision[0], 2.0 / 3, 1e-12);  // wall predicted 3 times, 2 right
  EXPECT_NEAR(r.recall[0], 2.0 / 3, 1e-12);
  EXPECT_NEAR(r.recall[1], 0.5, 1e-12);
  EXPECT_NEAR(r.f1[2], 1.0, 1e-12);
  EXPECT_NEAR(r.f1[3], 0.0, 1e-12);
  EXPECT_NEAR(r.macro_f1, (2.0 / 3 + 0.5 + 1 + 0) / 4, 1e-12);
  EXPECT_THROW(MakeReport({0}, {4}, {"wall", "door", "glass", "lift"}), std::invalid_argument);
}

}  // namespace
}  // namespace millimap
