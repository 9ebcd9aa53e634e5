// `millimap classify train --runs SURVEY_RUN... --out MODEL_DIR [--classifier cnn|rsa|knn|svm|
// rf|mlp] [--soi-width 12] [--folds 5] [--seed 1] [--unknown-threshold 0.92]
// [--outlier-exposure] [--quick] [--json]`:
// a surface classifier trained on the SOIs of survey runs' labelled range profiles, its
// hyperparameters chosen by cross-validation grouped by stop (models/semantic/
// surface_training.h), written as a model folder (model.json + weights).

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "models/semantic/surface_training.h"
#include "sim/core/error.h"
#include "sim/core/log.h"
#include "tools/cli/number_checks.h"
#include "tools/model_commands/model_commands.h"

namespace millimap::tools {

void AddClassifyTrainCommand(CLI::App& app, CommandContext& context) {
  CLI::App* classify = CommandGroup(app, "classify", "Surface classifier: train, evaluate, map");
  CLI::App* cmd = classify->add_subcommand(
      "train", "Train a surface classifier on survey runs (grouped cross-validation by stop)");
  struct Flags {
    std::vector<std::string> runs;
    std::string out, classifier = "cnn";
    int soi_width = SoiOptions{}.width, folds = 5;
    uint64_t seed = 1;
    double unknown_threshold = 0.92;
    bool quick = false, json = false, allow_incomplete = false, outlier_exposure = false;
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("--runs", flags->runs, "Survey Recordings (labelled range profiles)")->required();
  cmd->add_option("--out", flags->out, "Model folder to write")->required();
  cmd->add_option("--classifier", flags->classifier,
                  "cnn (milliMap's 1-D CNN), rsa (peak thresholds), knn, svm, rf, mlp")
      ->check(CLI::IsMember({"cnn", "rsa", "knn", "svm", "rf", "mlp"}))
      ->capture_default_str();
  cmd->add_option("--soi-width", flags->soi_width,
                  "SOI width W, bins (milliMap: 6; ours chosen by cross-validation)")
      ->check(Between(1, 64))
      ->capture_default_str();
  cmd->add_option("--folds", flags->folds, "Cross-validation folds, grouped by stop")
      ->check(Between(2, 20))
      ->capture_default_str();
  cmd->add_option("--seed", flags->seed, "Seed of the folds and the training")
      ->capture_default_str();
  cmd->add_option("--unknown-threshold", flags->unknown_threshold,
                  "Top probability under which a sample is unknown (milliMap: 0.92)")
      ->check(Between(0, 1))
      ->capture_default_str();
  cmd->add_flag("--outlier-exposure", flags->outlier_exposure,
                "Train the CNN on the runs' out-of-set stops (class other) as outliers, with a "
                "uniform-output loss (Hendrycks et al., ICLR 2019); other classifiers ignore them");
  cmd->add_flag("--quick", flags->quick, "Smaller hyperparameter grid and fewer epochs");
  cmd->add_flag("--json", flags->json, "Print the result as JSON");
  AddAllowIncompleteFlag(cmd, &flags->allow_incomplete);
  cmd->callback([flags, &context] {
    models::SurfaceTrainingOptions options;
    models::ParseClassifierKind(flags->classifier, &options.kind);
    options.folds = flags->folds;
    options.seed = flags->seed;
    options.unknown_threshold = flags->unknown_threshold;
    options.quick = flags->quick;
    options.outlier_exposure = flags->outlier_exposure;
    SoiOptions soi;
    soi.width = flags->soi_width;
    const SoiDataset data =
        LoadSoiDataset(flags->runs, soi, AllowIncomplete(flags->allow_incomplete));
    MM_LOG_INFO("{}", data.ToString());
    const models::SurfaceTrainingResult result = models::TrainSurfaceModel(data, options);
    result.model.Save(flags->out);
    if (flags->json) {
      Json j = result.model.info().training;
      j["classifier"] = flags->classifier;
      j["model"] = flags->out;
      j["validation"] = result.validation.ToJson();
      std::printf("%s\n", JsonLine(j).c_str());
    } else {
      std::printf("%s: %s, chosen by %d-fold cross-validation grouped by stop\n",
                  flags->out.c_str(), flags->classifier.c_str(), flags->folds);
      for (size_t c = 0; c < result.candidates.size(); ++c) {
        std::printf("  %s %s: accuracy %.3f, macro-F1 %.3f\n",
                    static_cast<int>(c) == result.chosen ? "*" : " ",
                    result.candidates[c].hyperparameters.dump().c_str(),
                    result.candidates[c].accuracy, result.candidates[c].macro_f1);
      }
      std::printf("out-of-fold predictions of the chosen candidate:\n%s",
                  result.validation.ToText().c_str());
      std::printf("known samples under the unknown threshold %.2f: %.1f %%\n",
                  options.unknown_threshold, 100 * result.validation_unknown_rate);
    }
    context.exit_code = 0;
  });
}

}  // namespace millimap::tools
