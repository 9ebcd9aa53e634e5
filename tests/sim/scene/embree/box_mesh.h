#pragma once
// Test helper: axis-aligned boxes as triangles, built by hand so the tests know every answer.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <utility>

#include "sim/scene/triangle_mesh.h"

namespace millimap::testing {

// Appends the 12 triangles of the box [lo, hi], counter-clockwise seen from outside, tagged with
// `construction` and a new element `element_id`.
inline void AddBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                   const std::string& construction, const std::string& element_id,
                   SemanticClass semantic_class, TriangleMesh* mesh) {
  TriangleTag tag;
  tag.construction = mesh->ConstructionIndex(construction);
  tag.element = mesh->AddElement(element_id);
  tag.semantic_class = semantic_class;
  const Eigen::Vector3f centre = 0.5f * (lo + hi);
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3;
      const int v = (axis + 2) % 3;
      const int base = static_cast<int>(mesh->vertices.size());
      for (int corner = 0; corner < 4; ++corner) {
        Eigen::Vector3f p;
        p[axis] = side ? hi[axis] : lo[axis];
        p[u] = (corner == 1 || corner == 2) ? hi[u] : lo[u];
        p[v] = (corner >= 2) ? hi[v] : lo[v];
        mesh->vertices.push_back(p);
      }
      Eigen::Vector3i a(base, base + 1, base + 2);
      Eigen::Vector3i b(base, base + 2, base + 3);
      // Turn both triangles outward: their normal must point away from the centre.
      const Eigen::Vector3f n = (mesh->vertices[base + 1] - mesh->vertices[base])
                                    .cross(mesh->vertices[base + 2] - mesh->vertices[base]);
      if (n.dot(mesh->vertices[base] - centre) < 0) {
        std::swap(a[1], a[2]);
        std::swap(b[1], b[2]);
      }
      mesh->triangles.push_back(a);
      mesh->triangles.push_back(b);
      mesh->tags.push_back(tag);
      mesh->tags.push_back(tag);
    }
  }
}

}  // namespace millimap::testing
