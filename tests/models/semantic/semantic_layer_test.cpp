#include "models/semantic/semantic_layer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "models/features/soi.h"
#include "models/semantic/surface_training.h"
#include "sim/radar/synthesis/range_profile_simulator.h"
#include "sim/scene/mesh/extrude.h"
#include "tests/models/semantic/synthetic_sois.h"

namespace millimap::models {
namespace {

// A stud wall whose face is the plane x = 2 (or y = 2 turned), a radar 0.1 m ahead of the body
// origin and 0.35 m up, the body 0.6 m from the face facing it: the placed surface lies within
// one 0.05 m cell of the face.
TEST(SemanticLayer, ASurfacePlacedOnTheMapLandsWithinOneCellOfItsTruePosition) {
  for (bool turned : {false, true}) {
    TriangleMesh mesh;
    if (turned) {
      AddBox({-2, 2.0f, -1}, {2, 2.1f, 3}, "stud", "w", SemanticClass::kWall, &mesh);
    } else {
      AddBox({2.0f, -2, -1}, {2.1f, 2, 3}, "stud", "w", SemanticClass::kWall, &mesh);
    }
    const auto scene = EmbreeScene::Create(mesh);
    ConstructionLibrary library;
    library.Add({"stud",
                 SemanticClass::kWall,
                 {{"plasterboard", 0.0125}, {"air", 0.075}, {"plasterboard", 0.0125}},
                 {},
                 0.0});
    RangeProfileOptions options;
    options.tracer.beam.spacing_deg = 2.0;
    const RangeProfileSimulator simulator(*scene, library, RadarConfig{}, options);
    const Eigen::Isometry3d body_T_sensor(Eigen::Translation3d(0.1, 0, 0.35));
    const double yaw = turned ? M_PI / 2 : 0;
    const Eigen::Vector3d body =
        turned ? Eigen::Vector3d(0.3, 1.4, 0) : Eigen::Vector3d(1.4, 0.3, 0);
    const Eigen::Isometry3d world_T_body =
        Eigen::Translation3d(body) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
    SoiDataset data;
    data.options.width = 6;
    data.bin_m = simulator.range_bin_m();
    std::vector<PoseStamped> poses;
    const Eigen::Quaterniond q(world_T_body.linear());
    for (int i = 0; i < 5; ++i) {
      const double t = 0.1 * i;
      poses.push_back({t, body.x(), body.y(), 0, q.x(), q.y(), q.z(), q.w()});
      const std::vector<float> p = simulator.Profile(world_T_body * body_T_sensor, 10 + i);
      SoiSample s;
      s.start_bin = SoiStart(p, 6, 3, 40);
      ASSERT_GE(s.start_bin, 0);
      s.soi.assign(p.begin() + s.start_bin, p.begin() + s.start_bin + 6);
      s.peak_bin = s.start_bin +
                   static_cast<int>(std::max_element(s.soi.begin(), s.soi.end()) - s.soi.begin());
      s.time = t;
      s.label = SemanticClass::kWall;
      data.samples.push_back(s);
    }
    data.num_groups = 1;
    const SurfaceModel model = TrainFixedSurfaceModel(
        testing::SyntheticSois(3, 3, 1), ClassifierKind::kRsa, Json::object(), 1, 0.92);
    std::vector<SemanticSurface> surfaces = ClassifyStops(model, data);
    ASSERT_EQ(surfaces.size(), 1u);
    EXPECT_EQ(surfaces[0].profiles, 5);
    PlaceSurfaces(poses, SensorExtrinsic::FromIsometry(body_T_sensor), &surfaces);
    ASSERT_TRUE(surfaces[0].placed);
    const Eigen::Vector2d truth = turned ? Eigen::Vector2d(0.3, 2.0) : Eigen::Vector2d(2.0, 0.3);
    EXPECT_LE((surfaces[0].position - truth).norm(), 0.05)
        << "placed at " << surfaces[0].position.transpose() << ", range " << surfaces[0].range_m;
  }
}

TEST(SemanticLayer, StopsWithoutPosesAreNotPlacedAndTheCsvSaysSo) {
  SemanticSurface s;
  s.t_begin = 5;
  s.t_end = 6;
  s.label = 2;
  s.confidence = 0.97;
  std::vector<SemanticSurface> surfaces = {s};
  PlaceSurfaces({{0, 0, 0, 0, 0, 0, 0, 1}, {1, 1, 0, 0, 0, 0, 0, 1}}, SensorExtrinsic(), &surfaces);
  EXPECT_FALSE(surfaces[0].placed);
  const std::string csv = SemanticSurfacesCsv(surfaces);
  EXPECT_NE(csv.find("0,5,6,0,,,glass,0.97"), std::string::npos) << csv;
  RosMap map;
  map.image = cv::Mat(20, 30, CV_8UC1, cv::Scalar(254));
  map.resolution = 0.1;
  const cv::Mat picture = DrawSemanticLayer(map, surfaces, 2);
  EXPECT_EQ(picture.type(), CV_8UC3);
  EXPECT_EQ(picture.rows, 40 + 28);  // the map twice over, and the legend strip
}

}  // namespace
}  // namespace millimap::models
