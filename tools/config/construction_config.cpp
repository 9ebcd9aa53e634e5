#include "tools/config/construction_config.h"

#include <set>
#include <sstream>
#include <vector>

#include "sim/core/number_text.h"
#include "sim/materials/itu_material.h"
#include "sim/scene/io/scene_loader.h"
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

// A layer's material, checked against ITU-R P.2040 over the design band.
std::string ParseMaterial(const ConfigNode& node, const std::pair<double, double>& band_ghz) {
  const ConfigNode material = node["material"];
  const std::string name = node.Require<std::string>("material");
  const ItuMaterial& m = RequireItuMaterial(name, material.Where());
  RequireValidAt(m, band_ghz.first * 1e9, material.Where());
  RequireValidAt(m, band_ghz.second * 1e9, material.Where());
  return name;
}

double ThicknessMetres(const ConfigNode& node, double mm) {
  if (!(mm > 0)) node.Fail("expected a thickness > 0 mm, got " + Number(mm));
  return mm * 1e-3;
}

MaterialLayer ParseLayer(const ConfigNode& node, const std::pair<double, double>& band_ghz) {
  node.RequireMap();
  node.RejectUnknownKeys({"material", "thickness_mm"});
  MaterialLayer layer;
  layer.material = ParseMaterial(node, band_ghz);
  node.RequireKey("thickness_mm");
  layer.thickness_m = ThicknessMetres(node["thickness_mm"], node.Require<double>("thickness_mm"));
  return layer;
}

// A spread's layer: thickness_mm a number or [min, max], or thickness_choices_mm a list.
LayerRange ParseLayerRange(const ConfigNode& node, const std::pair<double, double>& band_ghz) {
  node.RequireMap();
  node.RejectUnknownKeys({"material", "thickness_mm", "thickness_choices_mm"});
  LayerRange range;
  range.material = ParseMaterial(node, band_ghz);
  if (node.Has("thickness_choices_mm") == node.Has("thickness_mm")) {
    node.Fail("expected one of thickness_mm (a number or [min, max]) and thickness_choices_mm");
  }
  if (node.Has("thickness_choices_mm")) {
    const ConfigNode choices = node["thickness_choices_mm"];
    for (const double mm : choices.As<std::vector<double>>()) {
      range.choices_m.push_back(ThicknessMetres(choices, mm));
    }
    if (range.choices_m.empty()) choices.Fail("expected at least one thickness");
    return range;
  }
  const ConfigNode thickness = node["thickness_mm"];
  if (thickness.IsScalar()) {
    range.min_m = range.max_m = ThicknessMetres(thickness, node.Require<double>("thickness_mm"));
    return range;
  }
  const std::vector<double> bounds = thickness.As<std::vector<double>>();
  if (bounds.size() != 2) thickness.Fail("expected [min, max] in mm");
  range.min_m = ThicknessMetres(thickness, bounds[0]);
  range.max_m = ThicknessMetres(thickness, bounds[1]);
  if (!(range.max_m >= range.min_m)) thickness.Fail("expected min <= max");
  return range;
}

// spread: a list of build-ups, each {layers: [...]} (sim/scene/model/construction_spread.h).
ConstructionSpread ParseSpread(const ConfigNode& node, const std::pair<double, double>& band_ghz) {
  node.RequireSequence();
  if (node.size() == 0) node.Fail("expected at least one build-up");
  ConstructionSpread spread;
  for (size_t i = 0; i < node.size(); ++i) {
    const ConfigNode build_up = node.At(i);
    build_up.RequireMap();
    build_up.RejectUnknownKeys({"layers"});
    build_up.RequireKey("layers");
    const ConfigNode layers = build_up["layers"];
    layers.RequireSequence();
    if (layers.size() == 0) layers.Fail("expected at least one layer");
    BuildUpRange range;
    for (size_t j = 0; j < layers.size(); ++j) {
      range.layers.push_back(ParseLayerRange(layers.At(j), band_ghz));
    }
    spread.build_ups.push_back(std::move(range));
  }
  return spread;
}

// class and lidar: through ConstructionFields(), checked by LidarSurface::IsValid.
Construction ParseConstruction(const std::string& name, const ConfigNode& node,
                               const std::pair<double, double>& band_ghz) {
  node.RequireMap();
  Construction c;
  c.name = name;
  ReadFields(node, ConstructionFields(), &c, {"layers", "roughness_rms_mm", "spread"});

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
  library.band_min_ghz = band_ghz.first;
  library.band_max_ghz = band_ghz.second;
  std::set<std::string> seen;
  for (const std::string& name : constructions.Keys()) {
    const ConfigNode node = constructions[name];
    if (!seen.insert(name).second) node.Fail("construction defined twice");
    library.Add(ParseConstruction(name, node, band_ghz));
    if (node.Has("spread")) library.SetSpread(name, ParseSpread(node["spread"], band_ghz));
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

ConstructionLibrary LoadSceneConstructionLibrary(const std::string& scene_path,
                                                 const std::string& path) {
  if (!path.empty()) return LoadConstructionLibrary(path);
  const std::string own = SceneConstructionsFile(scene_path);
  return own.empty() ? LoadBundledConstructionLibrary() : LoadConstructionLibrary(own);
}

std::string ConstructionLibraryToYaml(const ConstructionLibrary& library) {
  std::ostringstream s;
  s << "# millimap construction library (keys: configs/constructions.yaml's header).\n"
    << "design_band_ghz: [" << FormatNumber(library.band_min_ghz) << ", "
    << FormatNumber(library.band_max_ghz) << "]\n"
    << "constructions:\n";
  for (const std::string& name : library.Names()) {
    const Construction& c = *library.Find(name);
    s << "  " << name << ":\n    class: " << ToString(c.semantic_class) << "\n    layers:\n";
    for (const MaterialLayer& layer : c.layers) {
      s << "      - {material: " << layer.material
        << ", thickness_mm: " << FormatNumber(layer.thickness_m * 1e3) << "}\n";
    }
    s << "    lidar: {reflectance: " << FormatNumber(c.lidar.reflectance)
      << ", transmittance: " << FormatNumber(c.lidar.transmittance) << "}\n"
      << "    roughness_rms_mm: " << FormatNumber(c.roughness_rms_m * 1e3) << "\n";
  }
  return s.str();
}

}  // namespace millimap::config
