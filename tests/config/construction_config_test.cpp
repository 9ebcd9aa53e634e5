#include "tools/config/construction_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/error.h"
#include "sim/materials/construction_response.h"
#include "tests/support/input_error.h"

namespace millimap::config {
namespace {

using ::testing::HasSubstr;

const std::string kBundled = std::string(MILLIMAP_SOURCE_DIR) + "/configs/constructions.yaml";

// A valid one-construction document; tests replace one line of it to break it.
const char* kGood = R"(design_band_ghz: [77, 81]
constructions:
  wall_a:
    class: wall
    layers:
      - {material: plasterboard, thickness_mm: 12.5}
      - {material: air, thickness_mm: 75}
    lidar:
      reflectance: 0.8
      transmittance: 0.1
    roughness_rms_mm: 0.2
)";

std::string Replace(const std::string& from, const std::string& to) {
  std::string text = kGood;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The InputError message of parsing `text`, or "" when it parses.
std::string ErrorOf(const std::string& text) {
  return testing::InputErrorOf(
      [&] { ParseConstructionLibrary(ConfigNode::FromString(text, "test.yaml")); });
}

TEST(ConstructionConfigTest, BundledLibraryHasTheSharedNames) {
  const ConstructionLibrary library = LoadConstructionLibrary(kBundled);
  const struct {
    const char* name;
    SemanticClass semantic_class;
    std::vector<std::pair<const char*, double>> layers;  // material, thickness in mm
  } expected[] = {
      {"stud_wall", SemanticClass::kWall,
       {{"plasterboard", 12.5}, {"air", 75}, {"plasterboard", 12.5}}},
      {"concrete_block_plaster", SemanticClass::kWall,
       {{"plasterboard", 10}, {"concrete", 100}, {"plasterboard", 10}}},
      {"concrete_wall", SemanticClass::kWall, {{"concrete", 200}}},
      {"hollow_wood_door", SemanticClass::kDoor, {{"wood", 4}, {"air", 32}, {"wood", 4}}},
      {"solid_wood_door", SemanticClass::kDoor, {{"wood", 40}}},
      {"glass_6mm", SemanticClass::kGlass, {{"glass", 6}}},
      {"double_glazing", SemanticClass::kGlass, {{"glass", 6}, {"air", 12}, {"glass", 6}}},
      {"glass_handrail", SemanticClass::kGlass, {{"glass", 10}}},
      {"steel_lift_door", SemanticClass::kLift, {{"metal", 1.5}}},
      {"concrete_slab", SemanticClass::kOther, {{"concrete", 200}}},
      {"concrete_pillar", SemanticClass::kOther, {{"concrete", 400}}},
      {"chipboard_furniture", SemanticClass::kOther, {{"chipboard", 18}}},
      {"metal_cabinet", SemanticClass::kOther, {{"metal", 1}}},
      // The rooms style's own variants, the office's fire door, an out-of-set object.
      {"fire_door_fd60", SemanticClass::kDoor, {{"wood", 4}, {"chipboard", 46}, {"wood", 4}}},
      {"timber_stud_wall", SemanticClass::kWall,
       {{"plasterboard", 12.5}, {"air", 100}, {"plasterboard", 12.5}}},
      {"hollow_panel_door", SemanticClass::kDoor, {{"wood", 3}, {"air", 29}, {"wood", 3}}},
      {"glass_4mm", SemanticClass::kGlass, {{"glass", 4}}},
      {"double_glazing_4_16_4", SemanticClass::kGlass, {{"glass", 4}, {"air", 16}, {"glass", 4}}},
      {"painted_steel_lift_door", SemanticClass::kLift, {{"metal", 1.2}}},
      {"upholstered_sofa", SemanticClass::kOther,
       {{"air", 120}, {"chipboard", 18}, {"air", 300}, {"chipboard", 18}}},
  };
  for (const auto& e : expected) {
    const Construction* c = library.Find(e.name);
    ASSERT_NE(c, nullptr) << e.name;
    EXPECT_EQ(c->semantic_class, e.semantic_class) << e.name;
    ASSERT_EQ(c->layers.size(), e.layers.size()) << e.name;
    for (size_t i = 0; i < e.layers.size(); ++i) {
      EXPECT_EQ(c->layers[i].material, e.layers[i].first) << e.name;
      EXPECT_NEAR(c->layers[i].thickness_m, e.layers[i].second * 1e-3, 1e-12) << e.name;
    }
    EXPECT_GE(c->roughness_rms_m, 0.0);
    EXPECT_LE(c->roughness_rms_m, 2e-3) << e.name << ": mm-scale roughness";
    const bool glass = e.semantic_class == SemanticClass::kGlass;
    if (glass) {
      EXPECT_NEAR(c->lidar.transmittance, 0.9, 0.08) << e.name;
    } else {
      EXPECT_EQ(c->lidar.transmittance, 0.0) << e.name;
    }
  }
}

TEST(ConstructionConfigTest, EveryBundledConstructionEvaluatesAcrossTheChirp) {
  const ConstructionLibrary library = LoadConstructionLibrary(kBundled);
  for (const std::string& name : library.Names()) {
    const ConstructionResponse response(*library.Find(name), LinearFrequencyGrid(77e9, 81e9, 64));
    std::vector<SlabCoefficients> out;
    response.Coefficients(0.3, Polarization::kTE, &out);
    for (const SlabCoefficients& s : out) {
      const double total = std::norm(s.reflection) + std::norm(s.transmission);
      EXPECT_TRUE(std::isfinite(total)) << name;
      EXPECT_LE(total, 1.0) << name;
    }
  }
}

TEST(ConstructionConfigTest, ParsesValues) {
  const ConstructionLibrary library =
      ParseConstructionLibrary(ConfigNode::FromString(kGood, "test.yaml"));
  ASSERT_EQ(library.size(), 1u);
  const Construction& c = library.Require("wall_a", "test");
  EXPECT_EQ(c.name, "wall_a");
  EXPECT_NEAR(c.TotalThickness(), 0.0875, 1e-12);
  EXPECT_DOUBLE_EQ(c.lidar.reflectance, 0.8);
  EXPECT_DOUBLE_EQ(c.lidar.transmittance, 0.1);
  EXPECT_NEAR(c.roughness_rms_m, 0.2e-3, 1e-15);
}

TEST(ConstructionConfigTest, BadInputErrorsNameFileLineAndKey) {
  const struct {
    std::string text;
    std::vector<std::string> expected;  // substrings of the message
  } cases[] = {
      {Replace("material: air", "material: brick"),
       {"test.yaml:7", "key 'constructions.wall_a.layers[1].material'", "'brick'", "40-60 GHz"}},
      {Replace("thickness_mm: 75", "thickness_mm: 0"),
       {"test.yaml:7", "'constructions.wall_a.layers[1].thickness_mm'", "> 0 mm"}},
      {Replace("thickness_mm: 75", "thickness_mm: -3"), {"thickness_mm", "got -3"}},
      {Replace("thickness_mm: 75", "thickness_mm: thick"), {"thickness_mm", "expected a number"}},
      {Replace("class: wall", "class: window"),
       {"test.yaml:4", "'constructions.wall_a.class'", "'window'", "wall, door, glass"}},
      {Replace("reflectance: 0.8", "reflectance: 1.2"),
       {"test.yaml:9", "'constructions.wall_a.lidar.reflectance'", "[0, 1]"}},
      {Replace("transmittance: 0.1", "transmittance: -0.1"),
       {"'constructions.wall_a.lidar.transmittance'", "[0, 1]"}},
      {Replace("reflectance: 0.8", "reflectance: 1.2"),
       {"test.yaml:9: key 'constructions.wall_a.lidar.reflectance': must be in [0, 1]"}},
      {Replace("transmittance: 0.1", "transmittance: 0.3"),
       {"test.yaml:9: key 'constructions.wall_a.lidar': reflectance + transmittance = 1.1 "
        "exceeds 1"}},
      {Replace("reflectance: 0.8", "reflectence: 0.8"),
       {"test.yaml:9: key 'constructions.wall_a.lidar.reflectence': unknown key; expected one "
        "of: reflectance, transmittance"}},
      {Replace("      reflectance: 0.8\n", ""),
       {"key 'constructions.wall_a.lidar.reflectance': is missing"}},
      {Replace("    class: wall\n", ""), {"key 'constructions.wall_a.class': is missing"}},
      {Replace("class: wall", "class: window"),
       {"test.yaml:4: key 'constructions.wall_a.class': unknown semantic class 'window'; "
        "expected wall, door, glass, lift, other"}},
      {Replace("roughness_rms_mm: 0.2", "roughness_rms_mm: -1"),
       {"test.yaml:11", "'constructions.wall_a.roughness_rms_mm'", ">= 0"}},
      {Replace("roughness_rms_mm: 0.2", "roughness_mm: 0.2"),
       {"'constructions.wall_a.roughness_mm'", "unknown key"}},
      {Replace("    roughness_rms_mm: 0.2\n", ""),
       {"'constructions.wall_a.roughness_rms_mm'", "missing"}},
      {Replace("design_band_ghz: [77, 81]", "design_band_ghz: [30, 81]"),
       {}},  // plasterboard and air are valid from 1 GHz
      {Replace("material: plasterboard", "material: floorboard"), {}},  // 50-100 GHz: fine
      {Replace("design_band_ghz: [77, 81]", "design_band_ghz: [30, 40]") +
           "  floor:\n    class: other\n    layers: [{material: floorboard, thickness_mm: 14}]\n"
           "    lidar: {reflectance: 0.4}\n    roughness_rms_mm: 0.1\n",
       {"test.yaml:14", "'constructions.floor.layers[0].material'", "50-100 GHz",
        "not at 30 GHz"}},
      {Replace("design_band_ghz: [77, 81]", "design_band_ghz: [81, 77]"),
       {"test.yaml:1", "'design_band_ghz'", "min <= max"}},
      {Replace("      - {material: plasterboard, thickness_mm: 12.5}\n"
               "      - {material: air, thickness_mm: 75}\n",
               "      []\n"),
       {"'constructions.wall_a.layers'", "at least one layer"}},
      {std::string(kGood) + "  wall_a:\n    class: door\n",
       {"'constructions.wall_a'", "defined twice"}},
  };
  for (const auto& c : cases) {
    const std::string error = ErrorOf(c.text);
    if (c.expected.empty()) {
      EXPECT_EQ(error, "") << c.text;
      continue;
    }
    EXPECT_NE(error, "") << c.text;
    for (const std::string& part : c.expected) EXPECT_THAT(error, HasSubstr(part)) << c.text;
  }
}

TEST(ConstructionConfigTest, MissingFileIsAnErrorNamingIt) {
  try {
    LoadConstructionLibrary("/nonexistent/constructions.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/constructions.yaml"));
  }
}

}  // namespace
}  // namespace millimap::config
