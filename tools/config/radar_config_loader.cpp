#include "tools/config/radar_config_loader.h"

#include <sstream>
#include <vector>

#include "sim/radar/config/radar_config_fields.h"
#include "tools/config/field_table_yaml.h"
#include "tools/config/mount_config.h"

namespace millimap::config {

RadarConfig ParseRadarConfig(const ConfigNode& root) {
  RadarConfig c;
  // mount: and simulation: are read by ParseRadarExtrinsic and ParseRadarSimulatorOptions.
  ReadFields(root, RadarConfigFields(), &c, {"mount", "simulation"});
  std::string error;
  if (!c.IsValid(&error)) FailAtKey(root, error);
  return c;
}

RadarConfig ParseRadarConfig(const std::string& text, const std::string& name) {
  return ParseRadarConfig(ConfigNode::FromString(text, name));
}

RadarConfig LoadRadarConfig(const std::string& path) {
  return ParseRadarConfig(ConfigNode::LoadFile(path));
}

std::optional<SensorExtrinsic> ParseRadarExtrinsic(const ConfigNode& root) {
  if (root.IsNull() || !root.Has("mount")) return std::nullopt;
  return SensorExtrinsic::FromIsometry(ParseMount(root["mount"]));
}

std::optional<SensorExtrinsic> LoadRadarExtrinsic(const std::string& path) {
  return ParseRadarExtrinsic(ConfigNode::LoadFile(path));
}

RadarSimulatorOptions ParseRadarSimulatorOptions(const ConfigNode& root) {
  RadarSimulatorOptions o;
  if (root.IsNull()) return o;
  root.RequireMap();
  const ConfigNode n = root["simulation"];
  ReadFields(n, RadarSimulatorFields(), &o);
  std::string error;
  if (!o.IsValid(&error)) FailAtKey(n, error);
  return o;
}

RadarSimulatorOptions LoadRadarSimulatorOptions(const std::string& path) {
  return ParseRadarSimulatorOptions(ConfigNode::LoadFile(path));
}

std::string RadarConfigToYaml(const RadarConfig& c) {
  std::ostringstream s;
  s << "# FMCW radar configuration (millimap RadarConfig). Sections mirror the TI mmWave SDK CLI\n"
    << "# commands; antenna, link and processing are what the simulation adds.\n";
  WriteFields(s, RadarConfigFields(), c);
  return s.str();
}

}  // namespace millimap::config
