#pragma once
// A run's scene as ground truth, for the commands that score or pair a run against it
// (`dataset`, `bench dataset`, `radar stats`, `evaluate`, `stress`, `suite`): the scene found by
// FindRunScene
// (sim/recording/run_scene.h) with DataDir() as the data folder, loaded with the bundled
// construction library and rasterised (sim/scene/truth/ground_truth.h).

#include <opencv2/core.hpp>

#include <optional>
#include <string>

#include "mapping/dataset/dataset_runs.h"
#include "sim/core/ros_map.h"
#include "sim/recording/recording_reader.h"
#include "sim/scene/truth/ground_truth.h"

namespace millimap::config {

// The run's scene file, or nothing when the header names none or it is not found.
std::optional<std::string> RunScenePath(const RecordingReader& run);

// The run's scene rasterised with `options`, or nothing (with a warning naming the run) when
// its scene is not found.
std::optional<RosMap> RasteriseRunScene(const RecordingReader& run,
                                        const GroundTruthOptions& options);

// A scene's truth for scoring maps: occupancy on a grid whose origin lies on a multiple of the
// resolution (so it shares cell boundaries with the occupancy grids of mapping/), and the
// glass panes among its occupied cells (the lidar sees through them).
struct ScoringTruth {
  std::string scene_path;
  RosMap occupancy;  // map_saver pixels, origin yaw 0
  cv::Mat glass;     // CV_8UC1, 255 at the glass cells
};

// The scene file `scene` rasterised at `resolution` m over the height band [z_min, z_max] m.
ScoringTruth SceneScoringTruth(const std::string& scene, double resolution, double z_min,
                               double z_max);

// The same for a run's scene. Throws InputError naming the run's `scene` key when the run
// names no scene or it is not found (`hint` says what to do instead, e.g. "give --truth").
ScoringTruth RunScoringTruth(const RecordingReader& run, double resolution, double z_min,
                             double z_max, const std::string& hint);

// For BuildDatasetRuns: the run's scene rasterised on the lidar map's grid over its height
// slice, with its glass panes, and the floor plan's `level` as the floor number (other scenes
// are floor 0). Throws
// InputError naming the run's `scene` key when the run names no scene or it is not found.
mapping::SceneTruthFunction DatasetSceneTruth();

}  // namespace millimap::config
