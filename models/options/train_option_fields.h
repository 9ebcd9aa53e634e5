#pragma once
// The field tables (sim/core/field_table.h) of the training options: each key of
// configs/train/*.yaml and of a model sidecar's `architecture` and `config` spelled once, with
// its rule and comment. tools/config reads the files through them, model_sidecar.cpp writes the
// sidecar through them, and the options' IsValid checks their rules.

#include <string>
#include <utility>
#include <vector>

#include "models/options/reconstruction_options.h"
#include "models/options/upsampler_options.h"
#include "sim/core/error.h"
#include "sim/core/field_table.h"

namespace millimap::models {

// The words of each enum, as the files and the flags spell them.
template <typename E>
using EnumWords = std::vector<std::pair<std::string, E>>;
const EnumWords<GeneratorKind>& GeneratorKindWords();  // global, unet
const EnumWords<PriorKernels>& PriorKernelsWords();    // line, edge
const EnumWords<TrainTarget>& TrainTargetWords();      // lidar, truth

// The value `text` names among `words`; an InputError at `where` ("--target") otherwise.
template <typename E>
E ParseWord(const EnumWords<E>& words, const std::string& text, const std::string& where) {
  std::string choices;
  for (const auto& [word, value] : words) {
    if (word == text) return value;
    choices += (choices.empty() ? "" : ", ") + word;
  }
  ThrowInputError(where, "expected one of " + choices + ", got '" + text + "'");
}

// generator: and discriminator: of a reconstruction config (the sidecar's `architecture`).
const FieldTable<GeneratorOptions>& GeneratorOptionsFields();
const FieldTable<DiscriminatorOptions>& DiscriminatorOptionsFields();
const FieldTable<LossOptions>& LossOptionsFields();
// The schedule, loss and target keys (a reconstruction sidecar's `config`).
const FieldTable<TrainOptions>& TrainSettingsFields();
// The networks' keys: generator: and discriminator: sections.
const FieldTable<TrainOptions>& TrainArchitectureFields();
// A whole configs/train/default.yaml: the settings, then the networks.
const FieldTable<TrainOptions>& TrainOptionsFields();

const FieldTable<FeatureTrainOptions>& FeatureTrainOptionsFields();

// The upsampler's network: (a sidecar's `architecture`) and its settings (the `config`).
const FieldTable<UpsamplerNetworkOptions>& UpsamplerNetworkFields();
const FieldTable<UpsamplerTrainOptions>& UpsamplerSettingsFields();
// A whole configs/train/upsampler.yaml: network:, then the settings.
const FieldTable<UpsamplerTrainOptions>& UpsamplerTrainOptionsFields();

}  // namespace millimap::models
