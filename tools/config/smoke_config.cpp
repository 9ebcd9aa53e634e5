#include "tools/config/smoke_config.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "sim/core/error.h"
#include "tools/config/field_table_yaml.h"

namespace millimap::config {

// The tables are in sim/smoke/smoke_options.cpp; SmokeOptions::IsValid checks their rules.
SmokeOptions ParseSmokeConfig(const ConfigNode& root) {
  root.RequireMap();
  SmokeOptions options;
  ReadFields(root, SmokeFields(), &options, {"boxes"});
  if (root.Has("boxes")) {
    const ConfigNode boxes = root["boxes"];
    boxes.RequireSequence();
    for (size_t i = 0; i < boxes.size(); ++i) {
      SmokeBoxOptions box;
      boxes.At(i).RequireMap();
      ReadFields(boxes.At(i), SmokeBoxFields(), &box);
      options.boxes.push_back(box);
    }
  }
  std::string error;
  if (!options.IsValid(&error)) FailAtKey(root, error);
  return options;
}

SmokeOptions LoadSmokeConfig(const std::string& path) {
  return ParseSmokeConfig(ConfigNode::LoadFile(path));
}

SmokeOptions ParseSmokeSpec(const std::string& spec) {
  const std::string where = "smoke '" + spec + "'";
  SmokeOptions options;
  if (spec == "clear" || spec == "none") return options;
  options.kind = SmokeOptions::Kind::kUniform;
  std::stringstream items(spec);
  std::string item;
  while (std::getline(items, item, ',')) {
    const size_t eq = item.find('=');
    const std::string key = item.substr(0, eq);
    if (eq == std::string::npos) {
      ThrowInputError(where,
                      "expected key=value items (visibility=<m>, soot=<g/m^3>, "
                      "mass_extinction=<m^2/g>) or 'clear', got '" +
                          item + "'");
    }
    const std::string text = item.substr(eq + 1);
    double value = 0;
    size_t used = 0;
    try {
      value = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(value)) {
      ThrowInputError(where + ": key '" + key + "'", "expected a number, got '" + text + "'");
    }
    if (key == "visibility") {
      if (!(value > 0))
        ThrowInputError(where + ": key 'visibility'", "expected a visibility > 0 m");
      options.uniform.visibility_m = value;
    } else if (key == "soot") {
      if (!(value >= 0)) ThrowInputError(where + ": key 'soot'", "expected a density >= 0 g/m^3");
      options.uniform.soot_density_g_m3 = value;
    } else if (key == "mass_extinction") {
      if (!(value > 0)) {
        ThrowInputError(where + ": key 'mass_extinction'", "expected a value > 0 m^2/g");
      }
      options.uniform.mass_extinction_m2_per_g = value;
    } else {
      ThrowInputError(where + ": key '" + key + "'",
                      "unknown key (known: visibility, soot, mass_extinction)");
    }
  }
  std::string error;
  if (!options.IsValid(&error)) {
    ThrowInputError(where, "give exactly one of visibility=<m> or soot=<g/m^3>");
  }
  return options;
}

SmokeOptions LoadSmokeSpecOrConfig(const std::string& spec) {
  auto ends_with = [&](const std::string& suffix) {
    return spec.size() >= suffix.size() &&
           spec.compare(spec.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return (ends_with(".yaml") || ends_with(".yml")) ? LoadSmokeConfig(spec) : ParseSmokeSpec(spec);
}

}  // namespace millimap::config
