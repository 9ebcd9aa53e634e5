// What made an output (tools/pipeline/provenance.h): the FNV-1a hash against its published
// test vectors, config files hashed by name and content, and the JSON every output carries.

#include "tools/pipeline/provenance.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/test_folder.h"

namespace millimap::pipeline {
namespace {

// FNV-1a 64 of "" is the offset basis; of "a" and "foobar" the values of the reference
// implementation's test suite (Fowler, Noll and Vo, isthe.com/chongo/tech/comp/fnv).
TEST(ConfigHash, MatchesTheFnv1a64TestVectors) {
  EXPECT_EQ(ConfigHash(""), "cbf29ce484222325");
  EXPECT_EQ(ConfigHash("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(ConfigHash("foobar"), "85944171f73967e8");
}

TEST(ConfigFileText, HashesTheFileNameAndContentNotItsFolder) {
  const std::string a = testing::TestFolder("a"), b = testing::TestFolder("b");
  for (const std::string& dir : {a, b}) std::ofstream(dir + "/radar.yaml") << "rx_gain_db: 30\n";
  std::ofstream(b + "/other.yaml") << "rx_gain_db: 30\n";
  EXPECT_EQ(ConfigFileText(a + "/radar.yaml"), "radar.yaml\nrx_gain_db: 30\n");
  EXPECT_EQ(ConfigFileText(a + "/radar.yaml"), ConfigFileText(b + "/radar.yaml"));
  EXPECT_NE(ConfigFileText(a + "/radar.yaml"), ConfigFileText(b + "/other.yaml"));
  EXPECT_EQ(ConfigFileText(a + "/missing.yaml"), "missing.yaml (absent)\n");
}

TEST(Provenance, RecordsTheCodeTheSettingsHashAndTheSeeds) {
  Provenance p;
  p.settings = "a";
  p.seeds = {7, 1};
  const Json json = p.ToJson();
  EXPECT_EQ(json.at("config_hash"), "fnv1a64:af63dc4c8601ec8c");
  EXPECT_EQ(json.at("seeds"), Json::array({7, 1}));
  EXPECT_FALSE(json.at("millimap_version").get<std::string>().empty());
  EXPECT_FALSE(json.at("git_hash").get<std::string>().empty());
}

}  // namespace
}  // namespace millimap::pipeline
