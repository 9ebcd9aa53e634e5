// Survey targets: on the right surfaces, facing free space, reachable, every class, capped.

#include "sim/trajectory/survey_targets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "sim/core/error.h"
#include "tests/sim/trajectory/survey_scenes.h"

namespace millimap {
namespace {

using testing_util::MakeOfficeFloor;
using testing_util::MakeSurveyScene;
using testing_util::SurveyScene;

constexpr double kSensorHeight = 0.35;  // the default radar extrinsic z on a body at z = 0

SurveyTargetSet Select(const SurveyScene& s, const SurveyTargetOptions& options = {},
                       uint64_t seed = 1) {
  return SelectSurveyTargets(*s.scene, s.truth.occupancy, SurveyOptions{}, options,
                             kSensorHeight, seed);
}

uint8_t LabelAt(const GroundTruth& truth, const Eigen::Vector2d& p) {
  const RosMap& map = truth.occupancy;
  const int col = static_cast<int>(std::floor((p.x() - map.origin.x()) / map.resolution));
  const int row = map.image.rows - 1 -
                  static_cast<int>(std::floor((p.y() - map.origin.y()) / map.resolution));
  return truth.labels.at<uint8_t>(row, col);
}

TEST(SurveyTargetsTest, BoxRoomGetsOneTargetPerSpacingOfEachInnerFaceAndOnePerDoor) {
  // Inner faces at the radar's height (box_room in survey_scenes.h), n = round(width / 2 m)
  // targets at the centres of n equal parts:
  //   south wall y = 0.05, split by the door hole: [0.05, 2.55] and [3.45, 5.95], 2.5 m -> 1
  //     each, at x = 1.3 and 4.7; the door leaf's face y = 0.02 (0.04 m panel centred on the
  //     centre line), [2.55, 3.45] -> 1 at x = 3.0;
  //   north wall y = 3.95, 5.9 m -> 3 at x = 0.05 + (k + 0.5) 5.9 / 3 = 1.0333, 3.0, 4.9667;
  //   west and east walls x = 0.05, 5.95, 3.9 m -> 2 at y = 1.025, 2.975.
  // The outer faces give as many candidates again (north 6.1 m -> 3, south 2.6 m parts -> 1 + 1,
  // door 1, east and west 4.1 m -> 2 each: 10), all with their stops outside: unreachable.
  const SurveyScene room = MakeSurveyScene(testing_util::BoxRoomPlan());
  const SurveyTargetSet set = Select(room);
  SCOPED_TRACE(set.ToString());
  struct Expected {
    double x, y, nx, ny;
    SemanticClass label;
  };
  const SemanticClass wall = SemanticClass::kWall;
  const std::vector<Expected> expected = {
      {1.3, 0.05, 0, 1, wall},       {4.7, 0.05, 0, 1, wall},
      {3.0, 0.02, 0, 1, SemanticClass::kDoor},
      {1.0333, 3.95, 0, -1, wall},   {3.0, 3.95, 0, -1, wall},   {4.9667, 3.95, 0, -1, wall},
      {0.05, 1.025, 1, 0, wall},     {0.05, 2.975, 1, 0, wall},
      {5.95, 1.025, -1, 0, wall},    {5.95, 2.975, -1, 0, wall}};
  ASSERT_EQ(set.targets.size(), expected.size());
  EXPECT_EQ(set.candidates, 20u);
  EXPECT_EQ(set.occluded, 0u);
  EXPECT_EQ(set.unreachable, 10u);
  EXPECT_EQ(set.per_class[0], 9u);
  EXPECT_EQ(set.per_class[1], 1u);
  for (const Expected& e : expected) {
    auto at_e = [&](const SurveyTarget& t) {
      return std::abs(t.point.x() - e.x) < 1e-3 && std::abs(t.point.y() - e.y) < 1e-3;
    };
    const auto near = std::find_if(set.targets.begin(), set.targets.end(), at_e);
    ASSERT_NE(near, set.targets.end()) << e.x << " " << e.y;
    EXPECT_NEAR(near->point.z(), kSensorHeight, 1e-12);
    EXPECT_NEAR(near->normal.x(), e.nx, 1e-6);
    EXPECT_NEAR(near->normal.y(), e.ny, 1e-6);
    EXPECT_EQ(near->label, e.label);
  }
}

TEST(SurveyTargetsTest, GeneratedOfficeFloorHasEveryClassOnItsSurfacesFacingFreeSpace) {
  const SurveyScene office = MakeOfficeFloor(3);
  // The plan has all four classes: walls, closed doors, glass (handrails at least), lift doors.
  const SurveyTargetSet set = Select(office);
  SCOPED_TRACE(set.ToString());
  for (SemanticClass c : SurveyTargetOptions{}.classes) {
    EXPECT_GT(set.per_class[static_cast<size_t>(c)], 0u) << ToString(c);
  }
  EXPECT_EQ(set.per_class[static_cast<size_t>(SemanticClass::kOther)], 0u);
  const SurveyOptions survey;
  for (const SurveyTarget& t : set.targets) {
    SCOPED_TRACE(t.point.transpose());
    EXPECT_NEAR(t.normal.norm(), 1.0, 1e-9);
    EXPECT_EQ(t.normal.z(), 0.0);
    // On a surface of its class: the ground-truth cell 1 cm behind the face has its label ...
    EXPECT_EQ(LabelAt(office.truth, t.point.head<2>() - 0.01 * t.normal.head<2>()),
              static_cast<uint8_t>(t.label));
    // ... the normal points into free space: the stop is a free cell ...
    const Eigen::Vector2d stop = t.point.head<2>() + survey.standoff_m * t.normal.head<2>();
    const RosMap& map = office.truth.occupancy;
    const int col = static_cast<int>(std::floor((stop.x() - map.origin.x()) / map.resolution));
    const int row = map.image.rows - 1 -
                    static_cast<int>(std::floor((stop.y() - map.origin.y()) / map.resolution));
    EXPECT_EQ(map.image.at<uint8_t>(row, col), kFreePixel);
    // ... from which the radar, looking back along the normal, sees that class first.
    Ray ray;
    ray.origin = Eigen::Vector3d(stop.x(), stop.y(), kSensorHeight).cast<float>();
    ray.direction = (-t.normal).cast<float>();
    const RayHit hit = office.scene->Intersect(ray);
    ASSERT_TRUE(hit.hit);
    EXPECT_NEAR(hit.distance, survey.standoff_m, 0.02);
    EXPECT_EQ(hit.semantic_class, t.label);
  }
  // Every stop can be planned: the survey route visits all of them.
  const SurveyRun run = PlanSurvey(office.truth.occupancy, set.start, set.targets, survey, 5);
  EXPECT_EQ(run.stops.size(), set.targets.size());
}

// Every building style gives a survey all four classes from its corridor (where the doors, lift
// doors and glazing are, whichever room doors stand open), and out-of-set objects when asked.
TEST(SurveyTargetsTest, EveryStyleReachesEveryClassFromItsCorridor) {
  for (BuildingStyle style : {BuildingStyle::kOffice, BuildingStyle::kRooms}) {
    for (uint64_t seed = 1; seed <= 4; ++seed) {
      GeneratorOptions g;
      g.style = style;
      g.floors = 1;
      g.seed = seed;
      const GeneratedFloor floor = GenerateBuildingFloors(g).front();
      const SurveyScene s = MakeSurveyScene(floor.plan);
      const CmRect& corridor = floor.layout.spaces.front().rect;  // south corridor, or spine
      SurveyOptions survey;
      survey.route.start_near = Eigen::Vector2d(0.005 * (corridor.x0 + corridor.x1),
                                                0.005 * (corridor.y0 + corridor.y1));
      SurveyTargetOptions options;
      options.classes.push_back(SemanticClass::kOther);
      const SurveyTargetSet set = SelectSurveyTargets(*s.scene, s.truth.occupancy, survey,
                                                      options, kSensorHeight, 1);
      SCOPED_TRACE(std::string(ToString(style)) + " seed " + std::to_string(seed) + ": " +
                   set.ToString());
      for (int c = 0; c < kNumSemanticClasses; ++c) {
        EXPECT_GT(set.per_class[static_cast<size_t>(c)], 0u)
            << ToString(static_cast<SemanticClass>(c));
      }
    }
  }
}

TEST(SurveyTargetsTest, CapPerClassIsASeededSubset) {
  const SurveyScene office = MakeOfficeFloor(3);
  const SurveyTargetSet all = Select(office);
  SurveyTargetOptions capped;
  capped.max_per_class = 2;
  const SurveyTargetSet a = Select(office, capped, 1);
  for (int c = 0; c < kNumSemanticClasses; ++c) {
    EXPECT_EQ(a.per_class[static_cast<size_t>(c)],
              std::min<size_t>(2, all.per_class[static_cast<size_t>(c)]));
  }
  EXPECT_EQ(a.capped, all.targets.size() - a.targets.size());
  auto points = [](const SurveyTargetSet& s) {
    std::vector<std::vector<double>> p;
    for (const SurveyTarget& t : s.targets) p.push_back({t.point.x(), t.point.y()});
    std::sort(p.begin(), p.end());
    return p;
  };
  EXPECT_EQ(points(a), points(Select(office, capped, 1)));
  EXPECT_NE(points(a), points(Select(office, capped, 2)));  // 36 walls: 630 pairs to draw from
  // Every capped target is one of the uncapped ones.
  const auto every = points(all);
  for (const auto& p : points(a)) EXPECT_TRUE(std::binary_search(every.begin(), every.end(), p));
}

TEST(SurveyTargetsTest, OnlyTheChosenClassesAndBadOptionsNameTheKey) {
  const SurveyScene room = MakeSurveyScene(testing_util::BoxRoomPlan());
  SurveyTargetOptions doors;
  doors.classes = {SemanticClass::kDoor};
  const SurveyTargetSet set = Select(room, doors);
  ASSERT_EQ(set.targets.size(), 1u);
  EXPECT_EQ(set.targets[0].label, SemanticClass::kDoor);
  SurveyTargetOptions bad;
  bad.spacing_m = 0;
  std::string error;
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_NE(error.find("spacing_m"), std::string::npos);
  EXPECT_THROW(Select(room, bad), InputError);
}

}  // namespace
}  // namespace millimap
