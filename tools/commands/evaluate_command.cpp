// `millimap evaluate --map X.yaml --truth Y.yaml [--json] [--min-iou V] [--max-chamfer M]
//   [--visible-truth]`: a map against a true map (both ROS map_server YAML + image), as milliMap
// and RadarHD report it (mapping/metrics.h). --visible-truth counts only the truth's wall faces
// (mapping/visible_truth.h), what a range sensor can see. The map is resampled onto the truth's grid when their resolution or
// frame differ. Exit 0 when the thresholds hold, 1 when one fails, 2 on bad input.

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>

#include "mapping/metrics.h"
#include "sim/core/error.h"
#include "sim/core/json.h"
#include "sim/core/number_text.h"
#include "sim/core/ros_map_io.h"
#include "tools/cli/number_checks.h"
#include "tools/commands/commands.h"

namespace millimap::tools {
namespace {

struct EvaluateOptions {
  std::string map_path;
  std::string truth_path;
  bool json = false;
  bool visible_truth = false;  // compare against the truth's visible surface only
  double min_iou = -1;                                        // occupied-class IoU; < 0: none
  double max_chamfer = std::numeric_limits<double>::infinity();  // m; inf: none
};

void PrintJson(const mapping::MapMetrics& m, bool pass) {
  const Json json = {{"iou_occupied", m.iou_occupied}, {"iou_free", m.iou_free},
                     {"miou", m.miou},                 {"l1", m.l1},
                     {"chamfer_m", m.chamfer_m},       {"l1_dm", m.l1_dm},
                     {"mod_hausdorff_m", m.mod_hausdorff_m},
                     {"cells_compared", m.cells_compared}, {"pass", pass}};
  std::printf("%s\n", JsonLine(json).c_str());
}

void PrintTable(const mapping::MapMetrics& m) {
  std::printf("%-28s %10.4f\n", "IoU occupied", m.iou_occupied);
  std::printf("%-28s %10.4f\n", "IoU free", m.iou_free);
  std::printf("%-28s %10.4f\n", "mIoU (free, occupied)", m.miou);
  std::printf("%-28s %10.4f\n", "L1 (0 free, 1 occ, 0.5 unk)", m.l1);
  std::printf("%-28s %10.4f m\n", "Chamfer distance", m.chamfer_m);
  std::printf("%-28s %10.4f dm\n", "L1 distance (milliMap)", m.l1_dm);
  std::printf("%-28s %10.4f m\n", "modified Hausdorff", m.mod_hausdorff_m);
  std::printf("%-28s %10lld\n", "cells compared", static_cast<long long>(m.cells_compared));
}

int RunEvaluate(const EvaluateOptions& options) {
  const RosMap map = LoadRosMap(options.map_path);
  const RosMap truth = LoadRosMap(options.truth_path);
  mapping::MapMetrics metrics;
  try {
    metrics = mapping::CompareMaps(map, truth,
                                   options.visible_truth ? mapping::TruthCells::kVisibleSurface
                                                         : mapping::TruthCells::kAll);
  } catch (const InputError& e) {
    ThrowInputError(options.map_path + " vs " + options.truth_path, e.what());
  }
  std::string failures;
  if (options.min_iou >= 0 && !(metrics.iou_occupied >= options.min_iou)) {
    failures += " iou_occupied " + FormatNumber(metrics.iou_occupied) + " < --min-iou " +
                FormatNumber(options.min_iou) + ";";
  }
  if (!(metrics.chamfer_m <= options.max_chamfer)) {
    failures += " chamfer_m " + FormatNumber(metrics.chamfer_m) + " > --max-chamfer " +
                FormatNumber(options.max_chamfer) + ";";
  }
  if (options.json) {
    PrintJson(metrics, failures.empty());
  } else {
    PrintTable(metrics);
  }
  if (failures.empty()) return 0;
  std::fprintf(stderr, "millimap evaluate: threshold failed:%s\n", failures.c_str());
  return 1;
}

}  // namespace

void AddEvaluateCommand(CLI::App& app, CommandContext& context) {
  CLI::App* cmd = app.add_subcommand(
      "evaluate", "Compare a map with a true map: IoU, mIoU, L1, Chamfer, modified Hausdorff");
  auto options = std::make_shared<EvaluateOptions>();
  cmd->add_option("--map", options->map_path, "Map to evaluate (map_server YAML)")->required();
  cmd->add_option("--truth", options->truth_path, "True map (map_server YAML)")->required();
  cmd->add_flag("--json", options->json, "Print one JSON object");
  cmd->add_flag("--visible-truth", options->visible_truth,
                "Count only the truth's occupied cells next to its free space (wall faces, what a "
                "range sensor sees); the inside of thick walls is excluded");
  cmd->add_option("--min-iou", options->min_iou, "Fail (exit 1) below this occupied-class IoU")
      ->check(Between(0, 1));
  cmd->add_option("--max-chamfer", options->max_chamfer, "Fail (exit 1) above this Chamfer, m")
      ->check(AtLeast(0));
  cmd->callback([options, &context] { context.exit_code = RunEvaluate(*options); });
}

}  // namespace millimap::tools
