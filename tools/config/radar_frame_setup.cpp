#include "tools/config/radar_frame_setup.h"

#include "sim/scene/io/scene_loader.h"
#include "tools/config/construction_config.h"
#include "tools/config/radar_config_loader.h"
#include "tools/config/smoke_config.h"

namespace millimap::config {

std::unique_ptr<TracedScene> TracedScene::Load(const std::string& path,
                                               const std::string& constructions) {
  auto scene = std::make_unique<TracedScene>();
  scene->path = path;
  scene->library = LoadSceneConstructionLibrary(path, constructions);
  scene->embree = EmbreeScene::Create(LoadSceneMesh(path, scene->library));
  return scene;
}

FrameRadar::FrameRadar(const TracedScene& scene, const std::string& radar_yaml,
                       const std::string& smoke, int threads)
    : config_(LoadRadarConfig(radar_yaml)),
      smoke_(CreateSmokeField(LoadSmokeSpecOrConfig(smoke))),
      simulator_(std::make_unique<RadarSimulator>(*scene.embree, scene.library, config_,
                                                  LoadRadarSimulatorOptions(radar_yaml), threads)) {
  simulator_->SetSmoke(smoke_.get());
}

RadarDetections FrameRadar::Simulate(const Eigen::Isometry3d& world_T_sensor,
                                     const Eigen::Vector3d& velocity_world, uint64_t seed,
                                     double time_s) const {
  return simulator_->Simulate(world_T_sensor, velocity_world, seed, nullptr, time_s);
}

}  // namespace millimap::config
