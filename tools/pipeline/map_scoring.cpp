#include "tools/pipeline/map_scoring.h"

#include "mapping/recording_mapper.h"
#include "mapping/visible_truth.h"
#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/core/number_text.h"
#include "sim/core/ros_map_io.h"
#include "sim/recording/recording_reader.h"
#include "tools/config/scene_truth.h"
#include "tools/pipeline/provenance.h"
#include "tools/pipeline/scenario_runs.h"

namespace millimap::pipeline {
namespace {

struct Inputs {
  RosMap map;
  std::string map_source;
  config::ScoringTruth truth;
  mapping::ObservedRegion region;
  uint64_t seed = 0;
};

Inputs LoadRunInputs(const MapScoringOptions& o) {
  const RecordingReader run = RecordingReader::Open(o.run, AllowIncomplete(o.allow_incomplete));
  const mapping::MapSensor sensor = mapping::ParseMapSensor(o.sensor, "--sensor");
  // The observed region needs where the sensor truly was.
  mapping::RequireSensorAndPoses(run, sensor, mapping::PoseSource::kTruth);
  mapping::RecordingMapOptions map_options;
  map_options.sensor = sensor;
  map_options.poses = mapping::ParsePoseSource(o.poses, "--poses");
  Inputs in;
  in.seed = run.header().seed;
  if (!o.map_path.empty()) {
    in.map = LoadRosMap(o.map_path);
    in.map_source = o.map_path;
  } else {
    mapping::RequireSensorAndPoses(run, sensor, map_options.poses);
    in.map = mapping::MapRecording(run, map_options).grid.ToRosMap();
    in.map_source = o.run + " (" + o.sensor + ", " + o.poses + " poses)";
  }
  if (!o.truth_path.empty()) {
    in.truth.occupancy = LoadRosMap(o.truth_path);
    in.truth.scene_path = o.truth_path;
  } else {
    in.truth = config::RunScoringTruth(run, o.truth_resolution, map_options.lidar_z_min,
                                       map_options.lidar_z_max, "give its true map with --truth");
  }
  in.region = RunObservedRegion(run, sensor, in.truth, o.threads);
  return in;
}

Inputs LoadMapInputs(const MapScoringOptions& o) {
  if (o.map_path.empty() || o.truth_path.empty()) {
    throw InputError("evaluate: give --run RUN, or both --map X.yaml and --truth Y.yaml");
  }
  Inputs in;
  in.map = LoadRosMap(o.map_path);
  in.map_source = o.map_path;
  in.truth.occupancy = LoadRosMap(o.truth_path);
  in.truth.scene_path = o.truth_path;
  in.region = mapping::WholeTruthRegion(in.truth.occupancy, cv::Mat(), o.visible_truth, false);
  return in;
}

}  // namespace

MapScore ScoreMap(const MapScoringOptions& o) {
  const Inputs in = o.run.empty() ? LoadMapInputs(o) : LoadRunInputs(o);
  mapping::EvaluationOptions options;
  options.taus_m = o.taus;
  MapScore score;
  score.map_source = in.map_source;
  score.truth_source = in.truth.scene_path;
  score.seed = in.seed;
  try {
    score.evaluation = mapping::EvaluateMap(in.map, in.truth.occupancy, in.region, options);
  } catch (const InputError& error) {
    ThrowInputError(in.map_source + " vs " + in.truth.scene_path, error.what());
  }
  if (score.evaluation.resampled) {
    MM_LOG_WARN("{}: resolution {} m resampled onto the truth's {} m grid", in.map_source,
                score.evaluation.map_resolution_m, score.evaluation.truth_resolution_m);
  }
  score.failures = o.gates.Failures(score.evaluation, o.taus.front());
  return score;
}

Json MapScoreJson(const MapScoringOptions& o, const MapScore& score) {
  Json json = {{"map", score.map_source}, {"truth", score.truth_source}};
  if (!o.run.empty()) {
    json["run"] = o.run;
    json["sensor"] = o.sensor;
  }
  json.update(mapping::EvaluationJson(score.evaluation));
  json["pass"] = score.Passed();
  Provenance provenance;
  provenance.settings = "evaluate sensor=" + o.sensor + " poses=" + o.poses +
                        " truth_resolution=" + FormatNumber(o.truth_resolution) +
                        " visible_truth=" + (o.visible_truth ? "1" : "0") +
                        " taus=" + Json(o.taus).dump() +
                        (o.allow_incomplete ? " allow_incomplete=1" : "");
  if (!o.run.empty()) provenance.seeds = {score.seed};
  json["provenance"] = provenance.ToJson();
  return json;
}

}  // namespace millimap::pipeline
