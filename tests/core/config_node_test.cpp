#include "sim/core/config_node.h"

#include <gtest/gtest.h>

#include "sim/core/error.h"
#include "tests/support/input_error.h"

namespace millimap {
namespace {

using testing::InputErrorOf;

TEST(ConfigNode, ReadsValuesAndDefaults) {
  const ConfigNode root = ConfigNode::FromString("a: 1.5\nb: {c: 3, d: [1, 2]}\n", "t.yaml");
  EXPECT_DOUBLE_EQ(root.Require<double>("a"), 1.5);
  EXPECT_EQ(root["b"].Require<int>("c"), 3);
  EXPECT_EQ(root["b"]["d"].As<std::vector<double>>().size(), 2u);
  EXPECT_EQ(root.Get<int>("missing", 7), 7);
  EXPECT_EQ(root.Keys(), (std::vector<std::string>{"a", "b"}));
}

TEST(ConfigNode, ErrorsNameFileLineKeyAndExpectation) {
  const ConfigNode root = ConfigNode::FromString("a: 1\nb:\n  c: fast\n", "radar.yaml");
  EXPECT_EQ(InputErrorOf([&] { root["b"].Require<double>("c"); }),
            "radar.yaml:3: key 'b.c': expected a number, got 'fast'");
  EXPECT_EQ(InputErrorOf([&] { root.Require<double>("z"); }), "radar.yaml:1: key 'z': is missing");
  EXPECT_EQ(InputErrorOf([&] { root["a"].As<bool>(); }),
            "radar.yaml:1: key 'a': expected true or false, got '1'");
}

TEST(ConfigNode, IntegerRejectsFraction) {
  const ConfigNode root = ConfigNode::FromString("n: 2.5\n", "x.yaml");
  EXPECT_NE(InputErrorOf([&] { root.Require<int>("n"); }).find("expected an integer"),
            std::string::npos);
}

TEST(ConfigNode, UnknownKeysAreRejected) {
  const ConfigNode root = ConfigNode::FromString("slope: 1\nslop: 2\n", "x.yaml");
  EXPECT_EQ(InputErrorOf([&] { root.RejectUnknownKeys({"slope"}); }),
            "x.yaml:2: key 'slop': unknown key; expected one of: slope");
}

TEST(ConfigNode, SyntaxErrorNamesFileAndLine) {
  const std::string error =
      InputErrorOf([] { ConfigNode::FromString("a: [1, 2\nb: 3\n", "bad.yaml"); });
  EXPECT_EQ(error.rfind("bad.yaml:", 0), 0u) << error;
  EXPECT_NE(error.find("YAML syntax error"), std::string::npos) << error;
}

TEST(ConfigNode, MissingFileIsAnInputError) {
  EXPECT_EQ(InputErrorOf([] { ConfigNode::LoadFile("/nonexistent/x.yaml"); }),
            "/nonexistent/x.yaml: cannot open file");
}

TEST(ConfigNode, SequenceIndexOutOfRange) {
  const ConfigNode root = ConfigNode::FromString("walls: [1]\n", "plan.yaml");
  EXPECT_EQ(InputErrorOf([&] { root["walls"].At(3); }),
            "plan.yaml:1: key 'walls': has no element 3");
}

}  // namespace
}  // namespace millimap
