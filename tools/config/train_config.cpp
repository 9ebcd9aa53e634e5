#include "tools/config/train_config.h"

#include <filesystem>
#include <sstream>

#include "sim/core/error.h"

namespace millimap::config {
namespace {
namespace fs = std::filesystem;
using models::TrainOptions;

// IsValid's "key 'a.b': what" at the line of a.b when the file has that key, else at the file.
[[noreturn]] void FailValidation(const ConfigNode& root, const std::string& error) {
  const size_t open = error.find('\''), close = error.find('\'', open + 1);
  const size_t colon = error.find("': ");
  if (open != std::string::npos && close != std::string::npos && colon != std::string::npos) {
    std::stringstream path(error.substr(open + 1, close - open - 1));
    ConfigNode node = root;
    std::string part;
    bool found = true;
    while (std::getline(path, part, '.')) {
      if (!node.IsMap() || !node.Has(part)) {
        found = false;
        break;
      }
      node = node[part];
    }
    if (found) node.Fail(error.substr(colon + 3));
  }
  ThrowInputError(root.file(), error);
}

void ParseGenerator(const ConfigNode& node, models::GeneratorOptions* g) {
  node.RequireMap();
  node.RejectUnknownKeys({"kind", "input_channels", "output_channels", "ngf", "downsamplings",
                          "blocks", "patch_size"});
  if (node.Has("kind")) {
    g->kind = models::ParseGeneratorKind(node["kind"].As<std::string>(), node["kind"].Where());
  }
  g->input_channels = node.Get("input_channels", g->input_channels);
  g->output_channels = node.Get("output_channels", g->output_channels);
  g->ngf = node.Get("ngf", g->ngf);
  g->downsamplings = node.Get("downsamplings", g->downsamplings);
  g->blocks = node.Get("blocks", g->blocks);
  g->patch_size = node.Get("patch_size", g->patch_size);
}

void ParseDiscriminator(const ConfigNode& node, models::DiscriminatorOptions* d) {
  node.RequireMap();
  node.RejectUnknownKeys({"scales", "layers", "ndf"});
  d->scales = node.Get("scales", d->scales);
  d->layers = node.Get("layers", d->layers);
  d->ndf = node.Get("ndf", d->ndf);
}

void ParseLoss(const ConfigNode& node, models::LossOptions* l) {
  node.RequireMap();
  node.RejectUnknownKeys({"gan", "feature_matching", "perceptual", "prior", "prior_kernels", "l1",
                          "feature_network"});
  l->gan = node.Get("gan", l->gan);
  l->feature_matching = node.Get("feature_matching", l->feature_matching);
  l->perceptual = node.Get("perceptual", l->perceptual);
  l->prior = node.Get("prior", l->prior);
  if (node.Has("prior_kernels")) {
    l->prior_kernels = models::ParsePriorKernels(node["prior_kernels"].As<std::string>(),
                                                 node["prior_kernels"].Where());
  }
  l->l1 = node.Get("l1", l->l1);
  l->feature_network = node.Get("feature_network", l->feature_network);
}

// The schedule, loss and target keys (a sidecar's `config`, or a config file's top level).
void ParseSettings(const ConfigNode& node, TrainOptions* o) {
  if (node.Has("target")) {
    o->target = models::ParseTrainTarget(node["target"].As<std::string>(), node["target"].Where());
  }
  o->batch = node.Get("batch", o->batch);
  o->learning_rate = node.Get("learning_rate", o->learning_rate);
  o->beta1 = node.Get("beta1", o->beta1);
  o->beta2 = node.Get("beta2", o->beta2);
  o->epochs = node.Get("epochs", o->epochs);
  o->decay_epochs = node.Get("decay_epochs", o->decay_epochs);
  o->max_minutes = node.Get("max_minutes", o->max_minutes);
  o->max_steps = node.Get("max_steps", o->max_steps);
  o->seed = node.Get("seed", o->seed);
  o->threads = node.Get("threads", o->threads);
  o->validation_patches = node.Get("validation_patches", o->validation_patches);
  if (node.Has("loss")) ParseLoss(node["loss"], &o->loss);
}

#define MM_SETTINGS_KEYS                                                                   \
  "target", "batch", "learning_rate", "beta1", "beta2", "epochs", "decay_epochs",          \
      "max_minutes", "max_steps", "seed", "threads", "validation_patches", "loss"

models::DatasetInfo ParseDatasetInfo(const ConfigNode& node) {
  node.RequireMap();
  node.RejectUnknownKeys({"path", "train_pairs", "test_pairs", "manifest_fnv1a"});
  models::DatasetInfo d;
  d.path = node.Get("path", d.path);
  d.train_pairs = node.Get("train_pairs", d.train_pairs);
  d.test_pairs = node.Get("test_pairs", d.test_pairs);
  d.manifest_fnv1a = node.Get("manifest_fnv1a", d.manifest_fnv1a);
  return d;
}

models::ModelProgress ParseProgress(const ConfigNode& node) {
  node.RequireMap();
  node.RejectUnknownKeys({"epoch", "step", "total_steps", "elapsed_s", "finished"});
  models::ModelProgress p;
  p.epoch = node.Get("epoch", p.epoch);
  p.step = node.Get("step", p.step);
  p.total_steps = node.Get("total_steps", p.total_steps);
  p.elapsed_s = node.Get("elapsed_s", p.elapsed_s);
  p.finished = node.Get("finished", p.finished);
  return p;
}

std::vector<models::EpochMetrics> ParseMetrics(const ConfigNode& node) {
  std::vector<models::EpochMetrics> metrics;
  if (node.IsNull()) return metrics;
  node.RequireSequence();
  for (size_t i = 0; i < node.size(); ++i) {
    const ConfigNode m = node.At(i);
    m.RequireMap();
    m.RejectUnknownKeys({"epoch", "step", "loss_g", "loss_d", "val_iou_occupied", "val_patch_iou",
                         "val_chamfer_m", "val_modified_hausdorff_m", "threshold", "elapsed_s"});
    models::EpochMetrics e;
    e.epoch = m.Require<int>("epoch");
    e.step = m.Require<int64_t>("step");
    e.loss_g = m.Get("loss_g", e.loss_g);
    e.loss_d = m.Get("loss_d", e.loss_d);
    e.val_iou_occupied = m.Get("val_iou_occupied", e.val_iou_occupied);
    e.val_patch_iou = m.Get("val_patch_iou", e.val_patch_iou);
    e.val_chamfer_m = m.Get("val_chamfer_m", e.val_chamfer_m);
    e.val_modified_hausdorff_m = m.Get("val_modified_hausdorff_m", e.val_modified_hausdorff_m);
    e.threshold = m.Get("threshold", e.threshold);
    e.elapsed_s = m.Get("elapsed_s", e.elapsed_s);
    metrics.push_back(e);
  }
  return metrics;
}

void ParseUpsamplerNetwork(const ConfigNode& node, models::UpsamplerNetworkOptions* n) {
  node.RequireMap();
  node.RejectUnknownKeys({"network", "history", "width", "levels"});
  if (node.Has("network") && node["network"].As<std::string>() != "unet") {
    node["network"].Fail("expected unet");
  }
  n->history = node.Get("history", n->history);
  n->width = node.Get("width", n->width);
  n->levels = node.Get("levels", n->levels);
}

// The schedule and loss keys of an upsampler training (a sidecar's `config`, or a config
// file's top level).
void ParseUpsamplerSettings(const ConfigNode& node, models::UpsamplerTrainOptions* u) {
  u->batch = node.Get("batch", u->batch);
  u->learning_rate = node.Get("learning_rate", u->learning_rate);
  u->weight_decay = node.Get("weight_decay", u->weight_decay);
  u->epochs = node.Get("epochs", u->epochs);
  u->mirror = node.Get("mirror", u->mirror);
  u->max_minutes = node.Get("max_minutes", u->max_minutes);
  u->max_steps = node.Get("max_steps", u->max_steps);
  u->seed = node.Get("seed", u->seed);
  u->threads = node.Get("threads", u->threads);
  u->validation_frames = node.Get("validation_frames", u->validation_frames);
  if (node.Has("loss")) {
    const ConfigNode loss = node["loss"];
    loss.RequireMap();
    loss.RejectUnknownKeys({"bce", "dice"});
    u->bce = loss.Get("bce", u->bce);
    u->dice = loss.Get("dice", u->dice);
  }
}

#define MM_UPSAMPLER_SETTINGS_KEYS                                                        \
  "batch", "learning_rate", "weight_decay", "epochs", "mirror", "max_minutes", "max_steps", \
      "seed", "threads", "validation_frames", "loss"

}  // namespace

models::UpsamplerTrainOptions ParseUpsamplerTrainOptions(const ConfigNode& root) {
  root.RequireMap();
  root.RejectUnknownKeys({MM_UPSAMPLER_SETTINGS_KEYS, "network"});
  models::UpsamplerTrainOptions u;
  ParseUpsamplerSettings(root, &u);
  if (root.Has("network")) ParseUpsamplerNetwork(root["network"], &u.network);
  std::string error;
  if (!u.IsValid(&error)) FailValidation(root, error);
  return u;
}

models::UpsamplerTrainOptions LoadUpsamplerTrainConfig(const std::string& path) {
  return ParseUpsamplerTrainOptions(ConfigNode::LoadFile(path));
}

TrainOptions ParseTrainOptions(const ConfigNode& root) {
  root.RequireMap();
  root.RejectUnknownKeys({MM_SETTINGS_KEYS, "generator", "discriminator"});
  TrainOptions o;
  ParseSettings(root, &o);
  if (root.Has("generator")) ParseGenerator(root["generator"], &o.generator);
  if (root.Has("discriminator")) ParseDiscriminator(root["discriminator"], &o.discriminator);
  // A feature network named relative to the config (the bundled configs name the shipped one).
  const std::string& net = o.loss.feature_network;
  if (!net.empty() && fs::path(net).is_relative()) {
    o.loss.feature_network =
        (fs::path(root.file()).parent_path() / net).lexically_normal().string();
  }
  std::string error;
  if (!o.IsValid(&error)) FailValidation(root, error);
  return o;
}

TrainOptions LoadTrainConfig(const std::string& path) {
  return ParseTrainOptions(ConfigNode::LoadFile(path));
}

models::FeatureTrainOptions ParseFeatureTrainOptions(const ConfigNode& root) {
  root.RequireMap();
  root.RejectUnknownKeys(
      {"batch", "learning_rate", "epochs", "max_steps", "drop_fraction", "seed", "threads"});
  models::FeatureTrainOptions f;
  f.batch = root.Get("batch", f.batch);
  f.learning_rate = root.Get("learning_rate", f.learning_rate);
  f.epochs = root.Get("epochs", f.epochs);
  f.max_steps = root.Get("max_steps", f.max_steps);
  f.drop_fraction = root.Get("drop_fraction", f.drop_fraction);
  f.seed = root.Get("seed", f.seed);
  f.threads = root.Get("threads", f.threads);
  std::string error;
  if (!f.IsValid(&error)) FailValidation(root, error);
  return f;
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
  if (root.Has("dataset")) s.dataset = ParseDatasetInfo(root["dataset"]);
  if (root.Has("progress")) s.progress = ParseProgress(root["progress"]);
  s.metrics = ParseMetrics(root["metrics"]);
  const ConfigNode config = root["config"];
  if (s.kind == models::ModelKind::kFeatures) {
    s.feature_options = ParseFeatureTrainOptions(config);
    return s;
  }
  if (s.kind == models::ModelKind::kUpsampler) {
    config.RequireMap();
    config.RejectUnknownKeys({MM_UPSAMPLER_SETTINGS_KEYS});
    ParseUpsamplerSettings(config, &s.upsampler_options);
    ParseUpsamplerNetwork(root["architecture"], &s.upsampler_options.network);
    s.threshold = root.Require<double>("threshold");
    if (!(s.threshold > 0 && s.threshold < 1)) root["threshold"].Fail("expected in (0, 1)");
    std::string error;
    if (!s.upsampler_options.IsValid(&error)) FailValidation(root, error);
    return s;
  }
  config.RequireMap();
  config.RejectUnknownKeys({MM_SETTINGS_KEYS});
  ParseSettings(config, &s.options);
  const ConfigNode architecture = root["architecture"];
  architecture.RequireMap();
  architecture.RejectUnknownKeys({"generator", "discriminator"});
  ParseGenerator(architecture["generator"], &s.options.generator);
  ParseDiscriminator(architecture["discriminator"], &s.options.discriminator);
  // The weights were trained already: the perceptual network need not be at hand any more.
  models::TrainOptions checked = s.options;
  if (checked.loss.perceptual > 0 && checked.loss.feature_network.empty()) {
    checked.loss.feature_network = "(trained)";
  }
  std::string error;
  if (!checked.IsValid(&error)) FailValidation(root, error);
  return s;
}

}  // namespace millimap::config
