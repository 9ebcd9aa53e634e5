#include "sim/scene/generator/building_constructions.h"

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "sim/core/error.h"

namespace millimap {

Construction DrawConstruction(const Construction& base, const ConstructionSpread& spread,
                              const std::string& name, Random* random) {
  Construction drawn = base;
  drawn.name = name;
  drawn.layers.clear();
  const int n = static_cast<int>(spread.build_ups.size());
  const BuildUpRange& build_up =
      spread.build_ups[static_cast<size_t>(random->UniformInt(0, n - 1))];
  for (const LayerRange& range : build_up.layers) {
    MaterialLayer layer;
    layer.material = range.material;
    if (!range.choices_m.empty()) {
      const int k = static_cast<int>(range.choices_m.size());
      layer.thickness_m = range.choices_m[static_cast<size_t>(random->UniformInt(0, k - 1))];
    } else {
      layer.thickness_m =
          range.max_m > range.min_m ? random->Uniform(range.min_m, range.max_m) : range.min_m;
    }
    layer.thickness_m = std::round(layer.thickness_m * 1e4) / 1e4;  // to 0.1 mm, as specified
    drawn.layers.push_back(layer);
  }
  return drawn;
}

std::vector<Construction> DrawBuildingConstructions(const ConstructionLibrary& library,
                                                    int variants, uint64_t seed,
                                                    std::vector<FloorPlan>* floors) {
  RequireInput(variants >= 1, "construction variants", "expected at least 1");
  // Every construction the floors name, in name order, so the draws do not depend on the order
  // the elements come in.
  std::set<std::string> used;
  for (const FloorPlan& plan : *floors) {
    for (const Wall& w : plan.walls) used.insert(w.construction);
    for (const Opening& o : plan.openings) used.insert(o.construction);
    for (const FloorObject& o : plan.objects) used.insert(o.construction);
  }
  Random random(seed, kBuildingConstructionStream);
  std::vector<Construction> drawn;
  std::map<std::string, std::vector<std::string>> names;  // construction -> its variants
  for (const std::string& name : used) {
    const Construction& base = library.Require(name, "generated building");
    const ConstructionSpread* spread = library.FindSpread(name);
    if (spread == nullptr || spread->build_ups.empty()) continue;
    for (int k = 1; k <= variants; ++k) {
      drawn.push_back(DrawConstruction(base, *spread, name + "_d" + std::to_string(k), &random));
      names[name].push_back(drawn.back().name);
    }
  }
  // Each element picks one of its construction's variants, in plan order.
  const auto assign = [&](std::string* construction) {
    const auto it = names.find(*construction);
    if (it == names.end()) return;
    *construction = it->second[static_cast<size_t>(random.UniformInt(0, variants - 1))];
  };
  for (FloorPlan& plan : *floors) {
    for (Wall& w : plan.walls) assign(&w.construction);
    for (Opening& o : plan.openings) assign(&o.construction);
    for (FloorObject& o : plan.objects) assign(&o.construction);
  }
  return drawn;
}

}  // namespace millimap
