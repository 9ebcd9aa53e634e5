#include "tools/config/smoke_config.h"

#include <optional>
#include <sstream>
#include <vector>

#include "sim/core/error.h"
#include "sim/core/number_text.h"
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

namespace {

// The keys of a --smoke spec and the density members they set; the values' rules are the
// density table's (sim/smoke/smoke_options.cpp), checked by SmokeOptions::IsValid.
struct SpecKey {
  const char* key;
  const char* member;  // its key in a smoke config's density: map
  void (*set)(SmokeDensity*, double);
};
const SpecKey kSpecKeys[] = {
    {"visibility", "visibility_m", [](SmokeDensity* d, double v) { d->visibility_m = v; }},
    {"soot", "soot_density_g_m3", [](SmokeDensity* d, double v) { d->soot_density_g_m3 = v; }},
    {"mass_extinction", "mass_extinction_m2_per_g",
     [](SmokeDensity* d, double v) { d->mass_extinction_m2_per_g = v; }},
};

}  // namespace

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
    const std::optional<double> value = ParseNumber(text);
    if (!value) {
      ThrowInputError(where + ": key '" + key + "'", "expected a number, got '" + text + "'");
    }
    const SpecKey* known = nullptr;
    for (const SpecKey& k : kSpecKeys) known = key == k.key ? &k : known;
    if (known == nullptr) {
      ThrowInputError(where + ": key '" + key + "'",
                      "unknown key (known: visibility, soot, mass_extinction)");
    }
    known->set(&options.uniform, *value);
  }
  std::string error;
  if (!options.IsValid(&error)) {
    // "density.visibility_m: must be > 0 m" names the spec's key.
    for (const SpecKey& k : kSpecKeys) {
      const std::string prefix = std::string("density.") + k.member + ": ";
      if (error.rfind(prefix, 0) == 0) {
        ThrowInputError(where + ": key '" + k.key + "'", error.substr(prefix.size()));
      }
    }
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
