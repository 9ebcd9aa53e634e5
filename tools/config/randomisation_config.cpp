#include "tools/config/randomisation_config.h"

#include <string>
#include <utility>
#include <vector>

#include "sim/core/error.h"

namespace millimap::config {

RigRandomisationOptions ParseRigRandomisation(const ConfigNode& root) {
  root.RequireMap();
  RigRandomisationOptions o;
  const std::pair<const char*, DrawRange*> keys[] = {
      {"radar_height_m", &o.radar_height_m},
      {"radar_pitch_deg", &o.radar_pitch_deg},
      {"chain_gain_error_db", &o.chain_gain_error_db},
      {"chain_phase_error_deg", &o.chain_phase_error_deg},
      {"noise_figure_db", &o.noise_figure_db},
      {"roughness_scale", &o.roughness_scale},
      {"diffuse_lobe_alpha", &o.diffuse_lobe_alpha}};
  std::vector<std::string> known;
  for (const auto& entry : keys) known.push_back(entry.first);
  root.RejectUnknownKeys(known);
  for (const auto& [key, range] : keys) {
    if (!root.Has(key)) continue;
    const std::vector<double> v = root[key].As<std::vector<double>>();
    if (v.size() != 2) root[key].Fail("expected a range [lo, hi]");
    *range = DrawRange{v[0], v[1]};
  }
  std::string error;
  if (!o.IsValid(&error)) {
    const size_t open = error.find('\''), close = error.find('\'', open + 1);
    const std::string key = error.substr(open + 1, close - open - 1);
    if (root.Has(key)) root[key].Fail(error.substr(close + 3));
    ThrowInputError(root.file(), error);
  }
  return o;
}

RigRandomisationOptions LoadRigRandomisation(const std::string& path) {
  return ParseRigRandomisation(ConfigNode::LoadFile(path));
}

}  // namespace millimap::config
