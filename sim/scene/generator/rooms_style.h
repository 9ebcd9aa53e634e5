#pragma once
// The "rooms" style: a smaller block of about 200 m^2 a floor, cut into rooms and suites off a
// narrow corridor spine that runs from end wall to end wall, with one branch corridor to a long
// wall on some floors (a T) or one to each (a cross). Rooms along the corridor have their doors
// on it; deeper plots are split into suites whose inner rooms open off the outer ones. Stud or
// block walls, wood doors, single rooms' windows, and clutter (desks, shelves, cabinets, crates).
// The footprint and the corridor width are the building's; the rest differs per floor.

#include <cstdint>

#include "sim/scene/generator/floor_layout.h"
#include "sim/scene/generator/generator_draws.h"

namespace millimap {

// What all floors of one rooms building share, drawn from Random(seed, 0).
struct RoomsBuilding {
  int outer_wall_cm = 25;  // concrete_block_plaster
  CmRect interior;         // the outer wall's centre line
  int corridor_cm = 120;   // corridor width
  int ceiling_cm = 260;
  double p_window = 0.7;  // probability that a room with an outer wall gets a window
  DoorStyle doors;
  GlazingStyle windows;
};

RoomsBuilding DrawRoomsBuilding(uint64_t seed);

// Floor `level` (its interior drawn from Random(seed, 1 + level)).
GeneratedFloor GenerateRoomsFloor(const RoomsBuilding& building, uint64_t seed, int level);

}  // namespace millimap
