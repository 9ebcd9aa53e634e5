#include "tools/model_commands/reconstruction_experiment.h"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "mapping/dataset/dataset_runs.h"
#include "mapping/dataset/manifest.h"
#include "millimap_version.h"
#include "models/reconstruction/training.h"
#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/core/number_text.h"
#include "sim/recording/recording_reader.h"
#include "tools/config/config_paths.h"
#include "tools/config/scene_truth.h"
#include "tools/config/train_config.h"
#include "tools/model_commands/experiment_scoring.h"

extern char** environ;

namespace millimap::tools {
namespace {
namespace fs = std::filesystem;

// Runs `millimap ARGS...` (the program beside this one) and waits; a failure is an internal
// error of the experiment, with the command in its message.
void RunMillimap(const std::vector<std::string>& args) {
  const std::string program = (fs::read_symlink("/proc/self/exe").parent_path() / "millimap").string();
  std::vector<std::string> all = {program};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  std::string line;
  for (std::string& a : all) {
    argv.push_back(a.data());
    line += (line.empty() ? "" : " ") + a;
  }
  argv.push_back(nullptr);
  MM_LOG_INFO("experiment: {}", line);
  pid_t pid = 0;
  if (posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    throw std::runtime_error("cannot start " + program + ": " + std::strerror(errno));
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("experiment step failed (exit " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                             "): " + line);
  }
}

bool CompleteRun(const std::string& dir) {
  if (!fs::is_regular_file(dir + "/recording.yaml")) return false;
  return RecordingReader::Open(dir).header().complete;
}

// The floor plans of a generated building, `millimap scene generate` skipped when present.
std::vector<std::string> Building(const std::string& style, int floors, uint64_t seed,
                                  const std::string& dir) {
  std::vector<std::string> plans;
  for (int level = 0; level < floors; ++level) {
    plans.push_back(dir + "/floor_" + std::to_string(level) + ".yaml");
  }
  const bool present = std::all_of(plans.begin(), plans.end(),
                                    [](const std::string& p) { return fs::is_regular_file(p); });
  if (!present) {
    RunMillimap({"scene", "generate", "--style", style, "--floors", std::to_string(floors),
                 "--seed", std::to_string(seed), "--out", dir, "--quiet"});
  }
  return plans;
}

std::string Simulate(const std::string& scene, const std::string& out, uint64_t seed,
                     double duration_s, int threads) {
  if (!CompleteRun(out)) {
    std::vector<std::string> args = {"simulate", "--scene", scene, "--seed", std::to_string(seed),
                                     "--out", out, "--threads", std::to_string(threads),
                                     "--force", "--quiet"};
    if (duration_s > 0) {
      args.push_back("--duration");
      args.push_back(FormatNumber(duration_s));
    }
    RunMillimap(args);
  }
  return out;
}

struct ExperimentData {
  std::string training_set;
  std::vector<TestSet> tests;
};

ExperimentData PrepareData(const ExperimentPlan& plan) {
  const std::string runs = plan.work + "/runs";
  const std::vector<std::string> a =
      Building("office", plan.office_floors, plan.seed, plan.work + "/building_a");
  const std::vector<std::string> b =
      Building("rooms", plan.rooms_floors, plan.seed + 1, plan.work + "/building_b");
  std::vector<std::string> train_runs, a_test, b_test, real;
  for (size_t i = 0; i < a.size(); ++i) {
    const std::string run = Simulate(a[i], runs + "/a_floor_" + std::to_string(i),
                                     plan.seed + 10 + i, plan.floor_duration_s, plan.threads);
    (i + 1 < a.size() ? train_runs : a_test).push_back(run);
  }
  for (size_t i = 0; i < b.size(); ++i) {
    b_test.push_back(Simulate(b[i], runs + "/b_floor_" + std::to_string(i), plan.seed + 20 + i,
                              plan.floor_duration_s, plan.threads));
  }
  ExperimentData data;
  data.training_set = plan.work + "/dataset_a";
  if (!fs::is_regular_file(data.training_set + "/" + mapping::kManifestFile)) {
    std::vector<std::string> args = {"dataset", "--runs"};
    args.insert(args.end(), train_runs.begin(), train_runs.end());
    args.insert(args.end(), {"--out", data.training_set, "--target-pairs",
                             std::to_string(plan.target_pairs), "--seed", std::to_string(plan.seed),
                             "--threads", std::to_string(plan.threads), "--quiet"});
    RunMillimap(args);
  }
  data.tests.push_back({"cross-floor (office A, unseen floor)", a_test, {}});
  data.tests.push_back({"cross-building (rooms B)", b_test, {}});
  if (plan.real_plans) {
    for (const char* name : {"small_house", "willow-full"}) {
      const std::string scene = config::DataDir() + "/scenes/maps/" + name + ".yaml";
      data.tests.push_back({std::string("real floor plan: ") + name,
                            {Simulate(scene, runs + "/" + name, plan.seed + 30,
                                      plan.real_duration_s, plan.threads)},
                            {}});
    }
  }
  mapping::DatasetRunOptions options;
  options.threads = plan.threads;
  for (TestSet& test : data.tests) {
    test.runs = mapping::BuildDatasetRuns(test.run_dirs, options, config::DatasetSceneTruth());
  }
  return data;
}

models::TrainRun RunFor(const std::string& dataset, const std::string& out) {
  models::TrainRun run;
  run.dataset_dir = dataset;
  run.out_dir = out;
  run.code_version = std::string(MILLIMAP_VERSION) + " " + MILLIMAP_GIT_HASH;
  return run;
}

bool Finished(const std::string& model_dir, models::ModelKind kind) {
  if (!fs::is_regular_file(models::SidecarPath(model_dir))) return false;
  return config::LoadModelSidecar(model_dir, kind).progress.finished;
}

}  // namespace

bool ExperimentPlan::IsValid(std::string* error) const {
  const auto fail = [error](const std::string& what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (office_floors < 2) return fail("office floors: expected at least 2 (train and test)");
  if (rooms_floors < 1) return fail("rooms floors: expected at least 1");
  if (!(minutes > 0)) return fail("--minutes: expected a budget above 0");
  if (target_pairs < 1) return fail("target pairs: expected at least 1");
  if (threads < 1) return fail("--threads: expected at least 1");
  if (work.empty() || out.empty()) return fail("expected --out (and a work folder)");
  return true;
}

ExperimentPlan QuickPlan(const std::string& work, const std::string& out) {
  ExperimentPlan plan;
  plan.office_floors = 2;
  plan.rooms_floors = 1;
  plan.real_plans = false;
  plan.floor_duration_s = 12;
  plan.target_pairs = 64;
  plan.minutes = 1;
  plan.max_steps = 2;
  plan.feature_steps = 2;
  plan.work = work;
  plan.out = out;
  return plan;
}

std::vector<ExperimentRow> ExperimentRows(const models::TrainOptions& base) {
  std::vector<ExperimentRow> rows;
  rows.push_back({"raw radar grid", false, base});
  rows.push_back({"line fitting", false, base});
  models::TrainOptions pix2pix = base;  // Isola et al. 2017: U-Net, one PatchGAN, L1 x 100
  pix2pix.generator.kind = models::GeneratorKind::kUNet;
  pix2pix.generator.downsamplings = 6;  // 64 px down to 1 px, as unet_256 goes to 1 px
  pix2pix.discriminator.scales = 1;
  pix2pix.loss = models::LossOptions{};
  pix2pix.loss.feature_matching = pix2pix.loss.perceptual = pix2pix.loss.prior = 0;
  pix2pix.loss.l1 = 100;
  rows.push_back({"pix2pix", true, pix2pix});
  const auto variant = [&rows, &base](const std::string& name, auto change) {
    models::TrainOptions o = base;
    change(o);
    rows.push_back({name, true, o});
  };
  variant("cGAN without prior", [](models::TrainOptions& o) { o.loss.prior = 0; });
  variant("ours", [](models::TrainOptions&) {});
  variant("ours without feature matching",
          [](models::TrainOptions& o) { o.loss.feature_matching = 0; });
  variant("ours without perceptual loss", [](models::TrainOptions& o) { o.loss.perceptual = 0; });
  variant("ours with edge prior",
          [](models::TrainOptions& o) { o.loss.prior_kernels = models::PriorKernels::kEdge; });
  variant("ours, K = 1", [](models::TrainOptions& o) { o.discriminator.scales = 1; });
  variant("ours, K = 3", [](models::TrainOptions& o) { o.discriminator.scales = 3; });
  variant("ours, trained on the truth",
          [](models::TrainOptions& o) { o.target = models::TrainTarget::kTruth; });
  return rows;
}

void RunReconstructionExperiment(const ExperimentPlan& plan) {
  std::string error;
  RequireInput(plan.IsValid(&error), "experiment reconstruction", error);
  CreateDirectories(plan.work);
  ExperimentData data = PrepareData(plan);

  const std::string features = plan.work + "/features";
  if (!Finished(features, models::ModelKind::kFeatures)) {
    models::FeatureTrainOptions f =
        config::LoadFeatureTrainConfig(config::BundledConfig("train/features.yaml"));
    f.threads = plan.threads;
    f.seed = plan.seed;
    f.max_steps = plan.feature_steps;
    fs::remove_all(features);
    models::TrainFeatureNetwork(f, RunFor(data.training_set, features));
  }
  models::TrainOptions base = config::LoadTrainConfig(config::BundledConfig("train/default.yaml"));
  base.loss.feature_network = features;
  base.max_minutes = plan.minutes;
  base.max_steps = plan.max_steps;
  // The budget, not the epochs, ends every row: a schedule too long to finish in it.
  base.epochs = base.decay_epochs = 1000;
  base.threads = plan.threads;
  base.seed = plan.seed;

  std::vector<RowScores> table;
  for (const ExperimentRow& row : ExperimentRows(base)) {
    const std::string model_dir = plan.work + "/models/" + Slug(row.name);
    if (row.network && !Finished(model_dir, models::ModelKind::kReconstruction)) {
      fs::remove_all(model_dir);
      MM_LOG_INFO("experiment: training '{}' for {} min", row.name, plan.minutes);
      models::TrainReconstruction(row.options, RunFor(data.training_set, model_dir));
    }
    table.push_back(ScoreRow(row, model_dir, data.tests, plan.out));
  }
  WriteExperimentTables(plan, table, data.tests);
}

}  // namespace millimap::tools
