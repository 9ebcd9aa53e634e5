#pragma once
// One floor of a building, as the floor-plan YAML describes it (schema: scenes/README.md).
// Frame: ROS REP-103, x east/forward, y north/left, z up, metres; z = 0 is this floor's floor.
// Every element names a construction from configs/constructions.yaml.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace millimap {

// A wall: a polyline of centre-line vertices, extruded to `thickness` (split evenly on both
// sides of the centre line) and `height`.
struct Wall {
  std::string id;                          // unique within the floor, e.g. "w12"
  std::vector<Eigen::Vector2d> polyline;   // at least two vertices
  bool closed = false;                     // true: the last vertex joins the first
  double thickness = 0.1;                  // m
  double height = 2.7;                     // m
  std::string construction = "stud_wall";  // name in the construction library
};

enum class OpeningKind { kDoor, kGlass, kLift, kWindow };
const char* ToString(OpeningKind kind);

// A hole in a wall, filled by a panel of its own construction (a door leaf, a glass pane, a
// lift door) unless `open` is set (a doorway with the door open: nothing fills it).
struct Opening {
  std::string id;
  OpeningKind kind = OpeningKind::kDoor;
  std::string wall;                   // id of the wall it sits in
  double position = 0;                // m along the wall's polyline, start to opening centre
  double width = 0.9;                 // m, along the wall
  double sill = 0;                    // m above the floor where the hole starts (0 for doors)
  double height = 2.1;                // m, of the hole
  double panel_thickness = 0.04;      // m, of the panel that fills the hole
  std::string construction = "hollow_wood_door";
  bool open = false;
};

enum class ObjectKind { kPillar, kHandrail, kBox };
const char* ToString(ObjectKind kind);

// A free-standing object: a prism over a closed footprint polygon (counter-clockwise), from
// `base` to `base + height`. Pillars, glass handrails around an atrium, furniture, clutter.
struct FloorObject {
  std::string id;
  ObjectKind kind = ObjectKind::kBox;
  std::vector<Eigen::Vector2d> footprint;  // at least three vertices, not repeated at the end
  double base = 0;                         // m
  double height = 1.0;                     // m
  std::string construction = "chipboard_furniture";
};

struct FloorPlan {
  std::string name;          // e.g. "office_s7_floor_2"
  int level = 0;             // floor number within the building
  double ceiling_height = 2.7;  // m; the floor and the ceiling slabs span the walls' bounds
  // A construction library file (tools/config/construction_config.h) that this plan's elements
  // come from, relative to the plan's folder; empty: the command's (--constructions, else the
  // bundled configs/constructions.yaml). A building generated with drawn constructions names
  // its own (building_constructions.h).
  std::string constructions;
  std::string floor_construction = "concrete_slab";
  std::string ceiling_construction = "concrete_slab";
  std::vector<Wall> walls;
  std::vector<Opening> openings;
  std::vector<FloorObject> objects;
};

}  // namespace millimap
