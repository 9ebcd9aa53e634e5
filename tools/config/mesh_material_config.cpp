#include "tools/config/mesh_material_config.h"

namespace millimap::config {

MeshMaterialTable ParseMeshMaterialTable(const ConfigNode& node) {
  node.RequireMap();
  node.RejectUnknownKeys({"default", "rules"});
  MeshMaterialTable table;
  table.default_construction = node.Get<std::string>("default", "");
  if (node.Has("default") && table.default_construction.empty()) {
    node["default"].Fail("expected a construction name, got an empty string");
  }
  if (node.Has("rules")) {
    const ConfigNode rules = node["rules"];
    rules.RequireSequence();
    for (size_t i = 0; i < rules.size(); ++i) {
      const ConfigNode rule = rules.At(i);
      rule.RequireMap();
      rule.RejectUnknownKeys({"pattern", "construction"});
      MeshMaterialRule parsed;
      parsed.pattern = rule.Require<std::string>("pattern");
      parsed.construction = rule.Require<std::string>("construction");
      if (parsed.pattern.empty()) rule["pattern"].Fail("expected a glob pattern, got ''");
      if (parsed.construction.empty()) {
        rule["construction"].Fail("expected a construction name, got ''");
      }
      table.rules.push_back(std::move(parsed));
    }
  }
  if (table.rules.empty() && table.default_construction.empty()) {
    node.Fail("expected 'rules', 'default' or both");
  }
  return table;
}

MeshMaterialTable LoadMeshMaterialTable(const std::string& path) {
  return ParseMeshMaterialTable(ConfigNode::LoadFile(path));
}

}  // namespace millimap::config
