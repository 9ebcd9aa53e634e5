#include "tools/config/lidar_config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "sim/core/error.h"
#include "tests/support/input_error.h"

namespace millimap::config {
namespace {

// The one-line error of parsing `yaml` as l.yaml ("" when it parses).
std::string ErrorOf(const std::string& yaml) {
  return testing::InputErrorOf([&] { ParseLidarConfig(ConfigNode::FromString(yaml, "l.yaml")); });
}

TEST(LidarConfigTest, Vlp16ConfigIsTheVlp16) {
  const LidarConfig c =
      LoadLidarConfig(std::string(MILLIMAP_SOURCE_DIR) + "/configs/lidar/vlp16.yaml");
  EXPECT_EQ(c.ring_count, 16);
  EXPECT_EQ(c.AzimuthCount(), 1800);
  EXPECT_EQ(c.BeamCount(), 28800);
  EXPECT_NEAR(c.ElevationRad(0) * 180 / M_PI, -15.0, 1e-12);
  EXPECT_NEAR(c.ElevationRad(1) * 180 / M_PI, -13.0, 1e-12);
  EXPECT_NEAR(c.ElevationRad(15) * 180 / M_PI, 15.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.max_range_m, 100.0);
  EXPECT_DOUBLE_EQ(c.range_noise_sigma_m, 0.03);
  EXPECT_DOUBLE_EQ(c.pulse_half_power_ns, 20.0);
  EXPECT_NEAR(c.mount.translation().z(), 0.4, 1e-12);
  // Pulse length in range c tau_H = 5.996 m.
  EXPECT_NEAR(c.PulseRangeLength(), 5.99585, 1e-5);
}

TEST(LidarConfigTest, ErrorsNameFileLineAndKey) {
  std::string e = ErrorOf("ring_count: 16\nmax_range_m: -5\n");
  EXPECT_NE(e.find("l.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("max_range_m"), std::string::npos) << e;
  e = ErrorOf("azimuth_step: 0.2\n");
  EXPECT_NE(e.find("azimuth_step"), std::string::npos) << e;
  e = ErrorOf("mount: {xyz_m: [1, 2]}\n");
  EXPECT_NE(e.find("mount.xyz_m"), std::string::npos) << e;
  e = ErrorOf("overlap_start_m: 2\n");
  EXPECT_NE(e.find("overlap_full_m"), std::string::npos) << e;
}

TEST(LidarConfigTest, RuleAndCrossKeyErrorsAreExact) {
  EXPECT_EQ(ErrorOf("ring_count: 16\nmax_range_m: -5\n"),
            "l.yaml:2: key 'max_range_m': must be > 0 m");
  EXPECT_EQ(ErrorOf("ring_count: 16\nthreshold_reflectance: 1.5\n"),
            "l.yaml:2: key 'threshold_reflectance': must be in (0, 1]");
  EXPECT_EQ(ErrorOf("sensor: x\noverlap_start_m: 2\n"),
            "l.yaml:1: key 'overlap_full_m': expected a range > overlap_start_m");
  EXPECT_EQ(ErrorOf("overlap_full_m: 2\n\nelevation_max_deg: -20\n"),
            "l.yaml:3: key 'elevation_max_deg': expected >= elevation_min_deg");
}

// configs/lidar/*.yaml give every key of the table, and no other (but the mount's section).
TEST(LidarConfigTest, BundledFilesGiveEveryTableKey) {
  std::vector<std::string> table;
  for (const FieldEntry<LidarConfig>& e : LidarConfigFields()) table.push_back(e.key);
  table.push_back("mount");
  for (const char* name : {"vlp16.yaml", "radarhd.yaml"}) {
    const ConfigNode root =
        ConfigNode::LoadFile(std::string(MILLIMAP_SOURCE_DIR) + "/configs/lidar/" + name);
    std::vector<std::string> keys = root.Keys();
    std::sort(keys.begin(), keys.end());
    std::vector<std::string> expected = table;
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(keys, expected) << name;
  }
}

}  // namespace
}  // namespace millimap::config
