#pragma once
// Training configs (configs/train/*.yaml) and model sidecars (model.yaml,
// models/options/model_sidecar.h) into the option structs of models/options. Every error
// names the file, line and key.

#include <string>

#include "models/options/model_sidecar.h"
#include "models/options/reconstruction_options.h"
#include "sim/core/config_node.h"

namespace millimap::config {

// A reconstruction training config: the keys of models/options/train_option_fields.h's
// TrainOptionsFields(); absent keys keep the defaults. A relative loss.feature_network is
// resolved against the config file's folder.
models::TrainOptions ParseTrainOptions(const ConfigNode& root);
models::TrainOptions LoadTrainConfig(const std::string& path);

// A feature-network training config (configs/train/features.yaml): FeatureTrainOptionsFields().
models::FeatureTrainOptions ParseFeatureTrainOptions(const ConfigNode& root);
models::FeatureTrainOptions LoadFeatureTrainConfig(const std::string& path);

// configs/train/upsampler.yaml: UpsamplerTrainOptionsFields().
models::UpsamplerTrainOptions ParseUpsamplerTrainOptions(const ConfigNode& root);
models::UpsamplerTrainOptions LoadUpsamplerTrainConfig(const std::string& path);

// MODEL_DIR/model.yaml. A missing sidecar is an InputError naming the directory; so is one of
// another format or version, or of `expected` kind.
models::ModelSidecar LoadModelSidecar(const std::string& model_dir, models::ModelKind expected);

}  // namespace millimap::config
