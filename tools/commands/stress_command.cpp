// `millimap stress --scene S --visibility inf,20,10,5,2,1,0.5 --duration 60 --out DIR
//   [--seed 1] [--mode robot|handheld] [--poses truth|odom] [--model MODEL_DIR]
//   [--gate radar|lidar|both] [--min-fscore V] [--min-iou V] [--max-chamfer M] [--threads N]`:
// the smoke stress test of tools/pipeline/smoke_stress.h (what it simulates, scores and writes
// into DIR), its table printed. The radar is reconstructed by `millimap reconstruct` when --model
// is given. Exit 1 when a gate fails for the gated maps at any visibility, 2 on bad input (e.g. a
// negative visibility).

#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "tools/cli/number_checks.h"
#include "tools/commands/commands.h"
#include "tools/commands/reconstruct_child.h"
#include "tools/commands/shared_flags.h"
#include "tools/pipeline/smoke_stress.h"

namespace millimap::tools {
namespace {

struct StressFlags {
  pipeline::StressOptions options;
  std::string visibility = "inf,20,10,5,2,1,0.5";
  std::string poses = "truth", gate = "radar";
};

void PrintRows(const std::vector<pipeline::StressRow>& rows) {
  std::printf("%-10s %-15s %9s %9s %9s %9s %10s\n", "visibility", "sensor", "coverage", "F@0.1m",
              "F@0.2m", "IoU", "Chamfer m");
  for (const pipeline::StressRow& r : rows) {
    const mapping::MapEvaluation& e = r.evaluation;
    std::printf("%-10s %-15s %9.4f %9.4f %9.4f %9.4f %10.4f\n",
                pipeline::VisibilityText(r.visibility_m).c_str(), r.sensor.c_str(), e.coverage,
                e.FScoreAt(0.1), e.FScoreAt(0.2), e.region.iou_occupied, e.surfaces.chamfer_m);
  }
}

int RunStress(StressFlags f) {
  pipeline::StressOptions& o = f.options;
  o.visibilities_m = pipeline::ParseVisibilityList(f.visibility, "--visibility");
  o.poses = mapping::ParsePoseSource(f.poses, "--poses");
  o.gated = f.gate == "both"    ? pipeline::GatedMaps::kBoth
            : f.gate == "lidar" ? pipeline::GatedMaps::kLidar
                                : pipeline::GatedMaps::kRadar;
  o.reconstruct = ReconstructInChild;
  const pipeline::StressResult result = pipeline::RunStressTest(o);
  PrintRows(result.rows);
  std::printf("%zu visibilities in %.1f s; wrote %s/stress.csv, stress.json, stress.png\n",
              o.visibilities_m.size(), result.wall_s, o.out.c_str());
  if (result.Passed()) return 0;
  std::fprintf(stderr, "millimap stress: gate failed:%s\n", result.failures.c_str());
  return 1;
}

}  // namespace

void AddStressCommand(CLI::App& app, CommandContext& context) {
  CLI::App* cmd = app.add_subcommand(
      "stress", "Smoke stress test: one route at several visibilities, lidar and radar scored");
  auto f = std::make_shared<StressFlags>();
  f->options.scenario.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  cmd->add_option("--scene", f->options.scenario.scene_path,
                  "Scene: floor-plan, mesh-scene or ROS-map YAML")
      ->required();
  cmd->add_option("--out", f->options.out, "Output folder")->required();
  cmd->add_option("--visibility", f->visibility,
                  "Visibilities, m, comma-separated; inf for clear air")
      ->capture_default_str();
  cmd->add_option("--duration", f->options.scenario.duration_s, "Simulated seconds of each run")
      ->check(Above(0))
      ->capture_default_str();
  cmd->add_option("--seed", f->options.scenario.seed, "Seed of the route and the sensors' draws")
      ->capture_default_str();
  cmd->add_option("--mode", f->options.scenario.mode, "robot or handheld")
      ->check(CLI::IsMember({"robot", "handheld"}))
      ->capture_default_str();
  cmd->add_option("--poses", f->poses, "Poses the maps are built with: truth or odom")
      ->check(CLI::IsMember({"truth", "odom"}))
      ->capture_default_str();
  cmd->add_option("--model", f->options.model,
                  "Reconstruction model folder: score `millimap reconstruct`'s map instead of the "
                  "raw radar grid");
  cmd->add_option("--gate", f->gate,
                  "Maps the gates apply to: radar (or its reconstruction), "
                  "lidar or both")
      ->check(CLI::IsMember({"radar", "lidar", "both"}))
      ->capture_default_str();
  AddEvaluationGateFlags(cmd, &f->options.gates);
  AddRunConfigFlags(cmd, &f->options.scenario.files);
  AddThreadsFlag(cmd, &f->options.scenario.threads, "Threads (the output does not depend on it)");
  cmd->callback([f, &context] { context.exit_code = RunStress(*f); });
}

}  // namespace millimap::tools
