#include "sim/scene/truth/surface_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace millimap {

Eigen::Vector3f ClosestPointOnTriangle(const Eigen::Vector3f& p, const Eigen::Vector3f& a,
                                       const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
  // Voronoi regions of the vertices, then the edges, then the face.
  const Eigen::Vector3f ab = b - a, ac = c - a, ap = p - a;
  const float d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3f bp = p - b;
  const float d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3f cp = p - c;
  const float d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  }
  const float denom = 1.0f / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

SurfaceDistance::SurfaceDistance(const TriangleMesh& mesh, float cell_m)
    : mesh_(mesh), cell_(cell_m) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f hi = -lo;
  for (const Eigen::Vector3f& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  if (mesh.vertices.empty()) lo = hi = Eigen::Vector3f::Zero();
  origin_ = lo;
  dims_ = ((hi - lo) / cell_).array().floor().cast<int>() + 1;
  const size_t cells = static_cast<size_t>(dims_.x()) * dims_.y() * dims_.z();
  // Two passes: count the triangles per cell of their bounding box, then fill.
  std::vector<uint32_t> count(cells + 1, 0);
  auto for_each_cell = [&](size_t t, auto&& visit) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    Eigen::Vector3f tlo = mesh.vertices[tri[0]], thi = tlo;
    for (int k = 1; k < 3; ++k) {
      tlo = tlo.cwiseMin(mesh.vertices[tri[k]]);
      thi = thi.cwiseMax(mesh.vertices[tri[k]]);
    }
    const Eigen::Vector3i a = ((tlo - origin_) / cell_).array().floor().cast<int>().cwiseMax(0);
    const Eigen::Vector3i b =
        ((thi - origin_) / cell_).array().floor().cast<int>().cwiseMin(dims_.array() - 1);
    for (int z = a.z(); z <= b.z(); ++z)
      for (int y = a.y(); y <= b.y(); ++y)
        for (int x = a.x(); x <= b.x(); ++x) visit(static_cast<size_t>(Key(x, y, z)));
  };
  for (size_t t = 0; t < mesh.num_triangles(); ++t)
    for_each_cell(t, [&](size_t c) { ++count[c + 1]; });
  for (size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  cell_start_ = count;
  triangles_.resize(count[cells]);
  std::vector<uint32_t> fill(count.begin(), count.end() - 1);
  for (size_t t = 0; t < mesh.num_triangles(); ++t) {
    for_each_cell(t, [&](size_t c) { triangles_[fill[c]++] = static_cast<uint32_t>(t); });
  }
}

int64_t SurfaceDistance::Key(int x, int y, int z) const {
  return (static_cast<int64_t>(z) * dims_.y() + y) * dims_.x() + x;
}

float SurfaceDistance::Distance(const Eigen::Vector3f& p, float max_radius) const {
  const Eigen::Vector3i a =
      ((p.array() - max_radius - origin_.array()) / cell_).floor().cast<int>().max(0);
  const Eigen::Vector3i b = ((p.array() + max_radius - origin_.array()) / cell_)
                                .floor()
                                .cast<int>()
                                .min(dims_.array() - 1);
  float best = max_radius * max_radius;
  for (int z = a.z(); z <= b.z(); ++z) {
    for (int y = a.y(); y <= b.y(); ++y) {
      for (int x = a.x(); x <= b.x(); ++x) {
        const int64_t c = Key(x, y, z);
        for (uint32_t i = cell_start_[c]; i < cell_start_[c + 1]; ++i) {
          const Eigen::Vector3i& t = mesh_.triangles[triangles_[i]];
          const Eigen::Vector3f q = ClosestPointOnTriangle(
              p, mesh_.vertices[t[0]], mesh_.vertices[t[1]], mesh_.vertices[t[2]]);
          best = std::min(best, (q - p).squaredNorm());
        }
      }
    }
  }
  return std::sqrt(best);
}

}  // namespace millimap
