#include "sim/scene/io/floor_plan_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "sim/core/error.h"
#include "tests/sim/scene/test_library.h"
#include "tests/support/input_error.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

bool SamePlan(const FloorPlan& a, const FloorPlan& b) {
  if (a.name != b.name || a.level != b.level || a.ceiling_height != b.ceiling_height ||
      a.floor_construction != b.floor_construction ||
      a.ceiling_construction != b.ceiling_construction || a.walls.size() != b.walls.size() ||
      a.openings.size() != b.openings.size() || a.objects.size() != b.objects.size()) {
    return false;
  }
  for (size_t i = 0; i < a.walls.size(); ++i) {
    const Wall &p = a.walls[i], &q = b.walls[i];
    if (p.id != q.id || p.polyline != q.polyline || p.closed != q.closed ||
        p.thickness != q.thickness || p.height != q.height || p.construction != q.construction) {
      return false;
    }
  }
  for (size_t i = 0; i < a.openings.size(); ++i) {
    const Opening &p = a.openings[i], &q = b.openings[i];
    if (p.id != q.id || p.kind != q.kind || p.wall != q.wall || p.position != q.position ||
        p.width != q.width || p.sill != q.sill || p.height != q.height ||
        p.panel_thickness != q.panel_thickness || p.construction != q.construction ||
        p.open != q.open) {
      return false;
    }
  }
  for (size_t i = 0; i < a.objects.size(); ++i) {
    const FloorObject &p = a.objects[i], &q = b.objects[i];
    if (p.id != q.id || p.kind != q.kind || p.footprint != q.footprint || p.base != q.base ||
        p.height != q.height || p.construction != q.construction) {
      return false;
    }
  }
  return true;
}

TEST(FloorPlanIo, CorridorLoadsAndValidates) {
  const FloorPlan plan = LoadValidFloorPlan(testing::CorridorPath(), testing::TestLibrary());
  EXPECT_EQ(plan.name, "corridor");
  EXPECT_EQ(plan.walls.size(), 6u);
  EXPECT_EQ(plan.openings.size(), 7u);
  EXPECT_EQ(plan.objects.size(), 3u);
  EXPECT_TRUE(plan.openings[1].open);
  EXPECT_EQ(plan.openings[6].kind, OpeningKind::kLift);
}

TEST(FloorPlanIo, SaveLoadRoundTripIsExact) {
  FloorPlan plan = LoadFloorPlan(testing::CorridorPath());
  // Numbers that need all 17 digits, and a name that must be quoted.
  plan.walls[0].polyline[1] = {0.1 + 0.2, 1.0 / 3.0};
  plan.walls[1].thickness = 0.123456789012345678;
  plan.name = "yes: a \"quoted\" name";
  plan.openings[0].id = "123";
  const std::string path = testing::TestFolder() + "/round_trip.yaml";
  SaveFloorPlan(path, plan);
  const FloorPlan back = LoadFloorPlan(path);
  EXPECT_TRUE(SamePlan(plan, back));
  EXPECT_EQ(FloorPlanToYaml(back), FloorPlanToYaml(plan));
  std::remove(path.c_str());
}

// A one-wall plan with one door, to be broken by each case below.
std::string Base() {
  return "name: t\n"
         "walls:\n"
         "  - id: w1\n"
         "    polyline: [[0, 0], [4, 0], [4, 3]]\n"
         "    thickness: 0.2\n"
         "openings:\n"
         "  - id: d1\n"
         "    wall: w1\n"
         "    position: 2\n"
         "    width: 0.9\n"
         "objects:\n"
         "  - id: box1\n"
         "    footprint: [[1, 1], [2, 1], [2, 2]]\n";
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

// The error message of loading and validating `text` as "bad.yaml", or "" when it passes.
std::string ErrorOf(const std::string& text) {
  return testing::InputErrorOf([&] {
    FloorPlanLines lines;
    const FloorPlan plan = ParseFloorPlan(text, "bad.yaml", &lines);
    ValidateFloorPlan(plan, testing::TestLibrary(), "bad.yaml", &lines);
  });
}

TEST(FloorPlanIo, BaseIsValid) { EXPECT_EQ(ErrorOf(Base()), ""); }

TEST(FloorPlanIo, BadInputsNameFileLineAndElement) {
  struct Case {
    std::string from, to, expect;
  };
  const std::vector<Case> cases = {
      {"    thickness: 0.2\n", "    thickness: 0.2\n    construction: papier_mache\n",
       "unknown construction 'papier_mache'"},
      {"[[0, 0], [4, 0], [4, 3]]", "[[0, 0], [4, 0], [4, 0], [4, 3]]", "has zero length"},
      {"[[0, 0], [4, 0], [4, 3]]", "[[0, 0], [4, 0], [4, 3], [2, -1]]", "intersects itself"},
      {"[[0, 0], [4, 0], [4, 3]]", "[[0, 0], [4, 0], [2, 0]]", "intersects itself"},
      {"    width: 0.9\n", "    width: 4.5\n", "wider than its wall segment"},
      {"    position: 2\n", "    position: 3.7\n", "extends outside wall segment"},
      {"    position: 2\n", "    position: 9\n", "beyond the end"},
      {"    wall: w1\n", "    wall: w9\n", "unknown wall 'w9'"},
      {"  - id: box1\n", "  - id: w1\n", "duplicate id"},
      {"[[1, 1], [2, 1], [2, 2]]", "[[1, 1], [2, 1]]", "at least three vertices"},
      {"[[1, 1], [2, 1], [2, 2]]", "[[1, 1], [2, 1], [3, 1]]", "no area"},
      {"    thickness: 0.2\n", "    thickness: 0\n", "thickness must be > 0"},
      {"    width: 0.9\n", "    width: -1\n", "width must be > 0"},
      {"    footprint: [[1, 1], [2, 1], [2, 2]]\n",
       "    footprint: [[1, 1], [2, 1], [2, 2]]\n    height: 0\n", "height must be > 0"},
      {"    thickness: 0.2\n", "    thickness: thick\n", "expected a number"},
      {"    thickness: 0.2\n", "    thikness: 0.2\n", "unknown key"},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorOf(Replace(Base(), c.from, c.to));
    EXPECT_THAT(error, AllOf(HasSubstr("bad.yaml:"), HasSubstr(c.expect))) << c.to;
  }
  // Element names: the wall, the opening, the object.
  EXPECT_THAT(ErrorOf(Replace(Base(), "    thickness: 0.2\n", "    thickness: 0\n")),
              HasSubstr("bad.yaml:3: wall 'w1'"));
  EXPECT_THAT(ErrorOf(Replace(Base(), "    wall: w1\n", "    wall: w9\n")),
              HasSubstr("bad.yaml:7: opening 'd1'"));
  EXPECT_THAT(ErrorOf(Replace(Base(), "[[1, 1], [2, 1], [2, 2]]", "[[1, 1], [2, 1], [3, 1]]")),
              HasSubstr("bad.yaml:12: object 'box1'"));
  EXPECT_THAT(ErrorOf(Replace(Base(), "    thickness: 0.2\n", "    thickness: thick\n")),
              AllOf(HasSubstr("key 'walls[0].thickness'"), HasSubstr("element 'w1'")));
}

TEST(FloorPlanIo, OverlappingOpeningsAreRejected) {
  const std::string text = Base() + "";
  const std::string two = Replace(text, "objects:\n",
                                  "  - id: d2\n    wall: w1\n    position: 2.5\n    width: 0.9\n"
                                  "objects:\n");
  EXPECT_THAT(ErrorOf(two), AllOf(HasSubstr("opening 'd2'"), HasSubstr("overlaps opening 'd1'")));
  // Side by side (touching) is fine.
  EXPECT_EQ(ErrorOf(Replace(two, "position: 2.5", "position: 2.9")), "");
}

TEST(FloorPlanIo, OpeningMustClearTheMitredCorner) {
  // Segment 0 is 4 m long and turns 90 degrees at (4, 0): the mitre takes t/2 tan(45) = 0.1 m.
  EXPECT_EQ(ErrorOf(Replace(Base(), "    position: 2\n", "    position: 3.45\n")), "");
  EXPECT_THAT(ErrorOf(Replace(Base(), "    position: 2\n", "    position: 3.5\n")),
              HasSubstr("clear of the corners"));
}

TEST(FloorPlanIo, MissingFileIsNamed) {
  EXPECT_THAT(ErrorOf("name: [unclosed"), HasSubstr("bad.yaml:"));
  try {
    LoadFloorPlan("/nonexistent/plan.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/plan.yaml"));
  }
}

}  // namespace
}  // namespace millimap
