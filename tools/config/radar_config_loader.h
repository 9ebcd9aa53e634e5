#pragma once
// RadarConfig from YAML (configs/radar/awr1443.yaml is the bundled, commented example), and back.
// Every key is optional and defaults to the RadarConfig member; unknown keys are errors. Errors
// are InputErrors "file:line: key 'a.b': what", also for the checks of RadarConfig::IsValid.

#include <optional>
#include <string>
#include <vector>

#include "sim/core/config_node.h"
#include "sim/radar/config/radar_config.h"
#include "sim/radar/radar_simulator.h"
#include "sim/recording/sensor_extrinsic.h"

namespace millimap::config {

RadarConfig LoadRadarConfig(const std::string& path);
// Parses YAML text; `name` stands for the file in errors.
RadarConfig ParseRadarConfig(const std::string& text, const std::string& name);
RadarConfig ParseRadarConfig(const ConfigNode& root);

// The radar's pose in the body frame from the optional `mount` section (tools/config/
// mount_config.h); nullopt without one.
std::optional<SensorExtrinsic> LoadRadarExtrinsic(const std::string& path);
std::optional<SensorExtrinsic> ParseRadarExtrinsic(const ConfigNode& root);

// The simulator's own settings, from the optional `simulation` section of the same file (the
// ray tracer's beam, bounces and scattering switches, and the ghost-label distance); defaults
// where absent. These are accuracy and speed settings of the simulation, not board parameters.
RadarSimulatorOptions LoadRadarSimulatorOptions(const std::string& path);
RadarSimulatorOptions ParseRadarSimulatorOptions(const ConfigNode& root);

// The YAML form of `config`, every key commented (unit, the TI field it mirrors); parsing it
// gives `config` back.
std::string RadarConfigToYaml(const RadarConfig& config);

}  // namespace millimap::config
