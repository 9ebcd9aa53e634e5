#include "tools/config/construction_config.h"

#include <set>
#include <sstream>
#include <vector>

#include "sim/materials/itu_material.h"
#include "tools/config/config_paths.h"
#include "tools/config/field_table_yaml.h"

namespace millimap::config {
namespace {

std::string Number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// The [min, max] band in GHz every material must be valid over.
std::pair<double, double> ParseBand(const ConfigNode& root) {
  const ConfigNode band = root["design_band_ghz"];
  const std::vector<double> values = band.As<std::vector<double>>();
  if (values.size() != 2 || !(values[0] > 0) || !(values[1] >= values[0])) {
    band.Fail("expected [min, max] in GHz with 0 < min <= max");
  }
  return {values[0], values[1]};
}

MaterialLayer ParseLayer(const ConfigNode& node, const std::pair<double, double>& band_ghz) {
  node.RequireMap();
  node.RejectUnknownKeys({"material", "thickness_mm"});
  MaterialLayer layer;
  const ConfigNode material = node["material"];
  layer.material = node.Require<std::string>("material");
  const ItuMaterial& m = RequireItuMaterial(layer.material, material.Where());
  RequireValidAt(m, band_ghz.first * 1e9, material.Where());
  RequireValidAt(m, band_ghz.second * 1e9, material.Where());
  const double thickness_mm = node.Require<double>("thickness_mm");
  if (!(thickness_mm > 0)) {
    node["thickness_mm"].Fail("expected a thickness > 0 mm, got " + Number(thickness_mm));
  }
  layer.thickness_m = thickness_mm * 1e-3;
  return layer;
}

// class and lidar: through ConstructionFields(), checked by LidarSurface::IsValid.
Construction ParseConstruction(const std::string& name, const ConfigNode& node,
                               const std::pair<double, double>& band_ghz) {
  node.RequireMap();
  Construction c;
  c.name = name;
  ReadFields(node, ConstructionFields(), &c, {"layers", "roughness_rms_mm"});

  node.RequireKey("layers");
  const ConfigNode layers = node["layers"];
  layers.RequireSequence();
  if (layers.size() == 0) layers.Fail("expected at least one layer");
  for (size_t i = 0; i < layers.size(); ++i) c.layers.push_back(ParseLayer(layers.At(i), band_ghz));

  std::string error;
  if (!c.lidar.IsValid(&error)) FailAtKey(node["lidar"], error);

  const double roughness_mm = node.Require<double>("roughness_rms_mm");
  if (!(roughness_mm >= 0)) {
    node["roughness_rms_mm"].Fail("expected an rms roughness >= 0 mm, got " +
                                  Number(roughness_mm));
  }
  c.roughness_rms_m = roughness_mm * 1e-3;
  return c;
}

}  // namespace

ConstructionLibrary ParseConstructionLibrary(const ConfigNode& root) {
  root.RequireMap();
  root.RejectUnknownKeys({"design_band_ghz", "constructions"});
  root.RequireKey("design_band_ghz");
  const std::pair<double, double> band_ghz = ParseBand(root);
  root.RequireKey("constructions");
  const ConfigNode constructions = root["constructions"];
  constructions.RequireMap();
  if (constructions.size() == 0) constructions.Fail("expected at least one construction");

  ConstructionLibrary library;
  std::set<std::string> seen;
  for (const std::string& name : constructions.Keys()) {
    const ConfigNode node = constructions[name];
    if (!seen.insert(name).second) node.Fail("construction defined twice");
    library.Add(ParseConstruction(name, node, band_ghz));
  }
  return library;
}

ConstructionLibrary LoadConstructionLibrary(const std::string& path) {
  return ParseConstructionLibrary(ConfigNode::LoadFile(path));
}

ConstructionLibrary LoadBundledConstructionLibrary() {
  return LoadConstructionLibrary(BundledConfig("constructions.yaml"));
}

ConstructionLibrary LoadConstructionLibraryOrBundled(const std::string& path) {
  return path.empty() ? LoadBundledConstructionLibrary() : LoadConstructionLibrary(path);
}

}  // namespace millimap::config
