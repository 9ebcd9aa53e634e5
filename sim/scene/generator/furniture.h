#pragma once
// Clutter in rooms: boxes (desks, shelves, cabinets, crates) set against the walls, clear of
// doorways and of each other, so that a room's free floor stays one connected piece.

#include <string>
#include <vector>

#include "sim/core/random.h"
#include "sim/scene/generator/plan_builder.h"

namespace millimap {

// One kind of furniture, with its size ranges (cm) and construction.
struct FurnitureKind {
  int min_length_cm = 100, max_length_cm = 160;  // along the wall
  int min_depth_cm = 50, max_depth_cm = 80;      // out from the wall
  int min_height_cm = 70, max_height_cm = 80;
  std::string construction = "chipboard_furniture";
};

struct FurnitureStyle {
  int min_items = 1;  // per room; fewer when no free spot is left
  int max_items = 3;
  std::vector<FurnitureKind> kinds;  // drawn uniformly
  int clearance_cm = 50;             // free floor kept between two items, and around pillars
  int door_clearance_cm = 110;       // free floor kept in front of and behind each doorway
};

// Objects that no surface classifier trains on (class other, configs/constructions.yaml):
// tables, chairs, sofas, washbasins and fridges, `min_items` to `max_items` a room, sized as
// common furniture (cm: table 120-180 x 70-90 x 72-76, chair 42-50 square x 80-95, sofa
// 150-210 x 80-95 x 75-90, pedestal basin 50-60 x 40-48 x 82-88, fridge 55-60 x 60-65 x
// 85-185).
FurnitureStyle OutOfSetFurniture(int min_items, int max_items);

// Puts boxes into room `room` of the builder's layout (some or none when it is too full).
void PlaceFurniture(PlanBuilder& builder, int room, const FurnitureStyle& style, Random& rng);

}  // namespace millimap
