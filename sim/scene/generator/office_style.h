#pragma once
// The "office" style: a rectangular block of about 275 m^2 a floor. Offices line the two long
// outer walls (and, on wide blocks, one or both ends); a ring corridor runs around a central
// atrium fenced by glass handrails between concrete pillars and a concrete core of two or three
// lifts and a service room. Office fronts are glass partitions, stud walls with glass panes, or
// plain walls. The footprint, the corridor, the atrium and the core are the building's; the
// offices, doors and panes differ from floor to floor.

#include <cstdint>

#include "sim/scene/generator/floor_layout.h"
#include "sim/scene/generator/generator_draws.h"

namespace millimap {

// What all floors of one office building share, drawn from Random(seed, 0).
struct OfficeBuilding {
  int outer_wall_cm = 30;     // thickness of the concrete outer wall
  CmRect interior;            // the outer wall's centre line
  int office_depth_cm = 340;  // depth of the office bands along the long walls
  int corridor_cm = 200;      // width of the ring corridor
  int atrium_depth_cm = 440;  // atrium (and core) depth, y
  int atrium_width_cm = 600;  // atrium width, x
  int end_column_cm = 0;      // width of the office column at a short end (0: none)
  bool west_column = false, east_column = false;
  int lifts = 2;            // lift shafts in the core
  int lift_width_cm = 200;  // width of one shaft
  int lift_door_cm = 100;
  int service_room_cm = 0;  // width of the service room in the core (0: none)
  bool core_east = true;    // core east of the atrium, else west
  bool lifts_face_north = true;
  bool service_room_outer = true;  // service room at the core's outer end, else next to the atrium
  int pillar_cm = 50;              // side of the square atrium pillars
  int ceiling_cm = 300;
  double p_glass_front = 0.5;  // probability an office front is glazed (glass wall or panes)
  DoorStyle doors;
  GlazingStyle panes;
  GlazingStyle windows;
};

OfficeBuilding DrawOfficeBuilding(uint64_t seed);

// Floor `level` (its interior drawn from Random(seed, 1 + level)).
GeneratedFloor GenerateOfficeFloor(const OfficeBuilding& building, uint64_t seed, int level);

}  // namespace millimap
