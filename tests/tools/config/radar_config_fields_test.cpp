// The radar's field tables against the documented files: every key of configs/radar/*.yaml is in
// a table and every table key is in the files, so the files document all the keys there are.

#include "sim/radar/config/radar_config_fields.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "sim/core/error.h"
#include "tests/support/input_error.h"
#include "tools/config/field_table_yaml.h"
#include "tools/config/radar_config_loader.h"

namespace millimap::config {
namespace {

// The one-line error of parsing `text` as radar.yaml ("" when it parses).
std::string ErrorOf(const std::string& text) {
  return testing::InputErrorOf([&] { ParseRadarConfig(text, "radar.yaml"); });
}

const std::string kRadarConfigs = std::string(MILLIMAP_SOURCE_DIR) + "/configs/radar/";

// "profile.adc_samples", ...: the keys of maps, not of lists.
void KeysOfNode(const ConfigNode& node, const std::string& prefix, std::set<std::string>* keys) {
  for (const std::string& key : node.Keys()) {
    const ConfigNode child = node[key];
    if (child.IsMap()) {
      KeysOfNode(child, prefix + key + ".", keys);
    } else {
      keys->insert(prefix + key);
    }
  }
}

template <typename S>
void KeysOfTable(const FieldTable<S>& table, const std::string& prefix,
                 std::set<std::string>* keys) {
  for (const FieldEntry<S>& e : table) {
    if (e.section) {
      KeysOfTable(*e.section, prefix + e.key + ".", keys);
    } else {
      keys->insert(prefix + e.key);
    }
  }
}

// The keys of the radar YAML: RadarConfig's, the simulation: section's and the mount's.
std::set<std::string> TableKeys() {
  std::set<std::string> keys;
  KeysOfTable(RadarConfigFields(), "", &keys);
  KeysOfTable(RadarSimulatorFields(), "simulation.", &keys);
  return keys;
}

std::set<std::string> FileKeys(const std::string& name) {
  std::set<std::string> keys;
  KeysOfNode(ConfigNode::LoadFile(kRadarConfigs + name), "", &keys);
  keys.erase("mount.xyz_m");  // tools/config/mount_config.h
  keys.erase("mount.rpy_deg");
  return keys;
}

std::set<std::string> Without(std::set<std::string> keys, const std::string& prefix) {
  for (auto it = keys.begin(); it != keys.end();) {
    it = it->rfind(prefix, 0) == 0 ? keys.erase(it) : std::next(it);
  }
  return keys;
}

TEST(RadarConfigFields, Awr1443FileHasEveryKeyButTheOptionalOnes) {
  std::set<std::string> expected = Without(TableKeys(), "range_azimuth_image.");
  for (const char* list :
       {"tx_gain_error_db", "tx_phase_error_deg", "rx_gain_error_db", "rx_phase_error_deg"}) {
    ASSERT_EQ(expected.erase(std::string("antenna.") + list), 1u) << list;
  }
  EXPECT_EQ(FileKeys("awr1443.yaml"), expected);
  EXPECT_EQ(expected.size(), 49u + 16u);  // RadarConfig's but the optional, simulation:
}

TEST(RadarConfigFields, RadarhdFileKeysAreTableKeys) {
  const std::set<std::string> table = TableKeys();
  const std::set<std::string> file = FileKeys("radarhd.yaml");
  for (const std::string& key : file) EXPECT_TRUE(table.count(key)) << key;
  EXPECT_TRUE(file.count("range_azimuth_image.skipped_bins"));
}

TEST(RadarConfigFields, WriterWritesEveryKeyInUse) {
  RadarConfig c;
  c.antenna.tx_gain_error_db = {0, 1, -1};
  c.antenna.tx_phase_error_deg = {0, 10, -10};
  c.antenna.rx_gain_error_db = {0, 0.5, 1, 1.5};
  c.antenna.rx_phase_error_deg = {0, 5, 10, 15};
  c.range_azimuth_image.enabled = true;
  std::set<std::string> written;
  KeysOfNode(ConfigNode::FromString(RadarConfigToYaml(c), "written.yaml"), "", &written);
  std::set<std::string> table;
  KeysOfTable(RadarConfigFields(), "", &table);
  EXPECT_EQ(written, table);
  const RadarConfig back = ParseRadarConfig(RadarConfigToYaml(c), "written.yaml");
  EXPECT_EQ(back.antenna.rx_phase_error_deg, c.antenna.rx_phase_error_deg);
  EXPECT_TRUE(back.range_azimuth_image.enabled);
  EXPECT_EQ(RadarConfigToYaml(back), RadarConfigToYaml(c));
}

TEST(RadarConfigFields, CfarSectionsShareOneTable) {
  const FieldTable<RadarConfig>& table = RadarConfigFields();
  std::set<std::string> range, doppler, cfar;
  for (const FieldEntry<RadarConfig>& e : table) {
    if (e.key == "cfar_range") KeysOfTable(*e.section, "", &range);
    if (e.key == "cfar_doppler") KeysOfTable(*e.section, "", &doppler);
  }
  KeysOfTable(CfarConfigFields(), "", &cfar);
  EXPECT_EQ(range, cfar);
  EXPECT_EQ(doppler, cfar);
  EXPECT_EQ(cfar.size(), 8u);
}

TEST(RadarConfigFields, RuleErrorsNameTheKeyItsLineAndTheRule) {
  EXPECT_EQ(ErrorOf("sensor: x\nprofile:\n  start_frequency_ghz: 60\n"),
            "radar.yaml:3: key 'profile.start_frequency_ghz': must be in [76, 81) GHz");
  EXPECT_EQ(ErrorOf("cfar_doppler:\n  enabled: true\n  window: 0\n"),
            "radar.yaml:3: key 'cfar_doppler.window': must be >= 1 cell");
  EXPECT_EQ(ErrorOf("processing:\n  angle_fft_size: 48\n"),
            "radar.yaml:2: key 'processing.angle_fft_size': must be a power of two >= 8");
  EXPECT_EQ(ErrorOf("antenna:\n  rx_phase_error_deg: [0, 0, 400, 0]\n"),
            "radar.yaml:2: key 'antenna.rx_phase_error_deg': values must be in [-360, 360]");
  EXPECT_EQ(ErrorOf("channels:\n  rx_mask: 16\n"),
            "radar.yaml:2: key 'channels.rx_mask': must be in [1, 15] (enables 1 to 4 RX, bits "
            "0..3)");
  // The image's rules hold only when it is on.
  EXPECT_EQ(ErrorOf("range_azimuth_image:\n  magnitude_threshold: 2\n"), "");
  EXPECT_EQ(ErrorOf("range_azimuth_image:\n  enabled: true\n  magnitude_threshold: 2\n"),
            "radar.yaml:3: key 'range_azimuth_image.magnitude_threshold': must be in (0, 1)");
}

}  // namespace
}  // namespace millimap::config
