#pragma once
// The geometric ghost label of a radar point, as papers on real data define it from a map: a point
// is a ghost when the line of sight from the sensor to it crosses an opaque vertical surface
// first, or when it lies farther than the ghost distance from every vertical surface. It needs
// no paths, so it can be computed on real recordings with a floor plan too; the simulator's
// primary label comes from the paths (radar_signal_chain.h).
// - Vertical surface: a triangle whose normal is within 30 degrees of horizontal (|n_z| < 0.5):
//   walls, doors, panes, the sides of furniture; floors and ceilings are not.
// - Opaque: a construction whose one-way power transmission at normal incidence, at the carrier,
//   is below `opaque_below_db` (a 6 mm pane, -6 dB, and a 12.5 mm plasterboard sheet, -7 dB, are
//   see-through at -10 dB; a stud wall, a concrete wall or a solid door are not).
// - The line of sight ends `ghost_distance` short of the point, so a point on the face of a wall
//   is not behind that wall.

#include <Eigen/Geometry>

#include <memory>
#include <string>

#include "sim/core/field_table.h"
#include "sim/scene/embree/embree_scene.h"
#include "sim/scene/mesh/triangle_mesh.h"
#include "sim/scene/model/construction.h"
#include "sim/scene/truth/surface_distance.h"

namespace millimap {

struct GeometricGhostOptions {
  // m: a point farther than this from every vertical surface is a ghost. About 3 range bins,
  // and the lateral error of a 15-degree beam's peak estimate at a wall seen face-on.
  double ghost_distance_m = 0.2;
  // dB: a surface whose one-way transmission at normal incidence is below this blocks the line
  // of sight.
  double opaque_below_db = -10;
  bool IsValid(std::string* error) const;
};

// Its keys (in the radar YAML's simulation: map), rules and comments.
const FieldTable<GeometricGhostOptions>& GeometricGhostFields();

class GeometricGhostLabel {
 public:
  // `mesh` and `library` are read during construction only. InputError on invalid options or an
  // unknown construction.
  GeometricGhostLabel(const TriangleMesh& mesh, const ConstructionLibrary& library,
                      double frequency_hz, const GeometricGhostOptions& options);

  // The label of a point at `point` (world frame) seen from `sensor` (world frame). Thread-safe.
  bool IsGhost(const Eigen::Vector3d& sensor, const Eigen::Vector3d& point) const;

  size_t vertical_triangles() const { return vertical_.num_triangles(); }
  size_t opaque_triangles() const { return opaque_.num_triangles(); }

 private:
  GeometricGhostOptions options_;
  TriangleMesh vertical_;  // the vertical triangles
  TriangleMesh opaque_;    // the opaque ones among them
  std::unique_ptr<SurfaceDistance> distance_;
  std::unique_ptr<EmbreeScene> opaque_scene_;  // null when no surface is opaque
};

}  // namespace millimap
