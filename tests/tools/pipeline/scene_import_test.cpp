// Scenes made from outside data (tools/pipeline/scene_import.h): a ROS map of a square room
// becomes a floor plan whose raster is the map again, named after the file; bad inputs name
// their flag and write nothing.

#include "tools/pipeline/scene_import.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <filesystem>

#include "sim/core/ros_map_io.h"
#include "sim/scene/io/floor_plan_io.h"
#include "tests/support/input_error.h"
#include "tests/support/test_folder.h"
#include "tools/config/construction_config.h"

namespace millimap::pipeline {
namespace {

namespace fs = std::filesystem;

// A 4 m square room, walls 0.2 m thick, in a 5 m map of 0.05 m cells.
std::string SaveRoomMap(const std::string& dir) {
  RosMap map;
  map.resolution = 0.05;
  map.image = cv::Mat(100, 100, CV_8UC1, cv::Scalar(kFreePixel));
  cv::rectangle(map.image, cv::Point(10, 10), cv::Point(89, 89), cv::Scalar(kOccupiedPixel), 4);
  SaveRosMap(dir + "/room_map.yaml", map);
  return dir + "/room_map.yaml";
}

TEST(ImportMapScene, TheRoomsWallsRasteriseBackOntoTheMap) {
  const std::string dir = testing::TestFolder();
  SceneImportOptions o;
  o.map = SaveRoomMap(dir);
  o.out = dir + "/room.yaml";
  const MapSceneImport result = ImportMapScene(o, config::LoadBundledConstructionLibrary());
  EXPECT_GE(result.stats.walls, 1);  // the ring may come out as one closed chain
  EXPECT_EQ(result.stats.objects, 0);
  EXPECT_GT(result.triangles, 0u);
  EXPECT_GT(result.occupied_iou, 0.8);
  const FloorPlan plan = LoadFloorPlan(o.out);
  EXPECT_EQ(plan.name, "room_map") << "named after the map's file";
}

TEST(ImportMapScene, AnUnknownConstructionNamesItsFlagAndWritesNothing) {
  const std::string dir = testing::TestFolder();
  SceneImportOptions o;
  o.map = SaveRoomMap(dir);
  o.out = dir + "/room.yaml";
  o.map_options.construction = "cardboard";
  const std::string error = testing::InputErrorOf(
      [&] { ImportMapScene(o, config::LoadBundledConstructionLibrary()); });
  EXPECT_NE(error.find("--construction"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(o.out));
}

TEST(ImportMeshScene, BadOptionsNameTheirFlag) {
  const ConstructionLibrary library = config::LoadBundledConstructionLibrary();
  SceneImportOptions o;
  o.mesh = "room.obj";
  o.out = testing::TestFolder() + "/room.yaml";
  EXPECT_NE(testing::InputErrorOf([&] { ImportMeshScene(o, library); }).find("--materials"),
            std::string::npos);
  o.materials = "table.yaml";
  o.up_axis = "x";
  EXPECT_NE(testing::InputErrorOf([&] { ImportMeshScene(o, library); }).find("--up-axis"),
            std::string::npos);
  o.up_axis = "y";
  o.scale = 0;
  EXPECT_NE(testing::InputErrorOf([&] { ImportMeshScene(o, library); }).find("--scale"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(o.out));
}

}  // namespace
}  // namespace millimap::pipeline
