#include "sim/simulation/rig_randomisation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

namespace millimap {
namespace {

RigRandomisationOptions Ranges() {
  RigRandomisationOptions o;
  o.radar_height_m = {0.25, 0.9};
  o.radar_pitch_deg = {-3, 3};
  o.chain_gain_error_db = {-1, 1};
  o.chain_phase_error_deg = {-30, 30};
  o.noise_figure_db = {14, 17};
  o.roughness_scale = {1, 8};
  o.diffuse_lobe_alpha = {0.5, 4};
  return o;
}

TEST(RigRandomisation, DrawsAreSeededAndWithinTheirRanges) {
  const SimulationOptions base;
  const RigRandomisationOptions o = Ranges();
  std::string error;
  ASSERT_TRUE(o.IsValid(&error)) << error;
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    const RigDraw d = DrawRig(o, base, seed);
    EXPECT_EQ(d.ToYaml(), DrawRig(o, base, seed).ToYaml());
    EXPECT_GE(d.radar_height_m, 0.25);
    EXPECT_LE(d.radar_height_m, 0.9);
    EXPECT_LE(std::abs(d.radar_pitch_deg), 3.0);
    ASSERT_EQ(d.tx_gain_error_db.size(), 3u);
    ASSERT_EQ(d.rx_phase_error_deg.size(), 4u);
    for (double v : d.rx_phase_error_deg) EXPECT_LE(std::abs(v), 30.0);
    EXPECT_GE(d.noise_figure_db, 14.0);
    EXPECT_LE(d.noise_figure_db, 17.0);
    EXPECT_GE(d.roughness_scale, 1.0);
    EXPECT_LE(d.roughness_scale, 8.0);
    EXPECT_GE(d.diffuse_lobe_alpha, 0.5);
    EXPECT_LE(d.diffuse_lobe_alpha, 4.0);
  }
  EXPECT_NE(DrawRig(o, base, 1).ToYaml(), DrawRig(o, base, 2).ToYaml());
}

TEST(RigRandomisation, NothingToDrawKeepsTheConfiguredRig) {
  SimulationOptions base;
  base.radar.link.noise_figure_db = 15;
  const RigDraw d = DrawRig(RigRandomisationOptions{}, base, 3);
  EXPECT_DOUBLE_EQ(d.radar_height_m, base.radar_extrinsic.translation().z());
  EXPECT_DOUBLE_EQ(d.noise_figure_db, 15);
  EXPECT_DOUBLE_EQ(d.roughness_scale, 1);
  EXPECT_TRUE(d.rx_gain_error_db.empty());
}

// The radar 0.35 m up, the lidar 0.1 m above it: drawn to 0.6 m and pitched 2 deg, the radar
// is there, and the lidar rides with it (0.1 m along the radar's pitched z axis above it).
TEST(RigRandomisation, TheLidarRidesWithTheRadarAndTheSurfacesRoughen) {
  SimulationOptions s;
  s.radar_extrinsic = SensorExtrinsic::FromNumbers({0.1, 0, 0.35, 0, 0, 0, 1}, "test");
  s.lidar.mount = Eigen::Isometry3d(Eigen::Translation3d(0.1, 0, 0.45));
  RigDraw d;
  d.radar_height_m = 0.6;
  d.radar_pitch_deg = 2;
  d.rx_phase_error_deg = {0, 10, 20, 30};
  d.noise_figure_db = 16;
  d.roughness_scale = 3;
  d.diffuse_lobe_alpha = 1.5;
  ConstructionLibrary library;
  Construction wall;
  wall.name = "wall";
  wall.roughness_rms_m = 0.0002;
  library.Add(wall);
  ApplyRig(d, &s, &library);
  EXPECT_NEAR(s.radar_extrinsic.translation().z(), 0.6, 1e-12);
  const double half = 1.0 * M_PI / 180.0;  // half the pitch, for the quaternion
  EXPECT_NEAR(s.radar_extrinsic.rotation().y(), std::sin(half), 1e-12);  // qy
  const Eigen::Vector3d lidar = s.lidar.mount.translation();
  const double pitch = 2 * M_PI / 180.0;
  EXPECT_NEAR(lidar.x(), 0.1 + 0.1 * std::sin(pitch), 1e-12);
  EXPECT_NEAR(lidar.z(), 0.6 + 0.1 * std::cos(pitch), 1e-12);
  EXPECT_EQ(s.radar.antenna.rx_phase_error_deg, d.rx_phase_error_deg);
  EXPECT_DOUBLE_EQ(s.radar.link.noise_figure_db, 16);
  EXPECT_DOUBLE_EQ(s.radar_simulator.tracer.diffuse_lobe_alpha, 1.5);
  EXPECT_NEAR(library.Find("wall")->roughness_rms_m, 0.0006, 1e-15);
  RigRandomisationOptions bad = Ranges();
  bad.roughness_scale = {0, 2};
  std::string error;
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_NE(error.find("roughness_scale"), std::string::npos);
}

}  // namespace
}  // namespace millimap
