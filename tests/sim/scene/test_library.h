#pragma once
// A construction library built in code for the scene tests (configs/constructions.yaml has its
// own loader and tests): every name the shipped scenes use, with plausible layers.

#include <string>

#include "sim/scene/model/construction.h"

namespace millimap::testing {

inline Construction MakeConstruction(const std::string& name, SemanticClass c,
                                     const std::string& material, double thickness) {
  Construction k;
  k.name = name;
  k.semantic_class = c;
  k.layers = {{material, thickness}};
  return k;
}

inline ConstructionLibrary TestLibrary() {
  ConstructionLibrary lib;
  const SemanticClass wall = SemanticClass::kWall, door = SemanticClass::kDoor,
                      glass = SemanticClass::kGlass, lift = SemanticClass::kLift,
                      other = SemanticClass::kOther;
  lib.Add(MakeConstruction("stud_wall", wall, "plasterboard", 0.1));
  lib.Add(MakeConstruction("concrete_block_plaster", wall, "concrete", 0.2));
  lib.Add(MakeConstruction("concrete_wall", wall, "concrete", 0.2));
  lib.Add(MakeConstruction("hollow_wood_door", door, "wood", 0.04));
  lib.Add(MakeConstruction("solid_wood_door", door, "wood", 0.05));
  lib.Add(MakeConstruction("glass_6mm", glass, "glass", 0.006));
  lib.Add(MakeConstruction("double_glazing", glass, "glass", 0.024));
  lib.Add(MakeConstruction("glass_handrail", glass, "glass", 0.012));
  lib.Add(MakeConstruction("steel_lift_door", lift, "metal", 0.05));
  lib.Add(MakeConstruction("concrete_slab", other, "concrete", 0.2));
  lib.Add(MakeConstruction("concrete_pillar", wall, "concrete", 0.4));
  lib.Add(MakeConstruction("chipboard_furniture", other, "chipboard", 0.02));
  lib.Add(MakeConstruction("metal_cabinet", other, "metal", 0.002));
  // The generator's further variants (office fire doors, the rooms style's own constructions)
  // and its out-of-set objects.
  lib.Add(MakeConstruction("fire_door_fd60", door, "chipboard", 0.054));
  lib.Add(MakeConstruction("timber_stud_wall", wall, "plasterboard", 0.125));
  lib.Add(MakeConstruction("block_wall_wet_plaster", wall, "concrete", 0.17));
  lib.Add(MakeConstruction("cavity_block_wall", wall, "concrete", 0.25));
  lib.Add(MakeConstruction("hollow_panel_door", door, "wood", 0.035));
  lib.Add(MakeConstruction("solid_pine_door", door, "wood", 0.035));
  lib.Add(MakeConstruction("fire_door_fd30", door, "chipboard", 0.044));
  lib.Add(MakeConstruction("glass_4mm", glass, "glass", 0.004));
  lib.Add(MakeConstruction("double_glazing_4_16_4", glass, "glass", 0.024));
  lib.Add(MakeConstruction("painted_steel_lift_door", lift, "metal", 0.0012));
  lib.Add(MakeConstruction("wood_table", other, "wood", 0.028));
  lib.Add(MakeConstruction("wood_chair", other, "wood", 0.015));
  lib.Add(MakeConstruction("upholstered_sofa", other, "chipboard", 0.018));
  lib.Add(MakeConstruction("ceramic_basin", other, "glass", 0.009));
  lib.Add(MakeConstruction("fridge", other, "metal", 0.0006));
  return lib;
}

inline std::string CorridorPath() {
  return std::string(MILLIMAP_SOURCE_DIR) + "/scenes/corridor.yaml";
}

}  // namespace millimap::testing
