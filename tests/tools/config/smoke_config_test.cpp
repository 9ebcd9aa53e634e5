#include "tools/config/smoke_config.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <string>

#include "sim/core/error.h"
#include "sim/smoke/smoke_field.h"
#include "tests/support/input_error.h"

namespace millimap::config {
namespace {

const std::string kConfigs = std::string(MILLIMAP_SOURCE_DIR) + "/configs/smoke/";

std::string ErrorOf(const std::string& yaml) {
  return testing::InputErrorOf([&] { ParseSmokeConfig(ConfigNode::FromString(yaml, "s.yaml")); });
}

TEST(SmokeConfigTest, BundledConfigsLoadAndBuildFields) {
  for (const char* name : {"clear", "light", "dense", "hot_layer", "boxes"}) {
    const SmokeOptions options = LoadSmokeConfig(kConfigs + name + ".yaml");
    std::string error;
    EXPECT_TRUE(options.IsValid(&error)) << name << ": " << error;
    EXPECT_NE(CreateSmokeField(options), nullptr);
  }
  // dense.yaml: alpha = 8.7 * 0.115 = 1.0005 /m.
  EXPECT_NEAR(LoadSmokeConfig(kConfigs + "dense.yaml").uniform.Extinction(), 1.0005, 1e-9);
  const SmokeOptions layer = LoadSmokeConfig(kConfigs + "hot_layer.yaml");
  EXPECT_EQ(layer.kind, SmokeOptions::Kind::kHotLayer);
  EXPECT_DOUBLE_EQ(layer.hot_layer.descent_rate_m_per_s, 0.01);
  EXPECT_EQ(LoadSmokeConfig(kConfigs + "boxes.yaml").boxes.size(), 2u);
}

TEST(SmokeConfigTest, ErrorsNameFileLineAndKey) {
  std::string e = ErrorOf("kind: uniform\ndensity:\n  visibility_m: 0\n");
  EXPECT_NE(e.find("s.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("density.visibility_m"), std::string::npos) << e;
  e = ErrorOf(
      "kind: boxes\nboxes:\n  - center: [0, 0, 0]\n    size: [1, -1, 1]\n"
      "    density: {visibility_m: 3}\n");
  EXPECT_NE(e.find("boxes[0].size"), std::string::npos) << e;
  EXPECT_NE(e.find("s.yaml:4"), std::string::npos) << e;
  e = ErrorOf("kind: fog\n");
  EXPECT_NE(e.find("key 'kind'"), std::string::npos) << e;
  e = ErrorOf("kind: uniform\ndensity: {visibility_m: 3, soot_density_g_m3: 0.1}\n");
  EXPECT_NE(e.find("exactly one"), std::string::npos) << e;
  e = ErrorOf("kind: uniform\ndensity: {visibilty_m: 3}\n");
  EXPECT_NE(e.find("visibilty_m"), std::string::npos) << e;
  EXPECT_THROW(LoadSmokeConfig(kConfigs + "missing.yaml"), InputError);
}

// SmokeOptions::IsValid's findings, at the line of the key they name.
TEST(SmokeConfigTest, ValidationErrorsGetTheLineOfTheirKey) {
  EXPECT_EQ(ErrorOf("kind: hot_layer\nhot_layer:\n  density: {visibility_m: 2}\n"
                    "  initial_height_m: 2.6\n  transition_m: 0\n"),
            "s.yaml:5: key 'hot_layer.transition_m': must be > 0 m");
  EXPECT_EQ(ErrorOf("kind: hot_layer\nhot_layer:\n  density: {visibility_m: 2}\n"
                    "  initial_height_m: 2.6\n  min_height_m: 3\n"),
            "s.yaml:5: key 'hot_layer.min_height_m': expected <= initial_height_m");
  EXPECT_EQ(ErrorOf("kind: uniform\ndensity:\n  soot_density_g_m3: -1\n"),
            "s.yaml:3: key 'density.soot_density_g_m3': must be >= 0 g/m^3");
  EXPECT_EQ(ErrorOf("kind: uniform\n\ndensity: {mass_extinction_m2_per_g: 8.7}\n"),
            "s.yaml:3: key 'density': give exactly one of visibility_m or soot_density_g_m3");
  EXPECT_EQ(ErrorOf("kind: boxes\nboxes: []\n"),
            "s.yaml:2: key 'boxes': expected at least one box");
  EXPECT_EQ(ErrorOf("kind: boxes\nboxes:\n  - center: [0, 0, 0]\n    size: [1, 1, 1]\n"
                    "    density:\n      visibility_m: 0\n"),
            "s.yaml:6: key 'boxes[0].density.visibility_m': must be > 0 m");
}

// Each map reads through its table (sim/smoke/smoke_options.cpp).
TEST(SmokeConfigTest, BundledBoxesParseToTheirValues) {
  const SmokeOptions o = LoadSmokeConfig(kConfigs + "boxes.yaml");
  EXPECT_EQ(o.kind, SmokeOptions::Kind::kBoxes);
  ASSERT_EQ(o.boxes.size(), 2u);
  EXPECT_EQ(o.boxes[0].center, Eigen::Vector3d(4, 2, 1.5));
  EXPECT_EQ(o.boxes[0].size, Eigen::Vector3d(2, 2, 3));
  EXPECT_EQ(o.boxes[0].density.soot_density_g_m3, 0.2);
  EXPECT_FALSE(o.boxes[0].density.visibility_m.has_value());
  EXPECT_EQ(o.boxes[0].density.mass_extinction_m2_per_g, 8.7);
  EXPECT_EQ(o.boxes[1].density.visibility_m, 8.0);
  const SmokeOptions h = LoadSmokeConfig(kConfigs + "hot_layer.yaml");
  EXPECT_EQ(h.hot_layer.density.visibility_m, 2.0);
  EXPECT_EQ(h.hot_layer.initial_height_m, 2.6);
  EXPECT_EQ(h.hot_layer.min_height_m, 1.0);
  EXPECT_EQ(h.hot_layer.transition_m, 0.3);
}

TEST(SmokeConfigTest, UnknownAndMissingKeysNameFileLineAndKey) {
  EXPECT_EQ(ErrorOf("kind: boxes\nboxes:\n  - center: [0, 0, 0]\n    size: [1, 1, 1]\n"
                    "    sise: [1, 1, 1]\n"),
            "s.yaml:5: key 'boxes[0].sise': unknown key; expected one of: center, size, density");
  EXPECT_EQ(ErrorOf("kind: fog\n"),
            "s.yaml:1: key 'kind': unknown smoke kind 'fog'; expected clear, uniform, boxes or "
            "hot_layer");
  EXPECT_NE(ErrorOf("kind: boxes\nboxes:\n  - center: [0, 0, 0]\n    density: {visibility_m: 1}\n")
                .find("key 'boxes[0].size': is missing"),
            std::string::npos);
  EXPECT_NE(ErrorOf("kind: uniform\n").find("key 'density': is missing"), std::string::npos);
  EXPECT_NE(ErrorOf("density: {visibility_m: 1}\n").find("key 'kind': is missing"),
            std::string::npos);
  EXPECT_NE(ErrorOf("kind: hot_layer\nhot_layer:\n  density: {visibility_m: 2}\n")
                .find("key 'hot_layer.initial_height_m': is missing"),
            std::string::npos);
  // A kind's map is needed only for that kind.
  EXPECT_EQ(ErrorOf("kind: clear\n"), "");
}

TEST(SmokeConfigTest, RuleErrorsNameFileLineAndKey) {
  EXPECT_EQ(ErrorOf("kind: boxes\nboxes:\n  - center: [0, .nan, 0]\n    size: [1, 1, 1]\n"
                    "    density: {visibility_m: 3}\n"),
            "s.yaml:3: key 'boxes[0].center': values must be a finite number");
  EXPECT_EQ(ErrorOf("kind: boxes\nboxes:\n  - center: [0, 0, 0]\n    size: [1, 0, 1]\n"
                    "    density: {visibility_m: 3}\n"),
            "s.yaml:4: key 'boxes[0].size': values must be > 0 m");
  EXPECT_EQ(ErrorOf("kind: uniform\ndensity:\n  visibility_m: 3\n  mass_extinction_m2_per_g: 0\n"),
            "s.yaml:4: key 'density.mass_extinction_m2_per_g': must be > 0 m^2/g");
  EXPECT_EQ(ErrorOf("kind: hot_layer\nhot_layer:\n  density: {visibility_m: 2}\n"
                    "  initial_height_m: 2.6\n  descent_rate_m_per_s: -0.1\n"),
            "s.yaml:5: key 'hot_layer.descent_rate_m_per_s': must be >= 0 m/s");
}

TEST(SmokeConfigTest, BareSpecForms) {
  EXPECT_EQ(ParseSmokeSpec("clear").kind, SmokeOptions::Kind::kClear);
  const SmokeOptions v = ParseSmokeSpec("visibility=2");
  EXPECT_EQ(v.kind, SmokeOptions::Kind::kUniform);
  EXPECT_DOUBLE_EQ(*v.uniform.visibility_m, 2.0);
  const SmokeOptions s = ParseSmokeSpec("soot=0.1,mass_extinction=7.6");
  EXPECT_NEAR(s.uniform.Extinction(), 0.76, 1e-12);
  auto error_of = [](const std::string& spec) {
    try {
      ParseSmokeSpec(spec);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // The density table's rule, under the spec's own key.
  EXPECT_EQ(error_of("visibility=0"), "smoke 'visibility=0': key 'visibility': must be > 0 m");
  EXPECT_EQ(error_of("soot=-1"), "smoke 'soot=-1': key 'soot': must be >= 0 g/m^3");
  EXPECT_NE(error_of("visibility=abc").find("expected a number"), std::string::npos);
  EXPECT_NE(error_of("vis=3").find("key 'vis'"), std::string::npos);
  EXPECT_NE(error_of("visibility=2,soot=1").find("exactly one"), std::string::npos);
  EXPECT_EQ(LoadSmokeSpecOrConfig(kConfigs + "light.yaml").kind, SmokeOptions::Kind::kUniform);
}

}  // namespace
}  // namespace millimap::config
