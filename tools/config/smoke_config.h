#pragma once
// Smoke scenarios from YAML (configs/smoke/*.yaml) or from the bare command-line form
// ("clear", "visibility=2", "soot=0.1,mass_extinction=8.7") into SmokeOptions.

#include <string>

#include "sim/core/config_node.h"
#include "sim/smoke/smoke_options.h"

namespace millimap::config {

// Parses a smoke config file; errors name the file, line and key.
SmokeOptions LoadSmokeConfig(const std::string& path);
// Parses a smoke config already loaded (root of the document).
SmokeOptions ParseSmokeConfig(const ConfigNode& root);
// The bare form: "clear" | "visibility=<m>" | "soot=<g/m^3>[,mass_extinction=<m^2/g>]", uniform
// smoke. Errors name the key and quote the spec.
SmokeOptions ParseSmokeSpec(const std::string& spec);
// A file when `spec` ends in .yaml/.yml, else the bare form.
SmokeOptions LoadSmokeSpecOrConfig(const std::string& spec);

}  // namespace millimap::config
