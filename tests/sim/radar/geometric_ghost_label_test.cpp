#include "sim/radar/geometric_ghost_label.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/radar/radar_simulator.h"
#include "sim/scene/mesh/extrude.h"

namespace millimap {
namespace {

constexpr double kCarrier = 78.7e9;

ConstructionLibrary Library() {
  ConstructionLibrary library;
  library.Add({"concrete_wall", SemanticClass::kWall, {{"concrete", 0.2}}, {}, 0.001});
  library.Add({"glass_6mm", SemanticClass::kGlass, {{"glass", 0.006}}, {}, 0.0});
  library.Add({"floor_slab", SemanticClass::kOther, {{"concrete", 0.2}}, {}, 0.001});
  return library;
}

// A 6 m x 4 m room of concrete walls (inner faces x = 0 and 6, y = -2 and 2) on a floor slab, a
// 6 mm glass pane across it at x = 3 from y = -2 to 0.
TriangleMesh Room() {
  TriangleMesh mesh;
  AddBox({-0.2f, -2.2f, -0.2f}, {6.2f, 2.2f, 0}, "floor_slab", "floor", SemanticClass::kOther,
         &mesh);
  AddBox({-0.2f, -2.2f, 0}, {0, 2.2f, 3}, "concrete_wall", "west", SemanticClass::kWall, &mesh);
  AddBox({6, -2.2f, 0}, {6.2f, 2.2f, 3}, "concrete_wall", "east", SemanticClass::kWall, &mesh);
  AddBox({0, 2, 0}, {6, 2.2f, 3}, "concrete_wall", "north", SemanticClass::kWall, &mesh);
  AddBox({0, -2.2f, 0}, {6, -2, 3}, "concrete_wall", "south", SemanticClass::kWall, &mesh);
  AddBox({3, -2, 0}, {3.006f, 0, 3}, "glass_6mm", "pane", SemanticClass::kGlass, &mesh);
  return mesh;
}

TEST(GeometricGhostLabel, BehindAWallThroughGlassOnAFaceAndInTheOpen) {
  const TriangleMesh mesh = Room();
  const GeometricGhostLabel label(mesh, Library(), kCarrier, GeometricGhostOptions{});
  // The floor's top and bottom are not vertical; the glass is vertical and not opaque (-6 dB).
  EXPECT_GT(label.vertical_triangles(), 0u);
  EXPECT_LT(label.opaque_triangles(), label.vertical_triangles());
  const Eigen::Vector3d sensor(1, -1, 0.3);
  // On the east wall's face, seen through the pane: not a ghost.
  EXPECT_FALSE(label.IsGhost(sensor, {5.95, -1.2, 0.3}));
  // On the east wall's face, in the open half: not a ghost.
  EXPECT_FALSE(label.IsGhost(sensor, {5.9, 1.0, 0.3}));
  // On the pane itself: not a ghost.
  EXPECT_FALSE(label.IsGhost(sensor, {2.95, -1.0, 0.3}));
  // Behind the east wall, 0.1 m past its outer face (near a vertical surface, but the line of
  // sight crosses the wall first): a ghost.
  EXPECT_TRUE(label.IsGhost(sensor, {6.3, -1.0, 0.3}));
  // In the open, 1 m from every wall: a ghost.
  EXPECT_TRUE(label.IsGhost(sensor, {2.0, 1.0, 0.3}));
  // On the floor mid-room (no vertical surface within 0.2 m): a ghost.
  EXPECT_TRUE(label.IsGhost(sensor, {4.5, 1.0, 0.0}));
  // With every surface opaque, the wall behind the pane is hidden.
  GeometricGhostOptions strict;
  strict.opaque_below_db = -1;
  const GeometricGhostLabel all_opaque(mesh, Library(), kCarrier, strict);
  EXPECT_EQ(all_opaque.opaque_triangles(), all_opaque.vertical_triangles());
  EXPECT_TRUE(all_opaque.IsGhost(sensor, {5.95, -1.2, 0.3}));
}

// A corridor 2 m wide along x (concrete walls, a floor slab) that ends in a wall at x = 5 and
// turns left there (an arm up +y between x = 3 and x = 5), the radar 5 m from the corner, facing
// it. Multi-bounce returns (the end wall's mirror image in the side walls, the corner's) appear
// behind the walls. Every point behind a wall is a ghost by the geometric label, the mirror images
// among them by the paths too; the direct echoes on the walls' faces are real by both. So for a
// radar at floor level (0.1 m: every point lies within 0.2 m of the floor, which the old distance
// label counted as a surface) and a raised one (1.2 m).
TEST(GeometricGhostLabel, MirrorImagesInACorridorCornerAreGhostsByBothLabels) {
  TriangleMesh mesh;
  AddBox({-1, -1.2f, -0.2f}, {5.2f, 6, 0}, "floor_slab", "floor", SemanticClass::kOther, &mesh);
  AddBox({-1, -1.2f, 0}, {5.2f, -1, 3}, "concrete_wall", "right", SemanticClass::kWall, &mesh);
  AddBox({5, -1, 0}, {5.2f, 6, 3}, "concrete_wall", "end", SemanticClass::kWall, &mesh);
  AddBox({-1, 1, 0}, {3, 1.2f, 3}, "concrete_wall", "left", SemanticClass::kWall, &mesh);
  AddBox({2.8f, 1.2f, 0}, {3, 6, 3}, "concrete_wall", "arm", SemanticClass::kWall, &mesh);
  const auto scene = EmbreeScene::Create(mesh);
  const ConstructionLibrary library = Library();
  RadarSimulatorOptions options;
  options.tracer.beam.spacing_deg = 1.0;
  const RadarSimulator radar(*scene, library, RadarConfig{}, options);
  for (const double height : {0.1, 1.2}) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(0, 0, height);
    const RadarDetections frame = radar.Simulate(pose, Eigen::Vector3d::Zero(), 4);
    int behind = 0, behind_by_paths = 0, direct = 0, direct_by_paths = 0;
    for (const RadarPoint& p : frame.points) {
      const Eigen::Vector3d w = pose * Eigen::Vector3d(p.x, p.y, p.z);
      // Beyond the walls' outer faces by 0.25 m: right, end, left.
      if (w.y() < -1.45 || w.x() > 5.45 || (w.y() > 1.45 && w.x() < 2.75)) {
        ++behind;
        behind_by_paths += p.is_ghost;
        EXPECT_TRUE(p.is_geometric_ghost) << height << " m: " << p.ToString();
      }
      // A direct echo on the end wall's or the right wall's inner face.
      const bool on_face = (std::abs(w.x() - 5.0) < 0.1 && std::abs(w.y()) < 0.9) ||
                           (std::abs(w.y() + 1.0) < 0.1 && w.x() < 4.9);
      if (on_face && p.bounces == 1) {
        ++direct;
        direct_by_paths += !p.is_ghost;
        EXPECT_FALSE(p.is_geometric_ghost) << height << " m: " << p.ToString();
      }
    }
    std::printf(
        "corridor corner, radar %.1f m up: %zu points, %d behind the walls (%d ghosts by "
        "the paths), %d direct on the faces (%d real by the paths)\n",
        height, frame.points.size(), behind, behind_by_paths, direct, direct_by_paths);
    // Mirror images behind the walls, ghosts by both labels. (Some points behind the end wall are
    // its own echoes placed at a wrong azimuth by the 8-element array: real by the paths, ghosts
    // by the geometry; that is the labels' difference.)
    EXPECT_GT(behind_by_paths, 0) << height << " m";
    ASSERT_GT(direct, 0) << height << " m";
    EXPECT_GE(direct_by_paths, direct * 9 / 10) << height << " m";
  }
}

}  // namespace
}  // namespace millimap
