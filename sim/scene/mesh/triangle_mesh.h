#pragma once
// A scene as triangles, each tagged with what it is made of and which plan element it belongs
// to. Produced by extruding a floor plan or importing a mesh; consumed by the Embree scene, the
// ground-truth rasteriser and the viewers.

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "sim/core/semantic_class.h"

namespace millimap {

struct TriangleTag {
  uint16_t construction = 0;  // index into TriangleMesh::construction_names
  uint32_t element = 0;       // index into TriangleMesh::element_ids
  SemanticClass semantic_class = SemanticClass::kOther;
  // m: on a main face of a slab-like piece (a wall's side, a door or pane's face, a floor's top or
  // bottom), the distance to the parallel face opposite it; 0 on every other face (ends, jambs,
  // edges, objects, imported meshes). The radar tracer steps a transmitted ray across it.
  float slab_thickness = 0;
};

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;        // m, in the scene frame
  std::vector<Eigen::Vector3i> triangles;  // vertex indices, counter-clockwise seen from outside
  std::vector<TriangleTag> tags;                // one per triangle
  std::vector<std::string> construction_names;  // names in the construction library
  std::vector<std::string> element_ids;         // plan element ids ("w3", "door7", "floor")

  size_t num_triangles() const { return triangles.size(); }
  // Area of triangle `i`, m^2.
  double TriangleArea(size_t i) const;
  // Appends `other`, remapping its construction and element indices.
  void Append(const TriangleMesh& other);
  // Index of `name` in construction_names, adding it when absent.
  uint16_t ConstructionIndex(const std::string& name);
  // Appends a new element id and returns its index.
  uint32_t AddElement(const std::string& id);
};

}  // namespace millimap
