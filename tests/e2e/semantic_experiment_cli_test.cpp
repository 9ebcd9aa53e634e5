// `millimap experiment semantic --quick` end to end: buildings, surveys, every classifier, the
// tables. Slow (a few minutes: it simulates three survey floors).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "sim/core/json.h"
#include "tests/e2e/cli_runner.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {

namespace fs = std::filesystem;
using testing::RunMillimap;

std::vector<std::string> Lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(SemanticExperimentCli, SlowQuickRunWritesTheTables) {
  const fs::path dir = fs::path(testing::TestFolder()) / "out";
  const auto r = RunMillimap("-q experiment semantic --quick --threads 2 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Six classifiers and the CNN with outlier exposure, two splits each, every figure a fraction.
  const auto table = Lines(dir / "table.csv");
  ASSERT_EQ(table.size(), 15u);
  EXPECT_EQ(table[0].rfind("classifier,split,accuracy,macro_f1", 0), 0u);
  for (size_t i = 1; i < table.size(); ++i) {
    std::stringstream fields(table[i]);
    std::vector<std::string> f;
    for (std::string v; std::getline(fields, v, ',');) f.push_back(v);
    if (table[i].back() == ',') f.push_back("");  // no paper figure
    ASSERT_EQ(f.size(), 16u) << table[i];
    for (size_t k = 2; k + 1 < f.size(); ++k) {
      if (k == 6) continue;  // the out-of-set count
      EXPECT_GE(std::stod(f[k]), 0.0) << table[i];
      EXPECT_LE(std::stod(f[k]), 1.0) << table[i];
    }
  }
  // The CNN beats chance (0.25 for four classes) on the unseen floor.
  std::stringstream cnn(table[1]);
  std::vector<std::string> f;
  for (std::string v; std::getline(cnn, v, ',');) f.push_back(v);
  EXPECT_EQ(f[0] + "," + f[1], "cnn,cross_floor");
  EXPECT_GT(std::stod(f[2]), 0.5) << table[1];
  EXPECT_EQ(table.back().rfind("cnn_oe,cross_building,", 0), 0u);
  EXPECT_EQ(table.back().back(), ',') << "the paper has no outlier-exposure row";
  EXPECT_EQ(Lines(dir / "width_sweep.csv").size(), 3u);  // header and widths 6 and 12
  // The out-of-set kinds outlier exposure trained on never appear in a test split, and the
  // test splits hold out-of-set samples of the held-out kinds only.
  std::ifstream summary_file(dir / "summary.json");
  const Json summary = Json::parse(summary_file);
  const auto set_of = [](const Json& list) {
    std::set<std::string> s;
    for (const Json& k : list) s.insert(k.get<std::string>());
    return s;
  };
  const std::set<std::string> trained = set_of(summary["out_of_set_kinds"]["trained"]);
  const std::set<std::string> held_out = set_of(summary["out_of_set_kinds"]["held_out"]);
  const std::set<std::string> in_train = set_of(summary["kinds_present"]["train"]);
  EXPECT_FALSE(in_train.empty());
  for (const std::string& k : in_train) EXPECT_EQ(trained.count(k), 1u) << k;
  std::set<std::string> in_test;
  for (const char* split : {"cross_floor", "cross_building"}) {
    for (const std::string& k : set_of(summary["kinds_present"][split])) in_test.insert(k);
  }
  EXPECT_FALSE(in_test.empty());
  for (const std::string& k : in_test) {
    EXPECT_EQ(held_out.count(k), 1u) << k;
    EXPECT_EQ(in_train.count(k), 0u) << k << " was trained on and tested";
  }
  EXPECT_EQ(Lines(dir / "confusion_cross_floor.csv").size(), 5u);
  EXPECT_TRUE(fs::exists(dir / "table.md"));
  EXPECT_TRUE(fs::exists(dir / "models" / "cnn" / "model.json"));
  // A second run reuses the complete surveys and gives the same table.
  const auto again = RunMillimap("experiment semantic --quick --threads 1 --out " + dir.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("reusing the complete survey"), std::string::npos);
  EXPECT_EQ(Lines(dir / "table.csv"), table);
}

}  // namespace
}  // namespace millimap
