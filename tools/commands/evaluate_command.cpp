// `millimap evaluate`: a map scored against the truth, accuracy and coverage apart
// (tools/pipeline/map_scoring.h), or polar images with RadarHD's metric
// (tools/pipeline/polar_scoring.h); printed as a table or one JSON object.
//
//   evaluate --run RUN [--sensor lidar|radar] [--map M.yaml | --poses odom|truth]
//            [--truth T.yaml] [--truth-resolution 0.1]
//   evaluate --map M.yaml --truth T.yaml [--visible-truth]
//   both:    [--tau 0.1,0.2] [--json] [--min-iou V] [--min-fscore V] [--max-chamfer M]
//   evaluate --polar PRED_DIR --truth LIDAR_DIR [--json] [--plot cdf.png] [--out DIR]
//            [--min-pixel 1]
//
// Exit 0 when every gate holds, 1 when one fails, 2 on bad input (a run without true poses or
// without the sensor asked for, a bad map).

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "sim/core/json.h"
#include "sim/core/number_text.h"
#include "tools/cli/number_checks.h"
#include "tools/commands/commands.h"
#include "tools/commands/shared_flags.h"
#include "tools/pipeline/map_scoring.h"
#include "tools/pipeline/polar_scoring.h"

namespace millimap::tools {
namespace {

struct EvaluateFlags {
  pipeline::MapScoringOptions map;
  std::string polar;  // RadarHD-layout predictions, scored against --truth's labels
  std::string plot;   // with --polar: the CDF plot's PNG
  std::string out;    // with --polar: a folder for the scores and the plot
  int min_pixel = 1;  // with --polar: pixels at or above this are points
  bool json = false;
};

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
  std::printf("%-32s %10.2f %8.2f\n", "wall thickness, cells: map / truth",
              e.map_wall_thickness_cells, e.truth_wall_thickness_cells);
  std::printf("%-32s %10.4f\n", "IoU occupied (whole truth)", e.whole.iou_occupied);
  std::printf("%-32s %10lld\n", "cells compared (region)",
              static_cast<long long>(e.region.cells_compared));
}

int RunPolarEvaluate(const EvaluateFlags& f) {
  pipeline::PolarScoringOptions o;
  o.predictions = f.polar;
  o.labels = f.map.truth_path;
  o.min_pixel = f.min_pixel;
  if (!f.plot.empty()) o.plots = {f.plot};
  o.out = f.out;
  o.threads = f.map.threads;
  const pipeline::PolarScore score = pipeline::ScorePolarImages(o);
  if (f.json) {
    std::printf("%s\n", JsonLine(score.json).c_str());
  } else {
    std::printf("%s vs %s: %s\n", o.predictions.c_str(), o.labels.c_str(),
                score.evaluation.ToString().c_str());
  }
  return 0;
}

int RunEvaluate(const EvaluateFlags& f) {
  if (!f.polar.empty()) return RunPolarEvaluate(f);
  const pipeline::MapScore score = pipeline::ScoreMap(f.map);
  if (f.json) {
    std::printf("%s\n", JsonLine(pipeline::MapScoreJson(f.map, score)).c_str());
  } else {
    PrintTable(score.evaluation, score.map_source);
  }
  if (score.Passed()) return 0;
  std::fprintf(stderr, "millimap evaluate: threshold failed:%s\n", score.failures.c_str());
  return 1;
}

}  // namespace

void AddEvaluateCommand(CLI::App& app, CommandContext& context) {
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "Score a map against the truth: coverage, precision / recall / F-score, IoU, Chamfer");
  auto f = std::make_shared<EvaluateFlags>();
  pipeline::MapScoringOptions* o = &f->map;
  o->threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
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
  cmd->add_option("--polar", f->polar,
                  "Score RadarHD-layout polar images (L_/R_<traj>_<i>.png) against --truth's "
                  "labels with RadarHD's metric");
  cmd->add_option("--plot", f->plot, "With --polar: write the per-frame CDF plot (PNG)");
  cmd->add_option("--out", f->out,
                  "With --polar: write DIR/polar_scores.json and DIR/polar_cdf.png (for report)");
  cmd->add_option("--min-pixel", f->min_pixel,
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
  cmd->add_flag("--json", f->json, "Print one JSON object");
  AddAllowIncompleteFlag(cmd, &o->allow_incomplete);
  AddEvaluationGateFlags(cmd, &o->gates);
  AddThreadsFlag(cmd, &o->threads, "Threads casting the observed region (same result)");
  cmd->callback([f, &context] { context.exit_code = RunEvaluate(*f); });
}

}  // namespace millimap::tools
