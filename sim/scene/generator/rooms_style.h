#pragma once
// The "rooms" style: a smaller block of about 200 m^2 a floor, cut into rooms and suites off a
// corridor spine that runs from end wall to end wall, with one branch corridor to a long
// wall on some floors (a T) or one to each (a cross). Rooms along the corridor have their doors
// on it; deeper plots are split into suites whose inner rooms open off the outer ones. Stud or
// block walls, wood doors, single rooms' windows (some of them full-height French windows),
// glazed sidelights beside some doors, one lift at the west end of the spine, and clutter
// (desks, shelves, cabinets, crates, and tables, chairs, sofas, basins, fridges). Its
// constructions are its own variants (configs/constructions.yaml: timber studs, wet-plastered
// block, cavity outer walls, 35 mm doors, FD30 fire doors, 4 mm glass, 4-16-4 units, painted
// steel lift doors). The footprint, the corridor width and the lift are the building's; the
// rest differs per floor.

#include <cstdint>

#include "sim/scene/generator/floor_layout.h"
#include "sim/scene/generator/generator_draws.h"

namespace millimap {

// What all floors of one rooms building share, drawn from Random(seed, 0).
struct RoomsBuilding {
  int outer_wall_cm = 25;  // cavity_block_wall
  CmRect interior;         // the outer wall's centre line
  int corridor_cm = 150;   // corridor width between wall centre lines
  int ceiling_cm = 260;
  double p_window = 0.7;  // probability that a room with an outer wall gets a window
  DoorStyle doors;
  GlazingStyle windows;
  GlazingStyle french_windows;  // full-height double glazing in the outer wall
  double p_french = 0.3;        // probability that a room's windows are French windows
  GlazingStyle sidelights;      // full-height 4 mm panes beside doors, in corridor walls
  double p_sidelight = 0.3;     // probability that a room gets one on its corridor wall
  int lift_width_cm = 190;      // lift shaft at the west end of the spine, along x
  int lift_door_cm = 80;
  bool lift_north = true;       // the shaft is north of the spine, else south
};

RoomsBuilding DrawRoomsBuilding(uint64_t seed);

// Floor `level` (its interior drawn from Random(seed, 1 + level)).
GeneratedFloor GenerateRoomsFloor(const RoomsBuilding& building, uint64_t seed, int level);

}  // namespace millimap
