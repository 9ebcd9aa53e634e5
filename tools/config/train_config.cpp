#include "tools/config/train_config.h"

#include <filesystem>

#include "models/options/sidecar_fields.h"
#include "models/options/train_option_fields.h"
#include "sim/core/error.h"
#include "tools/config/field_table_yaml.h"

namespace millimap::config {
namespace {
namespace fs = std::filesystem;
using models::TrainOptions;

std::vector<models::EpochMetrics> ParseMetrics(const ConfigNode& node) {
  std::vector<models::EpochMetrics> metrics;
  if (node.IsNull()) return metrics;
  node.RequireSequence();
  for (size_t i = 0; i < node.size(); ++i) {
    models::EpochMetrics e;
    ReadFields(node.At(i), models::AnyEpochMetricsFields(), &e);
    metrics.push_back(e);
  }
  return metrics;
}

// `options` read through `table` from `node`, then checked: errors at the file, line and key.
template <typename S>
S ParseChecked(const ConfigNode& root, const FieldTable<S>& table, S options) {
  ReadFields(root, table, &options);
  std::string error;
  if (!options.IsValid(&error)) FailAtKey(root, error);
  return options;
}

}  // namespace

models::UpsamplerTrainOptions ParseUpsamplerTrainOptions(const ConfigNode& root) {
  return ParseChecked(root, models::UpsamplerTrainOptionsFields(), {});
}

models::UpsamplerTrainOptions LoadUpsamplerTrainConfig(const std::string& path) {
  return ParseUpsamplerTrainOptions(ConfigNode::LoadFile(path));
}

TrainOptions ParseTrainOptions(const ConfigNode& root) {
  root.RequireMap();
  TrainOptions o;
  ReadFields(root, models::TrainOptionsFields(), &o);
  // A feature network named relative to the config (the bundled configs name the shipped one).
  const std::string& net = o.loss.feature_network;
  if (!net.empty() && fs::path(net).is_relative()) {
    o.loss.feature_network =
        (fs::path(root.file()).parent_path() / net).lexically_normal().string();
  }
  std::string error;
  if (!o.IsValid(&error)) FailAtKey(root, error);
  return o;
}

TrainOptions LoadTrainConfig(const std::string& path) {
  return ParseTrainOptions(ConfigNode::LoadFile(path));
}

models::FeatureTrainOptions ParseFeatureTrainOptions(const ConfigNode& root) {
  return ParseChecked(root, models::FeatureTrainOptionsFields(), {});
}

models::FeatureTrainOptions LoadFeatureTrainConfig(const std::string& path) {
  return ParseFeatureTrainOptions(ConfigNode::LoadFile(path));
}

models::ModelSidecar LoadModelSidecar(const std::string& model_dir, models::ModelKind expected) {
  const std::string path = models::SidecarPath(model_dir);
  RequireInput(fs::is_directory(model_dir), model_dir, "expected a model directory");
  RequireInput(fs::is_regular_file(path), model_dir,
               std::string("no sidecar ") + models::kModelSidecarFile +
                   " (a model directory holds it beside its weights)");
  const ConfigNode root = ConfigNode::LoadFile(path);
  root.RequireMap();
  root.RejectUnknownKeys({"format", "version", "kind", "code_version", "torch_version", "seed",
                          "world_size", "dataset", "architecture", "config", "threshold",
                          "progress", "metrics"});
  if (root.Require<std::string>("format") != models::kModelFormatName) {
    root["format"].Fail(std::string("expected '") + models::kModelFormatName + "'");
  }
  if (root.Require<int>("version") != models::kModelFormatVersion) {
    root["version"].Fail("expected " + std::to_string(models::kModelFormatVersion));
  }
  models::ModelSidecar s;
  s.kind = models::ParseModelKind(root.Require<std::string>("kind"), root["kind"].Where());
  if (s.kind != expected) {
    root["kind"].Fail(std::string("expected a ") + models::ToString(expected) + " model, got " +
                      models::ToString(s.kind));
  }
  s.code_version = root.Get("code_version", s.code_version);
  s.torch_version = root.Get("torch_version", s.torch_version);
  s.world_size = root.Get("world_size", s.world_size);
  ReadFields(root["dataset"], models::DatasetInfoFields(), &s.dataset);
  ReadFields(root["progress"], models::ModelProgressFields(), &s.progress);
  s.metrics = ParseMetrics(root["metrics"]);
  const ConfigNode config = root["config"];
  const ConfigNode architecture = root["architecture"];
  if (s.kind == models::ModelKind::kFeatures) {
    s.feature_options = ParseChecked(config, models::FeatureTrainOptionsFields(), {});
    return s;
  }
  if (s.kind == models::ModelKind::kUpsampler) {
    ReadFields(architecture, models::UpsamplerNetworkFields(), &s.upsampler_options.network);
    s.upsampler_options =
        ParseChecked(config, models::UpsamplerSettingsFields(), s.upsampler_options);
    s.threshold = root.Require<double>("threshold");
    if (!(s.threshold > 0 && s.threshold < 1)) root["threshold"].Fail("expected in (0, 1)");
    return s;
  }
  ReadFields(architecture, models::TrainArchitectureFields(), &s.options);
  ReadFields(config, models::TrainSettingsFields(), &s.options);
  // The weights were trained already: the perceptual network need not be at hand any more.
  models::TrainOptions checked = s.options;
  if (checked.loss.perceptual > 0 && checked.loss.feature_network.empty()) {
    checked.loss.feature_network = "(trained)";
  }
  std::string error;
  if (!checked.IsValid(&error)) FailAtKey(config, error);
  return s;
}

}  // namespace millimap::config
