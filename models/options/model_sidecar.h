#pragma once
// A model directory and its YAML sidecar, model.yaml: what was trained (architecture and
// config), on what (dataset), how far (progress), how well (metrics per epoch), from which
// seed and code. Example:
//
//   format: millimap-model
//   version: 1
//   kind: reconstruction          # or features (the perceptual loss's feature network), or
//                                 # upsampler (RadarHD's radar image -> lidar image)
//   code_version: "0.1.0 1a2b3c4d5e6f"
//   torch_version: "1.13.1"
//   seed: 1
//   world_size: 1                 # processes that trained it (data-parallel)
//   dataset: {path: "ds", train_pairs: 11000, test_pairs: 1000, manifest_fnv1a: "9f..."}
//   architecture:                 # the networks' keys (train_option_fields.h)
//     generator:
//       kind: global  # global (pix2pixHD) or unet (pix2pix)
//       ...
//     discriminator:
//       ...
//   config:                       # the configs/train/*.yaml keys but the networks'
//     target: lidar  # lidar (the paper's) or truth (the floor plan; simulator only)
//     ...
//   progress: {epoch: 3, step: 2061, total_steps: 13740, elapsed_s: 812.4, finished: false}
//   metrics:
//     - {epoch: 1, step: 687, loss_g: 3.1, loss_d: 0.42, val_iou_occupied: 0.41, ...}
//
// The weights lie beside it: generator.pt (a libtorch archive; all that inference needs) and,
// for resuming, training_state.pt (discriminator, optimisers, random state). The feature
// network's directory holds features.pt, the upsampler's upsampler.pt, and its sidecar the
// pixel threshold chosen on the validation frames (`threshold`). tools/config/train_config.h
// reads it back.

#include <cstdint>
#include <string>
#include <vector>

#include "models/options/reconstruction_options.h"
#include "models/options/upsampler_options.h"

namespace millimap::models {

constexpr const char* kModelSidecarFile = "model.yaml";
constexpr const char* kGeneratorFile = "generator.pt";
constexpr const char* kTrainingStateFile = "training_state.pt";
constexpr const char* kFeatureNetworkFile = "features.pt";
constexpr const char* kUpsamplerFile = "upsampler.pt";
constexpr const char* kModelFormatName = "millimap-model";
constexpr int kModelFormatVersion = 1;

enum class ModelKind { kReconstruction, kFeatures, kUpsampler };
const char* ToString(ModelKind kind);  // "reconstruction", "features", "upsampler"
ModelKind ParseModelKind(const std::string& text, const std::string& where);

struct DatasetInfo {
  std::string path;           // as given to `millimap train`
  int64_t train_pairs = 0;
  int64_t test_pairs = 0;
  std::string manifest_fnv1a;  // FNV-1a 64 of manifest.csv, 16 hex digits
};

// One line of the training log, written after each epoch (and when training stops).
struct EpochMetrics {
  int epoch = 0;             // epochs completed
  int64_t step = 0;          // optimiser steps completed
  double loss_g = 0;         // mean generator (upsampler: its) loss over the epoch's steps
  double loss_d = 0;         // mean discriminator loss
  double val_iou_occupied = 0;  // occupied IoU over all validation cells pooled
  double val_patch_iou = 0;     // mean occupied IoU over the validation patches
  double elapsed_s = 0;      // training wall time so far
  // Upsampler only: medians over the validation frames of RadarHD's metric at `threshold`,
  // the pixel probability at or above which a point is predicted, chosen for the least
  // median Chamfer distance.
  double val_chamfer_m = 0;
  double val_modified_hausdorff_m = 0;
  double threshold = 0;
};

struct ModelProgress {
  int epoch = 0;
  int64_t step = 0;
  int64_t total_steps = 0;  // steps of the whole schedule
  double elapsed_s = 0;
  bool finished = false;
};

struct ModelSidecar {
  ModelKind kind = ModelKind::kReconstruction;
  std::string code_version;
  std::string torch_version;
  int world_size = 1;
  DatasetInfo dataset;
  TrainOptions options;                 // kind reconstruction (seed: options.seed)
  FeatureTrainOptions feature_options;  // kind features (seed: feature_options.seed)
  UpsamplerTrainOptions upsampler_options;  // kind upsampler
  double threshold = 0.5;  // kind upsampler: probability at or above which a pixel is a point
  ModelProgress progress;
  std::vector<EpochMetrics> metrics;

  uint64_t seed() const;
};

// The sidecar as YAML text (numbers written to round-trip exactly).
std::string SidecarYaml(const ModelSidecar& sidecar);

// The `config` keys of an upsampler training (configs/train/upsampler.yaml's, but `network`).
std::string UpsamplerConfigYaml(const UpsamplerTrainOptions& options, int indent);

// The `config` keys of a reconstruction training (also what configs/train/*.yaml hold, with
// `generator` and `discriminator` beside them), as indented YAML lines.
std::string TrainConfigYaml(const TrainOptions& options, int indent);

// "dir/model.yaml" etc.
std::string SidecarPath(const std::string& model_dir);

}  // namespace millimap::models
