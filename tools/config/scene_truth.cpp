#include "tools/config/scene_truth.h"

#include <memory>

#include "sim/core/config_node.h"
#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/core/semantic_class.h"
#include "sim/recording/run_scene.h"
#include "sim/scene/io/scene_loader.h"
#include "tools/config/config_paths.h"
#include "tools/config/construction_config.h"

namespace millimap::config {

std::optional<std::string> RunScenePath(const RecordingReader& run) {
  return FindRunScene(run.header().scene, run.directory(), DataDir());
}

std::optional<RosMap> RasteriseRunScene(const RecordingReader& run,
                                        const GroundTruthOptions& options) {
  const std::optional<std::string> scene = RunScenePath(run);
  if (!scene) {
    MM_LOG_WARN("{}: scene '{}' not found (as given, beside the run, or in {})", run.directory(),
                run.header().scene, DataDir());
    return std::nullopt;
  }
  const ConstructionLibrary library = LoadSceneConstructionLibrary(*scene);
  return RasteriseGroundTruth(LoadSceneMesh(*scene, library), options).occupancy;
}

namespace {

// The run's scene file; InputError naming the run's `scene` key, with `hint`, otherwise.
std::string RequireRunScene(const RecordingReader& run, const std::string& hint) {
  const std::string where = run.directory() + "/recording.yaml: key 'scene'";
  RequireInput(!run.header().scene.empty(), where, "the run names no scene; " + hint);
  const std::optional<std::string> scene = RunScenePath(run);
  RequireInput(scene.has_value(), where,
               "scene file '" + run.header().scene + "' not found (as given, beside the run, " +
                   "or in " + DataDir() + "); " + hint);
  return *scene;
}

}  // namespace

ScoringTruth SceneScoringTruth(const std::string& scene, double resolution, double z_min,
                               double z_max) {
  GroundTruthOptions options;
  options.resolution = resolution;
  options.band_min_z = z_min;
  options.band_max_z = z_max;
  const GroundTruth truth =
      RasteriseGroundTruth(LoadSceneMesh(scene, LoadSceneConstructionLibrary(scene)), options);
  ScoringTruth out;
  out.scene_path = scene;
  out.occupancy = truth.occupancy;
  out.glass = truth.labels == static_cast<uint8_t>(SemanticClass::kGlass);
  return out;
}

ScoringTruth RunScoringTruth(const RecordingReader& run, double resolution, double z_min,
                             double z_max, const std::string& hint) {
  return SceneScoringTruth(RequireRunScene(run, hint), resolution, z_min, z_max);
}

mapping::SceneTruthFunction DatasetSceneTruth() {
  // Loaded once, shared read-only by the threads that map runs.
  auto library = std::make_shared<const ConstructionLibrary>(LoadBundledConstructionLibrary());
  return [library](const RecordingReader& run, const RosMap& grid, double z_min, double z_max) {
    const std::optional<std::string> scene =
        RequireRunScene(run, "give its true map with --truth or use --no-truth");
    mapping::RunTruth truth;
    // A floor plan's `level` is the floor number (scenes/README.md); other scenes are floor 0.
    const ConfigNode root = ConfigNode::LoadFile(*scene);
    if (root.Has("level")) truth.floor = root["level"].As<int>();
    GroundTruthOptions options;
    options.band_min_z = z_min;
    options.band_max_z = z_max;
    // A generated building with drawn constructions names its own library; the others share
    // the bundled one, uncopied.
    const std::string own = SceneConstructionsFile(*scene);
    const TriangleMesh mesh = own.empty() ? LoadSceneMesh(*scene, *library)
                                          : LoadSceneMesh(*scene, LoadConstructionLibrary(own));
    const GroundTruth raster = RasteriseGroundTruth(mesh, OptionsOnGridOf(grid, options));
    truth.image = raster.occupancy.image;
    truth.glass = raster.labels == static_cast<uint8_t>(SemanticClass::kGlass);
    return truth;
  };
}

}  // namespace millimap::config
