#include "tools/pipeline/suite_export.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "mapping/map_evaluation.h"
#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/core/log.h"
#include "sim/core/number_text.h"
#include "sim/core/ros_map_io.h"
#include "sim/scene/generator/building_files.h"
#include "sim/scene/io/floor_plan_io.h"
#include "sim/scene/io/ros_map_import.h"
#include "sim/scene/io/scene_loader.h"
#include "tools/config/config_paths.h"
#include "tools/config/construction_config.h"
#include "tools/pipeline/provenance.h"
#include "tools/pipeline/scenario_runs.h"

namespace millimap::pipeline {
namespace {

constexpr double kClear = std::numeric_limits<double>::infinity();

// The suite's scenes: a generated building's ground floor (style and seed), or a bundled real
// ROS map vectorised as `scene import --map` does.
struct SceneSpec {
  std::string id;
  std::optional<BuildingStyle> style;  // generated, else `map`
  std::string map;
  uint64_t seed = 0;
};
const std::vector<SceneSpec>& SuiteScenes() {
  static const std::vector<SceneSpec> scenes = {
      {"office", BuildingStyle::kOffice, "", 7},
      {"rooms", BuildingStyle::kRooms, "", 3},
      {"small_house", std::nullopt, "scenes/maps/small_house.yaml", 0},
  };
  return scenes;
}

struct RunSpec {
  std::string id, scene, mode;
  uint64_t seed;
  double visibility_m;
};
const std::vector<RunSpec>& SuiteRuns() {
  static const std::vector<RunSpec> runs = {
      {"office_clear", "office", "robot", 1, kClear},
      {"office_smoke_5m", "office", "robot", 1, 5},
      {"office_smoke_1m", "office", "robot", 1, 1},
      {"office_handheld", "office", "handheld", 2, kClear},
      {"rooms_clear", "rooms", "robot", 1, kClear},
      {"small_house_clear", "small_house", "robot", 1, kClear},
  };
  return runs;
}

GeneratorOptions GeneratorFor(BuildingStyle style, uint64_t seed) {
  GeneratorOptions options;
  options.style = style;
  options.floors = 1;
  options.seed = seed;
  return options;
}

// Writes the scene's floor plan and truth into the suite; returns its entry.
SuiteScene ExportScene(const SceneSpec& spec, const std::string& dir, double resolution) {
  namespace fs = std::filesystem;
  SuiteScene scene;
  scene.id = spec.id;
  scene.file = "scenes/" + spec.id + ".yaml";
  const std::string file = dir + "/" + scene.file;
  if (spec.style) {
    const std::string work = dir + "/scenes/" + spec.id + "_building";
    const std::vector<std::string> floors =
        SaveGeneratedBuilding(GeneratorFor(*spec.style, spec.seed), work);
    fs::rename(floors.front(), file);
    fs::remove_all(work);
    scene.source = std::string("scene generate --style ") + ToString(*spec.style) +
                   " --floors 1 --seed " + std::to_string(spec.seed) + " (floor 0)";
  } else {
    RosMapImportOptions options;
    options.name = spec.id;
    SaveFloorPlan(file, ImportRosMap(LoadRosMap(config::DataDir() + "/" + spec.map), options));
    scene.source = "scene import --map " + spec.map;
  }
  const config::ScoringTruth truth = ScenarioTruth(file, resolution);
  scene.truth = "truth/" + spec.id + ".yaml";
  scene.glass = "truth/" + spec.id + "_glass.png";
  SaveRosMap(dir + "/" + scene.truth, truth.occupancy, "png");
  WriteImage(dir + "/" + scene.glass, truth.glass);
  return scene;
}

}  // namespace

std::vector<std::string> SuiteRunIds() {
  std::vector<std::string> ids;
  for (const RunSpec& r : SuiteRuns()) ids.push_back(r.id);
  return ids;
}

SuiteManifest ExportSuite(const SuiteExportOptions& f) {
  RequireInput(f.duration_s > 0, "suite export", "the duration must be above 0 s");
  RequireInput(f.threads >= 1, "suite export", "threads must be at least 1");
  for (const std::string& id : f.only) {
    bool known = false;
    for (const RunSpec& r : SuiteRuns()) known |= r.id == id;
    if (!known) throw InputError("--only: no suite run '" + id + "'");
  }
  const auto wanted = [&f](const std::string& id) {
    return f.only.empty() || std::find(f.only.begin(), f.only.end(), id) != f.only.end();
  };
  CreateDirectories(f.out);
  SuiteManifest manifest;
  std::string settings = "suite duration=" + FormatNumber(f.duration_s) + "\n";
  const ConstructionLibrary library = config::LoadBundledConstructionLibrary();
  for (const SceneSpec& spec : SuiteScenes()) {
    bool used = false;
    for (const RunSpec& r : SuiteRuns()) used |= r.scene == spec.id && wanted(r.id);
    if (!used) continue;
    const SuiteScene scene = ExportScene(spec, f.out, manifest.truth_resolution_m);
    manifest.scenes.push_back(scene);
    const std::string scene_file = f.out + "/" + scene.file;
    const TriangleMesh mesh = LoadSceneMesh(scene_file, library);
    const auto embree = EmbreeScene::Create(mesh);
    const config::ScoringTruth truth = ScenarioTruth(scene_file, manifest.truth_resolution_m);
    for (const RunSpec& spec_run : SuiteRuns()) {
      if (spec_run.scene != spec.id || !wanted(spec_run.id)) continue;
      Scenario scenario;
      scenario.scene_path = scene_file;
      scenario.recorded_scene = "../../" + scene.file;  // the run finds it from its own folder
      scenario.mode = spec_run.mode;
      scenario.seed = spec_run.seed;
      scenario.duration_s = f.duration_s;
      scenario.visibility_m = spec_run.visibility_m;
      scenario.threads = f.threads;
      settings += ScenarioSettings(scenario);
      SuiteRun run;
      run.id = spec_run.id;
      run.scene = spec.id;
      run.mode = spec_run.mode;
      run.seed = spec_run.seed;
      run.duration_s = f.duration_s;
      run.visibility_m = spec_run.visibility_m;
      run.run = "runs/" + run.id;
      SimulateScenario(scenario, mesh, *embree, library, f.out + "/" + run.run);
      const RecordingReader reader = RecordingReader::Open(f.out + "/" + run.run);
      for (const mapping::MapSensor sensor :
           {mapping::MapSensor::kLidar, mapping::MapSensor::kRadar}) {
        const std::string name = mapping::ToString(sensor);
        const SensorScore score =
            MapAndScore(reader, sensor, mapping::PoseSource::kOdometry, truth, f.threads);
        SuiteRegion region{"regions/" + run.id + "_" + name + ".yaml", score.region.all_surface};
        SaveRosMap(f.out + "/" + region.file, mapping::RegionMap(truth.occupancy, score.region),
                   "png");
        SaveRosMap(f.out + "/golden/" + name + "/" + run.id + ".yaml", score.map, "png");
        run.regions[name] = region;
        run.golden[name] = mapping::EvaluationJson(score.evaluation);
        MM_LOG_INFO("suite {}: our {} map F@0.1 {:.3f}, coverage {:.3f}", run.id, name,
                    score.evaluation.FScoreAt(0.1), score.evaluation.coverage);
      }
      manifest.runs.push_back(std::move(run));
    }
  }
  Provenance provenance;
  provenance.settings = settings;
  for (const SuiteRun& r : manifest.runs) provenance.seeds.push_back(r.seed);
  manifest.provenance = provenance.ToJson();
  WriteFileAtomic(f.out + "/suite.json", ManifestJson(manifest).dump(2) + "\n");
  MM_LOG_INFO("suite: {} scenes, {} runs -> {}/suite.json", manifest.scenes.size(),
              manifest.runs.size(), f.out);
  return manifest;
}

}  // namespace millimap::pipeline
