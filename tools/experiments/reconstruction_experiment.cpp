#include "tools/experiments/reconstruction_experiment.h"

#include <algorithm>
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
#include "sim/core/progress.h"
#include "sim/recording/recording_reader.h"
#include "sim/scene/embree/embree_scene.h"
#include "sim/scene/generator/building_files.h"
#include "sim/scene/io/scene_loader.h"
#include "sim/simulation/simulation.h"
#include "tools/config/config_paths.h"
#include "tools/config/construction_config.h"
#include "tools/config/scene_truth.h"
#include "tools/config/simulation_config.h"
#include "tools/config/train_config.h"
#include "tools/experiments/experiment_scoring.h"
#include "tools/pipeline/training_set_job.h"

namespace millimap::experiments {
namespace {
namespace fs = std::filesystem;

bool CompleteRun(const std::string& dir) {
  if (!fs::is_regular_file(dir + "/recording.yaml")) return false;
  return RecordingReader::Open(dir).header().complete;
}

// The floor plans of a generated building, generated when they are not there yet.
std::vector<std::string> Building(BuildingStyle style, int floors, uint64_t seed,
                                  const std::string& dir) {
  std::vector<std::string> plans;
  for (int level = 0; level < floors; ++level) {
    plans.push_back(dir + "/floor_" + std::to_string(level) + ".yaml");
  }
  const bool present = std::all_of(plans.begin(), plans.end(),
                                   [](const std::string& p) { return fs::is_regular_file(p); });
  if (present) return plans;
  GeneratorOptions options;
  options.style = style;
  options.floors = floors;
  options.seed = seed;
  return SaveGeneratedBuilding(options, dir);
}

// A robot run through `scene` with the bundled configs in clear air, unless it is complete.
std::string Simulate(const std::string& scene, const std::string& out, uint64_t seed,
                     double duration_s, int threads) {
  if (CompleteRun(out)) return out;
  config::SimulationConfigFiles files;
  files.mode = "robot";
  SimulationOptions options = config::LoadSimulationOptions(files);
  options.scene_path = scene;
  options.seed = seed;
  options.duration_s = duration_s;
  options.threads = threads;
  const ConstructionLibrary library = config::LoadSceneConstructionLibrary(scene);
  const TriangleMesh mesh = LoadSceneMesh(scene, library);
  fs::remove_all(out);
  Progress progress("experiment: simulate " + out, 0);
  const SimulationSummary summary =
      RunSimulation(mesh, *EmbreeScene::Create(mesh), library, options, out, &progress);
  progress.Finish();
  MM_LOG_INFO("{}: {}", out, summary.ToString());
  return out;
}

// The training set of `runs` (about `pairs` augmented pairs), unless it is complete.
void WriteExperimentTrainingSet(const std::vector<std::string>& runs, const ExperimentPlan& plan,
                                const std::string& dir) {
  if (fs::is_regular_file(dir + "/" + mapping::kManifestFile)) return;
  pipeline::TrainingSetOptions options;
  options.runs = runs;
  options.out = dir;
  options.label = "experiment: training";
  options.mapping.threads = plan.threads;
  options.dataset.threads = plan.threads;
  options.dataset.patches.seed = plan.seed;
  options.target_pairs = plan.target_pairs;
  fs::remove_all(dir);
  pipeline::WriteTrainingSet(options);
}

struct ExperimentData {
  std::string training_set;
  std::vector<TestSet> tests;
};

ExperimentData PrepareData(const ExperimentPlan& plan) {
  const std::string runs = plan.work + "/runs";
  const std::vector<std::string> a =
      Building(BuildingStyle::kOffice, plan.office_floors, plan.seed, plan.work + "/building_a");
  const std::vector<std::string> b =
      Building(BuildingStyle::kRooms, plan.rooms_floors, plan.seed + 1, plan.work + "/building_b");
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
  WriteExperimentTrainingSet(train_runs, plan, data.training_set);
  data.tests.push_back({"cross-floor (office A, unseen floor)", a_test, {}});
  data.tests.push_back({"cross-building (rooms B)", b_test, {}});
  if (plan.real_plans) {
    for (const char* name : {"small_house", "willow-full"}) {
      const std::string scene = config::DataDir() + "/scenes/maps/" + name + ".yaml";
      data.tests.push_back(
          {std::string("real floor plan: ") + name,
           {Simulate(scene, runs + "/" + name, plan.seed + 30, plan.real_duration_s, plan.threads)},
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

}  // namespace millimap::experiments
