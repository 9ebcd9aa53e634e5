#include "models/options/reconstruction_options.h"

#include <cmath>

#include "sim/core/error.h"

namespace millimap::models {
namespace {

bool Fail(std::string* error, const std::string& key, const std::string& what) {
  if (error != nullptr) *error = "key '" + key + "': " + what;
  return false;
}

bool FiniteAtLeast(double value, double minimum) {
  return std::isfinite(value) && value >= minimum;
}

}  // namespace

const char* ToString(GeneratorKind kind) {
  return kind == GeneratorKind::kUNet ? "unet" : "global";
}

GeneratorKind ParseGeneratorKind(const std::string& text, const std::string& where) {
  if (text == "global") return GeneratorKind::kGlobal;
  if (text == "unet") return GeneratorKind::kUNet;
  ThrowInputError(where, "expected 'global' or 'unet', got '" + text + "'");
}

const char* ToString(PriorKernels kernels) {
  return kernels == PriorKernels::kEdge ? "edge" : "line";
}

PriorKernels ParsePriorKernels(const std::string& text, const std::string& where) {
  if (text == "line") return PriorKernels::kLine;
  if (text == "edge") return PriorKernels::kEdge;
  ThrowInputError(where, "expected 'line' or 'edge', got '" + text + "'");
}

const char* ToString(TrainTarget target) {
  return target == TrainTarget::kTruth ? "truth" : "lidar";
}

TrainTarget ParseTrainTarget(const std::string& text, const std::string& where) {
  if (text == "lidar") return TrainTarget::kLidar;
  if (text == "truth") return TrainTarget::kTruth;
  ThrowInputError(where, "expected 'lidar' or 'truth', got '" + text + "'");
}

bool GeneratorOptions::IsValid(std::string* error) const {
  if (input_channels < 1) return Fail(error, "generator.input_channels", "expected at least 1");
  if (output_channels < 1) return Fail(error, "generator.output_channels", "expected at least 1");
  if (ngf < 1 || ngf > 1024) return Fail(error, "generator.ngf", "expected 1 to 1024");
  if (downsamplings < 1 || downsamplings > 6) {
    return Fail(error, "generator.downsamplings", "expected 1 to 6");
  }
  if (blocks < 0 || blocks > 32) return Fail(error, "generator.blocks", "expected 0 to 32");
  const int step = 1 << downsamplings;
  if (patch_size < step || patch_size % step != 0) {
    return Fail(error, "generator.patch_size",
                "expected a multiple of 2^downsamplings = " + std::to_string(step));
  }
  return true;
}

bool DiscriminatorOptions::IsValid(std::string* error) const {
  if (scales < 1 || scales > 4) return Fail(error, "discriminator.scales", "expected 1 to 4");
  if (layers < 1 || layers > 5) return Fail(error, "discriminator.layers", "expected 1 to 5");
  if (ndf < 1 || ndf > 512) return Fail(error, "discriminator.ndf", "expected 1 to 512");
  return true;
}

bool LossOptions::IsValid(std::string* error) const {
  const struct {
    const char* key;
    double value;
  } weights[] = {{"loss.gan", gan},
                 {"loss.feature_matching", feature_matching},
                 {"loss.perceptual", perceptual},
                 {"loss.prior", prior},
                 {"loss.l1", l1}};
  for (const auto& w : weights) {
    if (!FiniteAtLeast(w.value, 0)) return Fail(error, w.key, "expected a weight of at least 0");
  }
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
  if (!generator.IsValid(error) || !discriminator.IsValid(error) || !loss.IsValid(error)) {
    return false;
  }
  if (batch < 1 || batch > 4096) return Fail(error, "batch", "expected 1 to 4096");
  if (!(learning_rate > 0) || !std::isfinite(learning_rate)) {
    return Fail(error, "learning_rate", "expected a number above 0");
  }
  if (!(beta1 >= 0 && beta1 < 1)) return Fail(error, "beta1", "expected a number in [0, 1)");
  if (!(beta2 >= 0 && beta2 < 1)) return Fail(error, "beta2", "expected a number in [0, 1)");
  if (epochs < 0 || decay_epochs < 0 || epochs + decay_epochs < 1) {
    return Fail(error, "epochs", "expected epochs + decay_epochs of at least 1, neither negative");
  }
  if (!FiniteAtLeast(max_minutes, 0)) return Fail(error, "max_minutes", "expected at least 0");
  if (max_steps < 0) return Fail(error, "max_steps", "expected at least 0");
  if (threads < 1 || threads > 256) return Fail(error, "threads", "expected 1 to 256");
  if (validation_patches < 0) return Fail(error, "validation_patches", "expected at least 0");
  return true;
}

bool FeatureTrainOptions::IsValid(std::string* error) const {
  if (batch < 1 || batch > 4096) return Fail(error, "batch", "expected 1 to 4096");
  if (!(learning_rate > 0) || !std::isfinite(learning_rate)) {
    return Fail(error, "learning_rate", "expected a number above 0");
  }
  if (epochs < 1) return Fail(error, "epochs", "expected at least 1");
  if (max_steps < 0) return Fail(error, "max_steps", "expected at least 0");
  if (!(drop_fraction >= 0 && drop_fraction < 1)) {
    return Fail(error, "drop_fraction", "expected a fraction in [0, 1)");
  }
  if (threads < 1 || threads > 256) return Fail(error, "threads", "expected 1 to 256");
  return true;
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
