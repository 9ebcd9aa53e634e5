#include "sim/radar/geometric_ghost_label.h"

#include <cmath>
#include <vector>

#include "sim/core/error.h"
#include "sim/materials/construction_response.h"

namespace millimap {
namespace {

constexpr float kMaxVerticalNormalZ = 0.5f;  // |n_z| below: within 30 degrees of horizontal

// The triangles of `mesh` that `keep` selects, with all its vertices and names.
TriangleMesh SubMesh(const TriangleMesh& mesh, const std::vector<uint8_t>& keep) {
  TriangleMesh out;
  out.vertices = mesh.vertices;
  out.construction_names = mesh.construction_names;
  out.element_ids = mesh.element_ids;
  for (size_t t = 0; t < mesh.num_triangles(); ++t) {
    if (!keep[t]) continue;
    out.triangles.push_back(mesh.triangles[t]);
    out.tags.push_back(mesh.tags[t]);
  }
  return out;
}

}  // namespace

const FieldTable<GeometricGhostOptions>& GeometricGhostFields() {
  using G = GeometricGhostOptions;
  static const FieldTable<GeometricGhostOptions> table = {
      Field("ghost_distance_m", &G::ghost_distance_m, Above(0, "m"),
            "m, geometric ghost label: a point farther than this from every vertical surface is "
            "a ghost"),
      Field("opaque_below_db", &G::opaque_below_db, AtMost(0, "dB"),
            "dB, geometric ghost label: a surface passing less than this one way (normal "
            "incidence) blocks the line of sight"),
  };
  return table;
}

bool GeometricGhostOptions::IsValid(std::string* error) const {
  return CheckFields(GeometricGhostFields(), *this, error);
}

GeometricGhostLabel::GeometricGhostLabel(const TriangleMesh& mesh,
                                         const ConstructionLibrary& library, double frequency_hz,
                                         const GeometricGhostOptions& options)
    : options_(options) {
  std::string error;
  if (!options_.IsValid(&error)) ThrowInputError("geometric ghost label", error);
  // One-way power transmission of each construction at normal incidence.
  std::vector<uint8_t> opaque_construction;
  const double threshold = std::pow(10.0, options_.opaque_below_db / 10.0);
  for (const std::string& name : mesh.construction_names) {
    const Construction& c = library.Require(name, "scene");
    const double t =
        std::norm(ConstructionCoefficients(c, frequency_hz, 0, Polarization::kTE).transmission);
    opaque_construction.push_back(t < threshold ? 1 : 0);
  }
  std::vector<uint8_t> vertical(mesh.num_triangles(), 0), opaque(mesh.num_triangles(), 0);
  for (size_t t = 0; t < mesh.num_triangles(); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    const Eigen::Vector3f n = (mesh.vertices[tri[1]] - mesh.vertices[tri[0]])
                                  .cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]]);
    const float length = n.norm();
    if (!(length > 0)) continue;
    vertical[t] = std::abs(n.z()) < kMaxVerticalNormalZ * length ? 1 : 0;
    opaque[t] = vertical[t] && opaque_construction[mesh.tags[t].construction];
  }
  vertical_ = SubMesh(mesh, vertical);
  opaque_ = SubMesh(mesh, opaque);
  distance_ = std::make_unique<SurfaceDistance>(vertical_);
  if (opaque_.num_triangles() > 0) opaque_scene_ = EmbreeScene::Create(opaque_);
}

bool GeometricGhostLabel::IsGhost(const Eigen::Vector3d& sensor,
                                  const Eigen::Vector3d& point) const {
  const float radius = static_cast<float>(options_.ghost_distance_m);
  if (distance_->Distance(point.cast<float>(), radius) >= radius) return true;
  if (opaque_scene_ == nullptr) return false;
  const Eigen::Vector3d to_point = point - sensor;
  const double range = to_point.norm();
  if (range <= options_.ghost_distance_m) return false;
  Ray ray;
  ray.origin = sensor.cast<float>();
  ray.direction = (to_point / range).cast<float>();
  ray.t_far = static_cast<float>(range - options_.ghost_distance_m);
  return opaque_scene_->Occluded(ray);
}

}  // namespace millimap
