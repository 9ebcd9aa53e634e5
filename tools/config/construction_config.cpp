#include "tools/config/construction_config.h"

#include <set>
#include <sstream>
#include <vector>

#include "sim/materials/itu_material.h"
#include "tools/config/config_paths.h"

namespace millimap::config {
namespace {

std::string KnownClasses() {
  std::string known;
  for (int i = 0; i < kNumSemanticClasses; ++i) {
    known += (known.empty() ? "" : ", ") + std::string(ToString(static_cast<SemanticClass>(i)));
  }
  return known;
}

std::string Number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// A fraction in [0, 1] at `key` of `node`, or `fallback` when the key is absent.
double FractionAt(const ConfigNode& node, const std::string& key, double fallback) {
  const double value = node.Get<double>(key, fallback);
  if (!(value >= 0.0 && value <= 1.0)) {
    node[key].Fail("expected a fraction in [0, 1], got " + Number(value));
  }
  return value;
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

Construction ParseConstruction(const std::string& name, const ConfigNode& node,
                               const std::pair<double, double>& band_ghz) {
  node.RequireMap();
  node.RejectUnknownKeys({"class", "layers", "lidar", "roughness_rms_mm"});
  Construction c;
  c.name = name;

  const std::string class_name = node.Require<std::string>("class");
  const std::optional<SemanticClass> semantic_class = ParseSemanticClass(class_name);
  if (!semantic_class) {
    node["class"].Fail("unknown semantic class '" + class_name + "' (known: " + KnownClasses() +
                       ")");
  }
  c.semantic_class = *semantic_class;

  node.RequireKey("layers");
  const ConfigNode layers = node["layers"];
  layers.RequireSequence();
  if (layers.size() == 0) layers.Fail("expected at least one layer");
  for (size_t i = 0; i < layers.size(); ++i) c.layers.push_back(ParseLayer(layers.At(i), band_ghz));

  node.RequireKey("lidar");
  const ConfigNode lidar = node["lidar"];
  lidar.RequireMap();
  lidar.RejectUnknownKeys({"reflectance", "transmittance"});
  lidar.RequireKey("reflectance");
  c.lidar.reflectance = FractionAt(lidar, "reflectance", c.lidar.reflectance);
  c.lidar.transmittance = FractionAt(lidar, "transmittance", 0.0);
  if (c.lidar.reflectance + c.lidar.transmittance > 1.0) {
    lidar.Fail("reflectance + transmittance = " +
               Number(c.lidar.reflectance + c.lidar.transmittance) +
               " exceeds 1 (energy conservation)");
  }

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
