// Robot mode on generated floors of both styles, as `simulate --mode robot --duration 60` plans
// it (the floor extruded with the bundled constructions, rasterised at 5 cm, the default coverage
// options): every run drives the 60 s, or covers the whole area it can reach and ends there, and
// that area is the floor's, not one room's.

#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <string>

#include "sim/scene/generator/building_generator.h"
#include "sim/scene/mesh/extrude.h"
#include "sim/scene/truth/ground_truth.h"
#include "sim/trajectory/coverage_route.h"
#include "tools/config/construction_config.h"

namespace millimap {
namespace {

constexpr double kRequestedS = 60;

struct FloorRoute {
  double duration_s = 0;     // of the route, cut at 60 s
  double driven_m = 0;       // in that time
  bool complete = false;     // the route ended within the 60 s, every candidate covered
  double reachable_m2 = 0;   // where the robot's centre can go
  double floor_free_m2 = 0;  // free floor connected to the start (at 5 cm, any clearance)
};

// Free area (m^2) of the raster 4-connected to the cell holding `p`.
double ConnectedFreeArea(const RosMap& map, const Pose2D& p) {
  cv::Mat free = cv::Mat::zeros(map.image.size(), CV_8UC1);
  for (int r = 0; r < free.rows; ++r) {
    for (int c = 0; c < free.cols; ++c) {
      free.at<uint8_t>(r, c) = map.image.at<uint8_t>(r, c) == 254 ? 255 : 0;
    }
  }
  const int col = static_cast<int>((p.x - map.origin.x()) / map.resolution);
  const int row = map.image.rows - 1 - static_cast<int>((p.y - map.origin.y()) / map.resolution);
  cv::Mat mask = cv::Mat::zeros(free.rows + 2, free.cols + 2, CV_8UC1);
  const int filled = cv::floodFill(free, mask, cv::Point(col, row), 128, nullptr, 0, 0, 4);
  return filled * map.resolution * map.resolution;
}

FloorRoute PlanOn(BuildingStyle style, uint64_t seed) {
  static const ConstructionLibrary library = config::LoadConstructionLibrary(
      std::string(MILLIMAP_SOURCE_DIR) + "/configs/constructions.yaml");
  GeneratorOptions generator;
  generator.style = style;
  generator.floors = 1;
  generator.seed = seed;
  const TriangleMesh mesh = ExtrudeFloorPlan(GenerateBuilding(generator).front(), library);
  const RosMap map = RasteriseGroundTruth(mesh, GroundTruthOptions{}).occupancy;
  const CoverageRoute route = PlanCoverageRoute(map, CoverageOptions{});
  FloorRoute f;
  const Trajectory& t = route.trajectory;
  f.complete = t.duration() <= kRequestedS && route.covered == route.candidates;
  f.duration_s = std::min(t.duration(), kRequestedS);
  for (size_t i = 1; i < t.keyframes().size() && t.keyframes()[i].t <= kRequestedS; ++i) {
    const PoseStamped& a = t.keyframes()[i - 1];
    const PoseStamped& b = t.keyframes()[i];
    f.driven_m += std::hypot(b.x - a.x, b.y - a.y);
  }
  f.reachable_m2 = route.reachable_area_m2;
  f.floor_free_m2 = ConnectedFreeArea(map, route.start);
  return f;
}

TEST(GeneratedFloorRouteTest, SlowEverySixtySecondRunDrivesOrCoversTheFloorItCanReach) {
  for (const BuildingStyle style : {BuildingStyle::kOffice, BuildingStyle::kRooms}) {
    for (uint64_t seed = 1; seed <= 20; ++seed) {
      const FloorRoute f = PlanOn(style, seed);
      std::printf("%s seed %2d: %5.1f s, %5.1f m driven%s; robot reaches %5.1f of %5.1f m^2\n",
                  ToString(style), static_cast<int>(seed), f.duration_s, f.driven_m,
                  f.complete ? " (whole reachable area covered)" : "", f.reachable_m2,
                  f.floor_free_m2);
      EXPECT_TRUE(f.duration_s >= 54 || f.complete) << ToString(style) << " seed " << seed;
      EXPECT_GT(f.driven_m, 0) << ToString(style) << " seed " << seed;
      // The floor, not one room: the robot passes every open door (rooms style: 0.84 m and up),
      // so it reaches 48-57 % (rooms) and 55-69 % (office) of the free floor connected to the
      // start; the rest lies within the clearance of walls and furniture, or behind closed
      // doors. With the rooms style's former 0.76 m doors it reached 38 % of it on seed 5, and a
      // robot too wide for the doors is shut in one room, 5-18 % of it.
      EXPECT_GE(f.reachable_m2, 0.45 * f.floor_free_m2) << ToString(style) << " seed " << seed;
    }
  }
}

}  // namespace
}  // namespace millimap
