// `millimap evaluate`: a map scored against the truth, accuracy and coverage apart
// (mapping/map_evaluation.h).
//
//   evaluate --run RUN [--sensor lidar|radar] [--map M.yaml | --poses odom|truth]
//            [--truth T.yaml] [--truth-resolution 0.1]
//   evaluate --map M.yaml --truth T.yaml [--visible-truth]
//   both:    [--tau 0.1,0.2] [--json] [--min-iou V] [--min-fscore V] [--max-chamfer M]
//   evaluate --polar PRED_DIR --truth LIDAR_DIR [--json] [--plot cdf.png] [--out DIR]
//            [--min-pixel 1]
//
// With --polar, RadarHD-layout polar images (an upsampler's L_<traj>_<i>.png, or raw radar
// images R_<traj>_<i>.png) are scored against the lidar labels of the same names with RadarHD's
// metric (mapping/radarhd/polar_evaluation.h): per frame Chamfer and modified Hausdorff, their
// median and mean, and with --plot the CDF of both. --out DIR writes both, as
// DIR/polar_scores.json and DIR/polar_cdf.png (what `report --upsampling DIR` shows).
//
// With --run, the observed region is ray-cast from the run's true sensor poses on the truth
// (mapping/visible_truth.h): the true surfaces the sensor could have seen. The truth is the
// run's scene rasterised at --truth-resolution (or --truth); the map is --map, or the run's
// --sensor stream mapped with --poses. Without --run, the region is the whole truth (its faces
// with --visible-truth). A map of another resolution than the truth is resampled onto the
// truth's grid, and the output says so. Exit 0 when every gate holds, 1 when one fails, 2 on bad
// input (a run without true poses or without the sensor asked for, a bad map).

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "mapping/map_evaluation.h"
#include "mapping/radarhd/polar_evaluation.h"
#include "mapping/recording_mapper.h"
#include "mapping/sensor_track.h"
#include "mapping/visible_truth.h"
#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/core/json.h"
#include "sim/core/log.h"
#include "sim/core/number_text.h"
#include "sim/core/ros_map_io.h"
#include "sim/recording/recording_reader.h"
#include "tools/cli/number_checks.h"
#include "tools/commands/commands.h"
#include "tools/commands/evaluation_gates.h"
#include "tools/commands/line_plot.h"
#include "tools/commands/provenance.h"
#include "tools/commands/scenario_runs.h"
#include "tools/commands/shared_flags.h"
#include "tools/config/scene_truth.h"

namespace millimap::tools {
namespace {

struct EvaluateOptions {
  std::string run;
  std::string sensor = "lidar";
  std::string map_path;
  std::string poses = "odom";  // for a map made here from the run
  std::string truth_path;
  std::string polar;       // RadarHD-layout predictions, scored against --truth's labels
  std::string plot;        // with --polar: the CDF plot's PNG
  std::string out;         // with --polar: a folder for the scores and the plot
  int min_pixel = 1;       // with --polar: pixels at or above this are points
  double truth_resolution = 0.1;  // m, milliMap's grid (Lu et al. 2020)
  bool json = false;
  bool visible_truth = false;  // without --run: the truth's faces only
  bool allow_incomplete = false;
  std::vector<double> taus{0.1, 0.2};
  EvaluationGates gates;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
};

struct Inputs {
  RosMap map;
  std::string map_source;
  config::ScoringTruth truth;
  mapping::ObservedRegion region;
  uint64_t seed = 0;
};

Inputs LoadRunInputs(const EvaluateOptions& o) {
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

Inputs LoadMapInputs(const EvaluateOptions& o) {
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

void PrintTable(const mapping::MapEvaluation& e, const std::string& map_source) {
  if (e.resampled) {
    std::printf("map %s: resolution %s m resampled onto the truth's %s m grid\n",
                map_source.c_str(), FormatNumber(e.map_resolution_m).c_str(),
                FormatNumber(e.truth_resolution_m).c_str());
  }
  std::printf("%-32s %10.4f (%lld of %lld surface cells)\n", "coverage", e.coverage,
              static_cast<long long>(e.seen_surface), static_cast<long long>(e.all_surface));
  for (const mapping::SurfaceFScore& f : e.surfaces.fscores) {
    const std::string label = "tau " + FormatNumber(f.tau_m) + " m: precision / recall / F";
    std::printf("%-32s %10.4f %8.4f %8.4f\n", label.c_str(), f.precision, f.recall, f.fscore);
  }
  std::printf("%-32s %10.4f\n", "IoU occupied (region)", e.region.iou_occupied);
  std::printf("%-32s %10.4f\n", "IoU free (region)", e.region.iou_free);
  std::printf("%-32s %10.4f\n", "mIoU (region)", e.region.miou);
  std::printf("%-32s %10.4f\n", "L1 (0 free, 1 occ, 0.5 unk)", e.region.l1);
  std::printf("%-32s %10.4f dm\n", "L1 distance (milliMap)", e.region.l1_dm);
  std::printf("%-32s %10.4f m\n", "Chamfer distance", e.surfaces.chamfer_m);
  std::printf("%-32s %10.4f m\n", "modified Hausdorff", e.surfaces.mod_hausdorff_m);
  std::printf("%-32s %10.4f\n", "IoU occupied (whole truth)", e.whole.iou_occupied);
  std::printf("%-32s %10lld\n", "cells compared (region)",
              static_cast<long long>(e.region.cells_compared));
}

int RunPolarEvaluate(const EvaluateOptions& o) {
  RequireInput(!o.truth_path.empty(), "--truth", "with --polar: the folder of lidar labels");
  const mapping::PolarEvaluation e =
      mapping::EvaluatePolarImages(o.polar, o.truth_path, o.min_pixel, o.threads);
  if (!o.out.empty()) CreateDirectories(o.out);
  std::vector<std::string> plots;
  if (!o.plot.empty()) plots.push_back(o.plot);
  if (!o.out.empty()) plots.push_back(o.out + "/polar_cdf.png");
  if (!plots.empty()) {
    LinePlot plot;
    plot.title = "RadarHD's metric, per frame (" + std::to_string(e.frames.size()) + " frames)";
    plot.x_label = "distance to the lidar, m";
    plot.y_label = "share of frames";
    std::vector<double> chamfer, mhd;
    for (const mapping::PolarFrameScore& f : e.frames) {
      chamfer.push_back(f.chamfer_m);
      mhd.push_back(f.modified_hausdorff_m);
    }
    plot.series = {CdfSeries("Chamfer", chamfer), CdfSeries("modified Hausdorff", mhd)};
    for (PlotSeries& series : plot.series) series.markers = false;
    plot.y_lo = 0;
    plot.y_hi = 1;
    const cv::Mat image = DrawLinePlot(plot);
    for (const std::string& path : plots) WriteImage(path, image);
  }
  Json json = {{"predictions", o.polar}, {"labels", o.truth_path}, {"min_pixel", o.min_pixel}};
  json.update(e.ToJson());
  if (!o.out.empty()) WriteFileAtomic(o.out + "/polar_scores.json", JsonLine(json) + "\n");
  if (o.json) {
    std::printf("%s\n", JsonLine(json).c_str());
  } else {
    std::printf("%s vs %s: %s\n", o.polar.c_str(), o.truth_path.c_str(), e.ToString().c_str());
  }
  return 0;
}

int RunEvaluate(const EvaluateOptions& o) {
  if (!o.polar.empty()) return RunPolarEvaluate(o);
  const Inputs in = o.run.empty() ? LoadMapInputs(o) : LoadRunInputs(o);
  mapping::EvaluationOptions options;
  options.taus_m = o.taus;
  mapping::MapEvaluation e;
  try {
    e = mapping::EvaluateMap(in.map, in.truth.occupancy, in.region, options);
  } catch (const InputError& error) {
    ThrowInputError(in.map_source + " vs " + in.truth.scene_path, error.what());
  }
  if (e.resampled) {
    MM_LOG_WARN("{}: resolution {} m resampled onto the truth's {} m grid", in.map_source,
                e.map_resolution_m, e.truth_resolution_m);
  }
  const std::string failures = o.gates.Failures(e, o.taus.front());
  if (o.json) {
    Json json = {{"map", in.map_source}, {"truth", in.truth.scene_path}};
    if (!o.run.empty()) {
      json["run"] = o.run;
      json["sensor"] = o.sensor;
    }
    json.update(mapping::EvaluationJson(e));
    json["pass"] = failures.empty();
    Provenance provenance;
    provenance.settings = "evaluate sensor=" + o.sensor + " poses=" + o.poses +
                          " truth_resolution=" + FormatNumber(o.truth_resolution) +
                          " visible_truth=" + (o.visible_truth ? "1" : "0") + " taus=" +
                          Json(o.taus).dump() + (o.allow_incomplete ? " allow_incomplete=1" : "");
    if (!o.run.empty()) provenance.seeds = {in.seed};
    json["provenance"] = provenance.ToJson();
    std::printf("%s\n", JsonLine(json).c_str());
  } else {
    PrintTable(e, in.map_source);
  }
  if (failures.empty()) return 0;
  std::fprintf(stderr, "millimap evaluate: threshold failed:%s\n", failures.c_str());
  return 1;
}

}  // namespace

void AddEvaluateCommand(CLI::App& app, CommandContext& context) {
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "Score a map against the truth: coverage, precision / recall / F-score, IoU, Chamfer");
  auto o = std::make_shared<EvaluateOptions>();
  cmd->add_option("--run", o->run,
                  "Recording: score over the region its sensor could have seen from its true "
                  "poses; the truth is its scene unless --truth is given");
  cmd->add_option("--sensor", o->sensor, "With --run: the sensor whose view and map are scored")
      ->check(CLI::IsMember({"lidar", "radar"}))
      ->capture_default_str();
  cmd->add_option("--map", o->map_path,
                  "Map to score (map_server YAML); with --run, default: the run's --sensor "
                  "mapped with --poses");
  cmd->add_option("--poses", o->poses, "With --run and no --map: poses to map with")
      ->check(CLI::IsMember({"odom", "truth"}))
      ->capture_default_str();
  cmd->add_option("--truth", o->truth_path,
                  "True map (map_server YAML); with --polar, the folder of lidar labels");
  cmd->add_option("--polar", o->polar,
                  "Score RadarHD-layout polar images (L_/R_<traj>_<i>.png) against --truth's "
                  "labels with RadarHD's metric");
  cmd->add_option("--plot", o->plot, "With --polar: write the per-frame CDF plot (PNG)");
  cmd->add_option("--out", o->out,
                  "With --polar: write DIR/polar_scores.json and DIR/polar_cdf.png (for report)");
  cmd->add_option("--min-pixel", o->min_pixel,
                  "With --polar: pixels at or above this are points (1; RadarHD's script: 2)")
      ->check(CLI::Range(1, 255));
  cmd->add_option("--truth-resolution", o->truth_resolution,
                  "With --run and no --truth: cell size the run's scene is rasterised at, m")
      ->check(Above(0))
      ->capture_default_str();
  cmd->add_flag("--visible-truth", o->visible_truth,
                "Without --run: count only the truth's occupied cells next to its free space "
                "(wall faces, what a range sensor sees); the inside of thick walls is excluded");
  cmd->add_option("--tau", o->taus, "F-score tolerances, m, comma-separated")
      ->delimiter(',')
      ->check(Above(0))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "Print one JSON object");
  AddAllowIncompleteFlag(cmd, &o->allow_incomplete);
  AddEvaluationGateFlags(*cmd, o->gates);
  AddThreadsFlag(cmd, &o->threads, "Threads casting the observed region (same result)");
  cmd->callback([o, &context] { context.exit_code = RunEvaluate(*o); });
}

}  // namespace millimap::tools
