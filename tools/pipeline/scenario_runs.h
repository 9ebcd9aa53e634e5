#pragma once
// What `stress` and `suite` share: one scenario (a scene, a route mode, a seed, a duration and a
// smoke visibility) simulated into a Recording, and a run's sensor mapped and scored against the
// scene's truth over the region that sensor observed (mapping/map_evaluation.h).

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "mapping/map_evaluation.h"
#include "mapping/recording_mapper.h"
#include "sim/recording/recording_reader.h"
#include "sim/scene/embree/embree_scene.h"
#include "sim/scene/model/construction.h"
#include "sim/simulation/simulation.h"
#include "tools/config/scene_truth.h"
#include "tools/config/simulation_config.h"

namespace millimap::pipeline {

struct Scenario {
  std::string scene_path;      // where the scene is read from
  std::string recorded_scene;  // the scene path written into the run's header (empty: scene_path)
  std::string mode = "robot";  // robot or handheld
  uint64_t seed = 1;
  double duration_s = 60;
  double visibility_m = std::numeric_limits<double>::infinity();  // inf: clear air
  config::SimulationConfigFiles files;  // radar, lidar, trajectory configs (smoke is set here)
  int threads = 2;
};

// "clear" for an infinite visibility, else "visibility=V": the smoke spec `simulate` takes.
std::string SmokeSpec(double visibility_m);

// "inf" or the shortest decimal of V.
std::string VisibilityText(double visibility_m);

// Parses "inf,20,10,5" (inf or clear for clear air): InputError naming `flag` for an empty item,
// a non-numeric one or one not above 0.
std::vector<double> ParseVisibilityList(const std::string& list, const std::string& flag);

// Simulates `scenario` into `run_dir` (removed first) on the loaded scene.
SimulationSummary SimulateScenario(const Scenario& scenario, const TriangleMesh& mesh,
                                   const EmbreeScene& scene, const ConstructionLibrary& library,
                                   const std::string& run_dir);

// The canonical text of the scenario's settings and config files, for a provenance hash.
std::string ScenarioSettings(const Scenario& scenario);

struct SensorScore {
  RosMap map;                      // the sensor's occupancy grid
  mapping::ObservedRegion region;  // from the run's true poses
  mapping::MapEvaluation evaluation;
};

// The truth band every score uses: the lidar map's height slice (mapping/recording_mapper.h).
config::ScoringTruth ScenarioTruth(const std::string& scene_path, double resolution = 0.1);

// `run`'s `sensor` stream mapped with `poses` and scored over its observed region. InputError
// naming the run when it lacks the sensor or the poses.
SensorScore MapAndScore(const RecordingReader& run, mapping::MapSensor sensor,
                        mapping::PoseSource poses, const config::ScoringTruth& truth, int threads);

// The observed region of `run`'s `sensor` (its true poses) on `truth`.
mapping::ObservedRegion RunObservedRegion(const RecordingReader& run, mapping::MapSensor sensor,
                                          const config::ScoringTruth& truth, int threads);

}  // namespace millimap::pipeline
