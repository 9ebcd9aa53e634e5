#include "tools/pipeline/scenario_runs.h"

#include <cmath>
#include <filesystem>

#include "mapping/sensor_track.h"
#include "sim/core/error.h"
#include "sim/core/number_text.h"
#include "tools/pipeline/provenance.h"

namespace millimap::pipeline {

std::string SmokeSpec(double visibility_m) {
  return std::isinf(visibility_m) ? "clear" : "visibility=" + FormatNumber(visibility_m);
}

std::string VisibilityText(double visibility_m) {
  return std::isinf(visibility_m) ? "inf" : FormatNumber(visibility_m);
}

std::vector<double> ParseVisibilityList(const std::string& list, const std::string& flag) {
  std::vector<double> out;
  size_t start = 0;
  while (start <= list.size()) {
    size_t end = list.find(',', start);
    if (end == std::string::npos) end = list.size();
    const std::string item = list.substr(start, end - start);
    if (item == "inf" || item == "clear") {
      out.push_back(std::numeric_limits<double>::infinity());
    } else {
      const std::optional<double> v = ParseNumber(item);
      if (!v || !(*v > 0) || !std::isfinite(*v)) {
        ThrowInputError(flag,
                        "expected visibilities in metres above 0 (or inf for clear air), "
                        "comma-separated; got '" +
                            item + "' in '" + list + "'");
      }
      out.push_back(*v);
    }
    start = end + 1;
  }
  return out;
}

SimulationSummary SimulateScenario(const Scenario& scenario, const TriangleMesh& mesh,
                                   const EmbreeScene& scene, const ConstructionLibrary& library,
                                   const std::string& run_dir) {
  config::SimulationConfigFiles files = scenario.files;
  files.smoke = SmokeSpec(scenario.visibility_m);
  files.mode = scenario.mode;
  SimulationOptions options = config::LoadSimulationOptions(files);
  options.scene_path =
      scenario.recorded_scene.empty() ? scenario.scene_path : scenario.recorded_scene;
  options.duration_s = scenario.duration_s;
  options.threads = scenario.threads;
  options.seed = scenario.seed;
  std::filesystem::remove_all(run_dir);
  return RunSimulation(mesh, scene, library, options, run_dir);
}

std::string ScenarioSettings(const Scenario& s) {
  return "scenario mode=" + s.mode + " seed=" + std::to_string(s.seed) +
         " duration=" + FormatNumber(s.duration_s) + " smoke=" + SmokeSpec(s.visibility_m) + "\n" +
         ConfigFileText(s.scene_path) + ConfigFileText(s.files.radar) +
         ConfigFileText(s.files.lidar) + ConfigFileText(s.files.trajectory);
}

config::ScoringTruth ScenarioTruth(const std::string& scene_path, double resolution) {
  const mapping::RecordingMapOptions slice;
  return config::SceneScoringTruth(scene_path, resolution, slice.lidar_z_min, slice.lidar_z_max);
}

mapping::ObservedRegion RunObservedRegion(const RecordingReader& run, mapping::MapSensor sensor,
                                          const config::ScoringTruth& truth, int threads) {
  const std::vector<mapping::Pose2> poses =
      mapping::PosesOf(mapping::SensorTrack(run, sensor, mapping::PoseSource::kTruth));
  return mapping::ComputeObservedRegion(truth.occupancy, truth.glass, poses,
                                        mapping::ViewOf(sensor), threads);
}

SensorScore MapAndScore(const RecordingReader& run, mapping::MapSensor sensor,
                        mapping::PoseSource poses, const config::ScoringTruth& truth, int threads) {
  mapping::RecordingMapOptions options;
  options.sensor = sensor;
  options.poses = poses;
  SensorScore score;
  score.map = mapping::MapRecording(run, options).grid.ToRosMap();
  score.region = RunObservedRegion(run, sensor, truth, threads);
  score.evaluation = mapping::EvaluateMap(score.map, truth.occupancy, score.region);
  return score;
}

}  // namespace millimap::pipeline
