// `millimap bench reconstruct [--model DIR] [--patches N] [--json]`: inference speed of a
// reconstruction model on 64 x 64 patches. Conv timing does not depend on the pixels, so the
// patches are seeded random map patches (free, occupied and unknown cells, a trajectory line).
// Reports, after one warm-up pass each:
//   ms_per_patch_1_thread   one patch at a time on one core (the paper's per-patch latency);
//   ms_per_patch_batched_1_thread   batches of --batch on one core;
//   patches_per_s_2_threads   batches of --batch on two cores.

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "models/reconstruction/reconstruction_model.h"
#include "sim/core/json.h"
#include "sim/core/random.h"
#include "sim/core/ros_map.h"
#include "tools/cli/command_line.h"
#include "tools/cli/number_checks.h"
#include "tools/config/train_config.h"
#include "tools/model_commands/model_commands.h"

namespace millimap::tools {
namespace {

struct BenchPatches {
  std::vector<cv::Mat> radar, trajectory;
};

BenchPatches RandomPatches(int count, int size) {
  BenchPatches p;
  Random random(7);
  const uint8_t levels[3] = {kFreePixel, kOccupiedPixel, kUnknownPixel};
  for (int i = 0; i < count; ++i) {
    cv::Mat radar(size, size, CV_8UC1), trajectory(size, size, CV_8UC1, cv::Scalar(0));
    for (int r = 0; r < size; ++r) {
      for (int c = 0; c < size; ++c) radar.at<uint8_t>(r, c) = levels[random.UniformInt(0, 2)];
    }
    trajectory.row(size / 2).setTo(255);
    p.radar.push_back(radar);
    p.trajectory.push_back(trajectory);
  }
  return p;
}

// Seconds for one pass of Reconstruct over all the patches, `batch` at a time.
double TimePass(const models::ReconstructionModel& model, const BenchPatches& p, int batch) {
  const auto start = std::chrono::steady_clock::now();
  model.Reconstruct(p.radar, p.trajectory, batch);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void AddBenchReconstructCommand(CLI::App& app, CommandContext& /*context*/) {
  struct Flags {
    std::string model = DefaultModelDir();
    int patches = 64, batch = 16;
    bool json = false;
  };
  auto flags = std::make_shared<Flags>();
  CLI::App* bench = CommandGroup(
      app, "bench", "Benchmarks: the speed of the simulators, the mapping and the dataset");
  CLI::App* cmd = bench->add_subcommand("reconstruct", "Inference ms per patch (1 and 2 cores)");
  cmd->add_option("--model", flags->model,
                  "Model directory (default: the shipped one, models/pretrained/reconstruction)");
  cmd->add_option("--patches", flags->patches, "Patches timed (default 64)")->check(AtLeast(1));
  cmd->add_option("--batch", flags->batch, "Patches per forward pass when batched (default 16)")
      ->check(AtLeast(1));
  cmd->add_flag("--json", flags->json, "Print one JSON line");
  cmd->callback([flags] {
    const models::ModelSidecar sidecar =
        config::LoadModelSidecar(flags->model, models::ModelKind::kReconstruction);
    const models::ReconstructionModel model =
        models::ReconstructionModel::Load(flags->model, sidecar);
    const BenchPatches patches = RandomPatches(flags->patches, model.patch_size());
    const double n = flags->patches;
    models::ReconstructionModel::SetThreads(1);
    TimePass(model, patches, 1);
    const double single = TimePass(model, patches, 1) / n * 1e3;
    TimePass(model, patches, flags->batch);
    const double batched = TimePass(model, patches, flags->batch) / n * 1e3;
    models::ReconstructionModel::SetThreads(2);
    TimePass(model, patches, flags->batch);
    const double two = n / TimePass(model, patches, flags->batch);
    if (flags->json) {
      const Json json = {{"patch_px", model.patch_size()},
                         {"patches", flags->patches},
                         {"batch", flags->batch},
                         {"ms_per_patch_1_thread", single},
                         {"ms_per_patch_batched_1_thread", batched},
                         {"patches_per_s_2_threads", two}};
      std::printf("%s\n", JsonLine(json).c_str());
    } else {
      std::printf("%-40s %10.2f ms\n", "per patch, one at a time, 1 core", single);
      std::printf("%-40s %10.2f ms\n", ("per patch, batches of " + std::to_string(flags->batch) +
                                        ", 1 core").c_str(), batched);
      std::printf("%-40s %10.1f /s\n", "patches per second, batched, 2 cores", two);
    }
  });
}

}  // namespace millimap::tools
