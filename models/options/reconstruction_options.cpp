#include "models/options/reconstruction_options.h"

#include <cmath>

#include "models/options/train_option_fields.h"
#include "sim/core/error.h"

namespace millimap::models {
namespace {

bool Fail(std::string* error, const std::string& key, const std::string& what) {
  if (error != nullptr) *error = "key '" + key + "': " + what;
  return false;
}

}  // namespace

// The rules of each key are in the field tables (train_option_fields.cpp); what follows checks
// keys against each other.
bool GeneratorOptions::IsValid(std::string* error) const {
  if (!CheckFields(GeneratorOptionsFields(), *this, error, "generator.")) return false;
  const int step = 1 << downsamplings;
  if (patch_size < step || patch_size % step != 0) {
    return Fail(error, "generator.patch_size",
                "expected a multiple of 2^downsamplings = " + std::to_string(step));
  }
  if (input_skip && kind != GeneratorKind::kGlobal) {
    return Fail(error, "generator.input_skip", "expected false for kind unet (its own skips)");
  }
  return true;
}

bool DiscriminatorOptions::IsValid(std::string* error) const {
  return CheckFields(DiscriminatorOptionsFields(), *this, error, "discriminator.");
}

bool LossOptions::IsValid(std::string* error) const {
  if (!CheckFields(LossOptionsFields(), *this, error, "loss.")) return false;
  if (perceptual > 0 && feature_network.empty()) {
    return Fail(error, "loss.feature_network",
                "expected the feature network's model directory when loss.perceptual > 0");
  }
  if (gan == 0 && l1 == 0 && prior == 0 && perceptual == 0) {
    return Fail(error, "loss", "expected at least one loss with a weight above 0");
  }
  if (feature_matching > 0 && gan == 0) {
    return Fail(error, "loss.feature_matching", "needs the discriminator (loss.gan > 0)");
  }
  return true;
}

bool TrainOptions::IsValid(std::string* error) const {
  if (!generator.IsValid(error) || !discriminator.IsValid(error) ||
      !CheckFields(TrainSettingsFields(), *this, error) || !loss.IsValid(error)) {
    return false;
  }
  if (epochs + decay_epochs < 1) {
    return Fail(error, "epochs", "expected epochs + decay_epochs of at least 1");
  }
  return true;
}

bool FeatureTrainOptions::IsValid(std::string* error) const {
  return CheckFields(FeatureTrainOptionsFields(), *this, error);
}

bool DistributedOptions::IsValid(std::string* error) const {
  if (world_size < 1) return Fail(error, "world_size", "expected at least 1");
  if (rank < 0 || rank >= world_size) {
    return Fail(error, "rank", "expected 0 to world_size - 1 = " + std::to_string(world_size - 1));
  }
  if (world_size > 1 && master_addr.empty()) return Fail(error, "master", "expected ADDR:PORT");
  if (master_port < 1 || master_port > 65535) {
    return Fail(error, "master", "expected a port of 1 to 65535");
  }
  if (!(timeout_s > 0) || !std::isfinite(timeout_s)) {
    return Fail(error, "timeout_s", "expected a number above 0");
  }
  return true;
}

}  // namespace millimap::models
