#include "tools/config/randomisation_config.h"

#include <gtest/gtest.h>

#include "tests/support/input_error.h"

namespace millimap::config {
namespace {

TEST(RandomisationConfig, BundledRangesLoad) {
  const RigRandomisationOptions o = LoadRigRandomisation(
      std::string(MILLIMAP_SOURCE_DIR) + "/configs/randomisation/radarhd.yaml");
  EXPECT_DOUBLE_EQ(o.radar_height_m.lo, 0.25);
  EXPECT_DOUBLE_EQ(o.radar_height_m.hi, 0.9);
  EXPECT_DOUBLE_EQ(o.chain_phase_error_deg.hi, 30);
  EXPECT_DOUBLE_EQ(o.roughness_scale.hi, 8);
}

// Every key of the table reads into its member.
TEST(RandomisationConfig, EveryKeyFillsItsRange) {
  const RigRandomisationOptions o = ParseRigRandomisation(ConfigNode::FromString(
      "radar_height_m: [0.1, 0.2]\nradar_pitch_deg: [-5, 5]\nchain_gain_error_db: [-1, 1]\n"
      "chain_phase_error_deg: [-3, 3]\nnoise_figure_db: [12, 18]\nroughness_scale: [0.5, 2]\n"
      "diffuse_lobe_alpha: [2, 4]\n",
      "r.yaml"));
  EXPECT_EQ(o.radar_height_m.hi, 0.2);
  EXPECT_EQ(o.radar_pitch_deg.lo, -5);
  EXPECT_EQ(o.chain_gain_error_db.hi, 1);
  EXPECT_EQ(o.chain_phase_error_deg.lo, -3);
  EXPECT_EQ(o.noise_figure_db.hi, 18);
  EXPECT_EQ(o.roughness_scale.lo, 0.5);
  EXPECT_EQ(o.diffuse_lobe_alpha.hi, 4);
}

TEST(RandomisationConfig, ErrorsNameFileLineAndKey) {
  auto error = [](const std::string& text) {
    return testing::InputErrorOf(
        [&] { ParseRigRandomisation(ConfigNode::FromString(text, "r.yaml")); });
  };
  EXPECT_NE(error("height: [0, 1]").find("r.yaml:1: key 'height': unknown key"),
            std::string::npos);
  EXPECT_NE(error("noise_figure_db: [15]").find("key 'noise_figure_db': expected a range"),
            std::string::npos);
  EXPECT_NE(error("\nroughness_scale: [2, 1]").find("r.yaml:2: key 'roughness_scale'"),
            std::string::npos);
  // The rules of RigRandomisationFields(), on both ends of a range.
  EXPECT_EQ(error("radar_height_m: [0.2, 0.5]\nradar_pitch_deg: [-10, 50]\n"),
            "r.yaml:2: key 'radar_pitch_deg': values must be in [-45, 45] deg");
  EXPECT_EQ(error("roughness_scale: [0, 2]\n"),
            "r.yaml:1: key 'roughness_scale': values must be > 0");
}

}  // namespace
}  // namespace millimap::config
