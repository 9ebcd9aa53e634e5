#include "sim/scene/mesh/extrude.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>

#include "sim/scene/io/floor_plan_io.h"
#include "tests/sim/scene/test_library.h"

namespace millimap {
namespace {

// Sum of triangle areas and the enclosed (signed, divergence-theorem) volume of one element.
struct Measure {
  double area = 0, volume = 0;
  size_t triangles = 0;
};

Measure MeasureElement(const TriangleMesh& mesh, const std::string& id) {
  Measure m;
  for (size_t i = 0; i < mesh.num_triangles(); ++i) {
    if (mesh.element_ids[mesh.tags[i].element] != id) continue;
    const Eigen::Vector3i& t = mesh.triangles[i];
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
    m.area += mesh.TriangleArea(i);
    m.volume += a.dot(b.cross(c)) / 6;  // > 0 for outward-facing closed surfaces
    ++m.triangles;
  }
  return m;
}

// Closed and consistently oriented: every directed edge appears once, and its reverse once.
bool IsClosedAndOriented(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> edges;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [e, count] : edges) {
    const auto reverse = edges.find({e.second, e.first});
    if (count != 1 || reverse == edges.end() || reverse->second != 1) return false;
  }
  return true;
}

FloorPlan OneWallOneDoor() {
  FloorPlan plan;
  plan.name = "one_wall";
  plan.ceiling_height = 2.5;
  Wall w;
  w.id = "w";
  w.polyline = {{0, 0}, {4, 0}};
  w.thickness = 0.2;
  w.height = 2.5;
  plan.walls.push_back(w);
  Opening d;
  d.id = "door";
  d.wall = "w";
  d.position = 1.5;  // spans 1.05 .. 1.95
  d.width = 0.9;
  d.height = 2.1;
  d.panel_thickness = 0.04;
  plan.openings.push_back(d);
  return plan;
}

TEST(Extrude, SingleWallWithDoorHasTheAreasComputedByHand) {
  const TriangleMesh mesh = ExtrudeFloorPlan(OneWallOneDoor(), testing::TestLibrary());
  // Wall L = 4, t = 0.2, H = 2.5; door w = 0.9, h = 2.1 at 1.05 .. 1.95. Pieces (boxes, each
  // with area 2 (l t + l H' + t H')): pier 1.05 x 0.2 x 2.5, pier 2.05 x 0.2 x 2.5, lintel
  // 0.9 x 0.2 x 0.4.
  auto box = [](double a, double b, double c) { return 2 * (a * b + a * c + b * c); };
  const Measure wall = MeasureElement(mesh, "w");
  EXPECT_NEAR(wall.area, box(1.05, 0.2, 2.5) + box(2.05, 0.2, 2.5) + box(0.9, 0.2, 0.4), 1e-5);
  EXPECT_NEAR(wall.volume, 4 * 0.2 * 2.5 - 0.9 * 0.2 * 2.1, 1e-5);
  EXPECT_EQ(wall.triangles, 3u * 12u);
  // Panel 0.9 x 0.04 x 2.1.
  const Measure door = MeasureElement(mesh, "door");
  EXPECT_NEAR(door.area, box(0.9, 0.04, 2.1), 1e-5);
  EXPECT_NEAR(door.volume, 0.9 * 0.04 * 2.1, 1e-6);
  // Slabs over the wall's bounds 4 x 0.2, 0.2 thick (concrete_slab in the test library).
  EXPECT_NEAR(MeasureElement(mesh, "floor").volume, 4 * 0.2 * 0.2, 1e-6);
  EXPECT_NEAR(MeasureElement(mesh, "ceiling").volume, 4 * 0.2 * 0.2, 1e-6);
  EXPECT_TRUE(IsClosedAndOriented(mesh));
  // Tags: the door's triangles carry the door class and construction.
  for (size_t i = 0; i < mesh.num_triangles(); ++i) {
    const TriangleTag& tag = mesh.tags[i];
    if (mesh.element_ids[tag.element] == "door") {
      EXPECT_EQ(tag.semantic_class, SemanticClass::kDoor);
      EXPECT_EQ(mesh.construction_names[tag.construction], "hollow_wood_door");
    }
  }
}

TEST(Extrude, SlabFacesCarryTheDistanceToTheirOppositeFace) {
  // The wall runs along x at y = +-0.1: its faces with normal +-y are 0.2 m from their opposite
  // face; ends, jambs and the tops and bottoms of its pieces have none. The door's faces are
  // 0.04 m apart; the floor's and ceiling's top and bottom 0.2 m.
  const TriangleMesh mesh = ExtrudeFloorPlan(OneWallOneDoor(), testing::TestLibrary());
  size_t main_faces = 0;
  for (size_t i = 0; i < mesh.num_triangles(); ++i) {
    const Eigen::Vector3i& t = mesh.triangles[i];
    const Eigen::Vector3f normal = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                                       .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]])
                                       .normalized();
    const std::string& id = mesh.element_ids[mesh.tags[i].element];
    const float slab = mesh.tags[i].slab_thickness;
    if (id == "w" || id == "door") {
      const bool side = std::abs(normal.y()) > 0.99f;
      EXPECT_FLOAT_EQ(slab, side ? (id == "w" ? 0.2f : 0.04f) : 0.0f) << id << " triangle " << i;
      main_faces += side;
    } else {
      EXPECT_FLOAT_EQ(slab, std::abs(normal.z()) > 0.99f ? 0.2f : 0.0f) << id << " triangle " << i;
    }
  }
  EXPECT_EQ(main_faces, 3u * 4u + 4u);  // 3 wall pieces and the door, 2 faces of 2 triangles each
}

TEST(Extrude, OpenDoorLeavesAHoleAndNoPanel) {
  FloorPlan plan = OneWallOneDoor();
  plan.openings[0].open = true;
  const TriangleMesh mesh = ExtrudeFloorPlan(plan, testing::TestLibrary());
  EXPECT_EQ(MeasureElement(mesh, "door").triangles, 0u);
  EXPECT_NEAR(MeasureElement(mesh, "w").volume, 4 * 0.2 * 2.5 - 0.9 * 0.2 * 2.1, 1e-5);
}

TEST(Extrude, MitredCornerKeepsTheVolume) {
  // An L wall (0,0) -> (4,0) -> (4,3), t = 0.2: a mitred joint fills the corner exactly, so the
  // volume is the centre-line length times t times H: (4 + 3) * 0.2 * 2.5.
  FloorPlan plan = OneWallOneDoor();
  plan.openings.clear();
  plan.walls[0].polyline = {{0, 0}, {4, 0}, {4, 3}};
  const TriangleMesh mesh = ExtrudeFloorPlan(plan, testing::TestLibrary());
  EXPECT_NEAR(MeasureElement(mesh, "w").volume, 7 * 0.2 * 2.5, 1e-5);
  // Closed square room 4 x 3 by centre line: volume = perimeter * t * H as well.
  plan.walls[0].polyline = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  plan.walls[0].closed = true;
  EXPECT_NEAR(MeasureElement(ExtrudeFloorPlan(plan, testing::TestLibrary()), "w").volume,
              14 * 0.2 * 2.5, 1e-5);
}

TEST(Extrude, CorridorIsClosedWithPositiveVolumes) {
  const ConstructionLibrary lib = testing::TestLibrary();
  const FloorPlan plan = LoadValidFloorPlan(testing::CorridorPath(), lib);
  const TriangleMesh mesh = ExtrudeFloorPlan(plan, lib);
  EXPECT_TRUE(IsClosedAndOriented(mesh));
  for (const std::string& id : mesh.element_ids) {
    EXPECT_GT(MeasureElement(mesh, id).volume, 0) << id;
  }
  // Open door_b has no panel; every other opening has one.
  EXPECT_EQ(MeasureElement(mesh, "door_b").triangles, 0u);
  EXPECT_EQ(MeasureElement(mesh, "pane_c").triangles, 12u);
  // The desk: a 1.5 x 0.8 x 0.75 box.
  EXPECT_NEAR(MeasureElement(mesh, "desk_a").volume, 1.5 * 0.8 * 0.75, 1e-5);
  EXPECT_EQ(mesh.tags.size(), mesh.triangles.size());
}

}  // namespace
}  // namespace millimap
