#pragma once
// Ray queries against a triangle scene through Embree 3. This header is the whole interface:
// no Embree type appears in it, so version details stay in embree_scene.cpp.

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "sim/scene/semantic_class.h"
#include "sim/scene/triangle_mesh.h"

namespace millimap {

struct Ray {
  Eigen::Vector3f origin{0, 0, 0};     // m, scene frame
  Eigen::Vector3f direction{1, 0, 0};  // unit
  float t_near = 0.0f;                 // m
  float t_far = std::numeric_limits<float>::infinity();  // m
};

struct RayHit {
  bool hit = false;
  float distance = 0;                  // m along the ray
  Eigen::Vector3f normal{0, 0, 1};     // unit geometric normal, facing against the ray
  uint32_t triangle = 0;               // index into the mesh's triangles
  uint16_t construction = 0;           // index into TriangleMesh::construction_names
  uint32_t element = 0;                // index into TriangleMesh::element_ids
  SemanticClass semantic_class = SemanticClass::kOther;
};

class EmbreeScene {
 public:
  // Builds the acceleration structure; the mesh is copied in. Embree errors become
  // std::runtime_error through the device's error callback.
  static std::unique_ptr<EmbreeScene> Create(const TriangleMesh& mesh);
  ~EmbreeScene();

  // Closest hit along the ray; thread-safe.
  RayHit Intersect(const Ray& ray) const;
  // True when anything lies between t_near and t_far; thread-safe.
  bool Occluded(const Ray& ray) const;
  // Batched forms (packets of 8/16 rays inside); `hits` / `occluded` are resized to rays.size().
  void Intersect(const std::vector<Ray>& rays, std::vector<RayHit>* hits) const;
  void Occluded(const std::vector<Ray>& rays, std::vector<uint8_t>* occluded) const;

  const TriangleMesh& mesh() const;

 private:
  struct Impl;
  explicit EmbreeScene(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace millimap
