#include "sim/scene/truth/surface_distance.h"

#include <gtest/gtest.h>

#include "sim/core/random.h"
#include "sim/scene/mesh/extrude.h"

namespace millimap {
namespace {

TEST(ClosestPointOnTriangle, RegionsOfTheTriangle) {
  const Eigen::Vector3f a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  // Above the face: the foot of the perpendicular.
  EXPECT_TRUE(
      ClosestPointOnTriangle({0.2f, 0.3f, 2}, a, b, c).isApprox(Eigen::Vector3f(0.2f, 0.3f, 0)));
  // Beyond vertex b, beyond edge bc (its midpoint), beyond edge ab.
  EXPECT_TRUE(ClosestPointOnTriangle({2, -1, 0}, a, b, c).isApprox(b));
  EXPECT_TRUE(ClosestPointOnTriangle({1, 1, 0}, a, b, c).isApprox(Eigen::Vector3f(0.5f, 0.5f, 0)));
  EXPECT_TRUE(ClosestPointOnTriangle({0.5f, -1, 0}, a, b, c).isApprox(Eigen::Vector3f(0.5f, 0, 0)));
}

TEST(SurfaceDistance, EqualsBruteForceAndHonoursTheRadius) {
  TriangleMesh mesh;
  AddBox({0, 0, 0}, {4, 0.1f, 3}, "c", "w1", SemanticClass::kWall, &mesh);
  AddBox({2, 2, 0}, {2.1f, 6, 3}, "c", "w2", SemanticClass::kWall, &mesh);
  const SurfaceDistance distance(mesh, 0.5f);
  Random random(5);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3f p(random.Uniform(-1, 5), random.Uniform(-1, 7), random.Uniform(-1, 4));
    float brute = 1e9f;
    for (size_t t = 0; t < mesh.num_triangles(); ++t) {
      const Eigen::Vector3i& tri = mesh.triangles[t];
      brute =
          std::min(brute, (ClosestPointOnTriangle(p, mesh.vertices[tri[0]], mesh.vertices[tri[1]],
                                                  mesh.vertices[tri[2]]) -
                           p)
                              .norm());
    }
    EXPECT_NEAR(distance.Distance(p, 1.0f), std::min(brute, 1.0f), 1e-5f);
  }
}

}  // namespace
}  // namespace millimap
