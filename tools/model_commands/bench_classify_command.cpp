// `millimap bench classify [--model MODEL_DIR] [--sois 20000] [--batch 30] [--json]`: the speed
// of a surface classifier on one core, in microseconds per SOI: one SOI at a time (as a robot
// classifies each frame), and a stop's profiles at once (--batch). Default model: the shipped
// CNN (models/pretrained/surface_cnn). The SOIs are drawn from the model's own standardisation
// statistics (seeded), so no run is needed. milliMap: 0.02 ms a frame on a netbook.

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "models/semantic/surface_model.h"
#include "sim/core/error.h"
#include "sim/core/random.h"
#include "tools/cli/number_checks.h"
#include "tools/model_commands/model_commands.h"

namespace millimap::tools {
namespace {

// Microseconds per SOI of Probabilities over `sois` rows of `x`, `batch` rows a call.
double MicrosecondsPerSoi(const models::SurfaceModel& model, const models::FeatureMatrix& x,
                          int batch) {
  models::FeatureMatrix part;
  part.cols = x.cols;
  const auto start = std::chrono::steady_clock::now();
  double sink = 0;
  for (int begin = 0; begin < x.rows; begin += batch) {
    part.rows = std::min(batch, x.rows - begin);
    part.values.assign(x.row(begin), x.row(begin) + static_cast<size_t>(part.rows) * x.cols);
    sink += model.Probabilities(part)[0];
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (sink < -1) std::printf("%f\n", sink);  // keeps the calls from being optimised away
  return 1e6 * seconds / x.rows;
}

}  // namespace

void AddBenchClassifyCommand(CLI::App& app, CommandContext& context) {
  CLI::App* bench = CommandGroup(app, "bench", "Measure the speed of the simulators");
  CLI::App* cmd = bench->add_subcommand(
      "classify", "Time the surface classifier on one core: microseconds per SOI");
  struct Flags {
    std::string model = DefaultSurfaceModelDir();
    int sois = 20000, batch = 30;
    bool json = false;
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("--model", flags->model, "Model folder")->capture_default_str();
  cmd->add_option("--sois", flags->sois, "SOIs timed")
      ->check(Between(1, 1e7))
      ->capture_default_str();
  cmd->add_option("--batch", flags->batch, "SOIs a call in the batched timing (a stop's)")
      ->check(Between(1, 1e5))
      ->capture_default_str();
  cmd->add_flag("--json", flags->json, "Print the figures as JSON");
  cmd->callback([flags, &context] {
    const models::SurfaceModel model = models::SurfaceModel::Load(flags->model);
    models::SetClassifierThreads(1);
    const models::SurfaceModelInfo& info = model.info();
    models::FeatureMatrix x;
    x.rows = flags->sois;
    x.cols = info.soi.width;
    Random random(1);
    for (int i = 0; i < x.rows; ++i) {
      for (int c = 0; c < x.cols; ++c) {
        const double mean = info.mean.empty() ? 60.0 : info.mean[c];
        const double sd = info.stddev.empty() ? 10.0 : info.stddev[c];
        x.values.push_back(static_cast<float>(random.Normal(mean, sd)));
      }
    }
    MicrosecondsPerSoi(model, x, flags->batch);  // warm-up
    const double single = MicrosecondsPerSoi(model, x, 1);
    const double batched = MicrosecondsPerSoi(model, x, flags->batch);
    const char* kind = models::ToString(info.kind);
    if (flags->json) {
      const Json j = {{"classifier", kind},    {"model", flags->model},
                      {"soi_width", x.cols},   {"sois", x.rows},
                      {"threads", 1},          {"us_per_soi_single", single},
                      {"batch", flags->batch}, {"us_per_soi_batched", batched}};
      std::printf("%s\n", JsonLine(j).c_str());
    } else {
      std::printf(
          "%s (SOI width %d) on one core: %.2f us per SOI one at a time, %.2f us per SOI "
          "in batches of %d (%d SOIs)\n",
          kind, x.cols, single, batched, flags->batch, x.rows);
    }
    context.exit_code = 0;
  });
}

}  // namespace millimap::tools
