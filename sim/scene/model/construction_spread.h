#pragma once
// The spread of a construction: the build-ups that building standards and manufacturers allow
// for it (configs/constructions.yaml, key `spread`), each layer's thickness a range or a set of
// nominal sizes. A generated building draws its own variants from it
// (sim/scene/generator/building_constructions.h), so that its walls, doors and panes are not all
// the same few stacks.

#include <string>
#include <vector>

namespace millimap {

struct LayerRange {
  std::string material;           // as MaterialLayer::material
  double min_m = 0, max_m = 0;    // thickness drawn uniformly in [min, max] (min == max: fixed)
  std::vector<double> choices_m;  // or, when not empty, one of these nominal thicknesses
};

struct BuildUpRange {
  std::vector<LayerRange> layers;  // front to back
};

struct ConstructionSpread {
  std::vector<BuildUpRange> build_ups;  // one drawn uniformly
};

}  // namespace millimap
