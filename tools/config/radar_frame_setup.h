#pragma once
// A scene and a radar made ready from their files, for simulating single frames at chosen poses
// (`millimap radar frame`, the Python module's RadarSimulator):
//   TracedScene: the construction library and the scene's triangles in Embree;
//   FrameRadar:  the radar config, its simulator options and a smoke field, over a TracedScene.

#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "sim/radar/radar_simulator.h"
#include "sim/scene/embree/embree_scene.h"
#include "sim/scene/model/construction.h"
#include "sim/smoke/smoke_field.h"

namespace millimap::config {

// Held by pointer: the simulators over it keep references to its members.
struct TracedScene {
  std::string path;
  ConstructionLibrary library;
  std::unique_ptr<EmbreeScene> embree;  // embree->mesh(): the triangles

  // A floor plan, mesh scene or ROS map YAML (LoadSceneMesh), with the construction library at
  // `constructions` (empty: the bundled one). InputError naming the file that is wrong.
  static std::unique_ptr<TracedScene> Load(const std::string& path,
                                           const std::string& constructions = "");
};

class FrameRadar {
 public:
  // `radar_yaml`: a radar config (configs/radar/); `smoke`: clear, visibility=<m>,
  // soot=<g/m^3> or a smoke YAML (LoadSmokeSpecOrConfig). `scene` must outlive this.
  FrameRadar(const TracedScene& scene, const std::string& radar_yaml, const std::string& smoke,
             int threads = 1);

  // One frame of a radar at `world_T_sensor` moving at `velocity_world`, thermal noise from
  // `seed`, the smoke sampled at `time_s`. Thread-safe.
  RadarDetections Simulate(const Eigen::Isometry3d& world_T_sensor,
                           const Eigen::Vector3d& velocity_world, uint64_t seed,
                           double time_s = 0) const;

  const RadarConfig& config() const { return config_; }

 private:
  RadarConfig config_;
  std::unique_ptr<SmokeField> smoke_;
  std::unique_ptr<RadarSimulator> simulator_;
};

}  // namespace millimap::config
