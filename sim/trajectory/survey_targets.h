#pragma once
// Where a survey stops (survey_route.h): target surfaces picked from the scene's triangles, so
// the same choice works for extruded floor plans, imported meshes and extruded ROS maps.
//
// 1. Faces. Vertical triangles (|n_z| < 0.1) of the wanted classes are grouped into planar
//    faces per plan element (same element, normals within 0.5 deg, planes within 2 mm). Each
//    face is cut by the horizontal plane at the radar's height: the union of the cut segments,
//    along the face, gives the face's strips at that height (a door hole splits a wall's face;
//    a pane whose sill is above the radar has no strip, since the radar does not face it).
// 2. Candidates. Every strip at least min_face_width_m wide gets n = max(1, round(w / spacing_m))
//    candidates at the centres of n equal parts (one per door leaf or lift door, one per
//    spacing_m of wall or glazing). The normal is the face's outward one (triangles are
//    counter-clockwise seen from outside), i.e. toward the free space in front.
// 3. Checks. A candidate is kept when (a) a ray from its stop point (standoff_m along the
//    normal, at the radar's height) back along -normal first hits the same element, within
//    2 cm of the standoff (nothing stands in between: no furniture, no other wall), and (b) the
//    stop is traversable with the route's clearance and reachable from the start, at the
//    nominal standoff and 4 standoff_jitter_m either side of it (so the jittered stop that
//    PlanSurvey draws stays reachable without snapping).
// 4. Balance. With max_per_class > 0, a class with more candidates keeps a seeded random subset
//    of that many (Random(seed, stream)); the same seed gives the same targets.
// 5. Order. Targets are visited nearest first: from the start, Dijkstra on the planning grid to
//    the cheapest remaining stop, repeated (a greedy tour; stops are a few metres apart).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/core/field_table.h"
#include "sim/core/ros_map.h"
#include "sim/core/semantic_class.h"
#include "sim/scene/embree/embree_scene.h"
#include "sim/trajectory/survey_route.h"

namespace millimap {

struct SurveyTargetOptions {
  // Classes to survey (milliMap's semantic map: walls, doors, glass, lifts); "other" (furniture)
  // may be added.
  std::vector<SemanticClass> classes{SemanticClass::kWall, SemanticClass::kDoor,
                                     SemanticClass::kGlass, SemanticClass::kLift};
  double spacing_m = 2.0;          // one candidate per this much face width, m
  double min_face_width_m = 0.3;   // narrower strips (wall ends, reveals, frames) are skipped, m
  int max_per_class = 0;           // cap on targets of one class (seeded subset); 0: no cap

  bool IsValid(std::string* error) const;
};

// Its keys but classes (a list of class names, read by the config layer), rules and comments.
const FieldTable<SurveyTargetOptions>& SurveyTargetFields();

struct SurveyTargetSet {
  std::vector<SurveyTarget> targets;  // in visiting order
  Pose2D start;                       // where the survey starts (the route's start or default)
  size_t candidates = 0;              // before the checks
  size_t occluded = 0;                // rejected by check (a)
  size_t unreachable = 0;             // rejected by check (b)
  size_t capped = 0;                  // dropped by max_per_class
  std::array<size_t, kNumSemanticClasses> per_class{};  // targets by SemanticClass value

  std::string ToString() const;
};

// Targets on `scene`'s surfaces for a survey on `map` (the scene's ground truth) with `survey`'s
// route, standoff and jitter, probed at `sensor_height_m` (the radar's height above the
// floor). InputError when the options are invalid or the map has no reachable free space.
SurveyTargetSet SelectSurveyTargets(const EmbreeScene& scene, const RosMap& map,
                                    const SurveyOptions& survey,
                                    const SurveyTargetOptions& options, double sensor_height_m,
                                    uint64_t seed);

}  // namespace millimap
