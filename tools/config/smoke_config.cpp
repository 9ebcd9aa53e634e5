#include "tools/config/smoke_config.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "sim/core/error.h"
#include "tools/config/field_table_yaml.h"

namespace millimap::config {
namespace {

// The values only: SmokeOptions::IsValid checks them (Validate below).
SmokeDensity ParseDensity(const ConfigNode& node) {
  node.RequireMap();
  node.RejectUnknownKeys({"visibility_m", "soot_density_g_m3", "mass_extinction_m2_per_g"});
  SmokeDensity d;
  if (node.Has("visibility_m")) d.visibility_m = node["visibility_m"].As<double>();
  if (node.Has("soot_density_g_m3")) d.soot_density_g_m3 = node["soot_density_g_m3"].As<double>();
  d.mass_extinction_m2_per_g = node.Get("mass_extinction_m2_per_g", d.mass_extinction_m2_per_g);
  return d;
}

Eigen::Vector3d ParseVector3(const ConfigNode& node) {
  const std::vector<double> v = node.As<std::vector<double>>();
  if (v.size() != 3) node.Fail("expected three numbers [x, y, z]");
  return {v[0], v[1], v[2]};
}

// Throws InputError naming the file, line and key when `options` are invalid.
void Validate(const SmokeOptions& options, const ConfigNode& root) {
  std::string error;
  if (!options.IsValid(&error)) FailAtKey(root, error);
}

}  // namespace

SmokeOptions ParseSmokeConfig(const ConfigNode& root) {
  root.RequireMap();
  root.RejectUnknownKeys({"kind", "density", "boxes", "hot_layer"});
  SmokeOptions options;
  const std::string kind = root.Require<std::string>("kind");
  if (kind == "clear") {
    options.kind = SmokeOptions::Kind::kClear;
  } else if (kind == "uniform") {
    options.kind = SmokeOptions::Kind::kUniform;
    root.RequireKey("density");
    options.uniform = ParseDensity(root["density"]);
  } else if (kind == "boxes") {
    options.kind = SmokeOptions::Kind::kBoxes;
    root.RequireKey("boxes");
    const ConfigNode boxes = root["boxes"];
    boxes.RequireSequence();
    for (size_t i = 0; i < boxes.size(); ++i) {
      const ConfigNode b = boxes.At(i);
      b.RequireMap();
      b.RejectUnknownKeys({"center", "size", "density"});
      SmokeBoxOptions box;
      box.center = ParseVector3(b["center"]);
      box.size = ParseVector3(b["size"]);
      b.RequireKey("density");
      box.density = ParseDensity(b["density"]);
      options.boxes.push_back(box);
    }
  } else if (kind == "hot_layer") {
    options.kind = SmokeOptions::Kind::kHotLayer;
    root.RequireKey("hot_layer");
    const ConfigNode h = root["hot_layer"];
    h.RequireMap();
    h.RejectUnknownKeys(
        {"density", "initial_height_m", "descent_rate_m_per_s", "min_height_m", "transition_m"});
    HotLayerOptions& o = options.hot_layer;
    h.RequireKey("density");
    o.density = ParseDensity(h["density"]);
    o.initial_height_m = h.Require<double>("initial_height_m");
    o.descent_rate_m_per_s = h.Get("descent_rate_m_per_s", o.descent_rate_m_per_s);
    o.min_height_m = h.Get("min_height_m", std::min(o.min_height_m, o.initial_height_m));
    o.transition_m = h.Get("transition_m", o.transition_m);
  } else {
    root["kind"].Fail("expected clear, uniform, boxes or hot_layer, got '" + kind + "'");
  }
  Validate(options, root);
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
