#include "models/options/model_sidecar.h"

#include <sstream>

#include "models/options/sidecar_fields.h"
#include "models/options/train_option_fields.h"
#include "sim/core/error.h"
#include "sim/core/field_table_text.h"
#include "sim/core/json.h"
#include "sim/core/number_text.h"

namespace millimap::models {
namespace {

// A YAML double-quoted scalar: a JSON string is one (YAML 1.2 is a superset of JSON).
std::string Quote(const std::string& text) { return Json(text).dump(); }

}  // namespace

const char* ToString(ModelKind kind) {
  switch (kind) {
    case ModelKind::kFeatures:
      return "features";
    case ModelKind::kUpsampler:
      return "upsampler";
    default:
      return "reconstruction";
  }
}

ModelKind ParseModelKind(const std::string& text, const std::string& where) {
  if (text == "reconstruction") return ModelKind::kReconstruction;
  if (text == "features") return ModelKind::kFeatures;
  if (text == "upsampler") return ModelKind::kUpsampler;
  ThrowInputError(where,
                  "expected 'reconstruction', 'features' or 'upsampler', got '" + text + "'");
}

uint64_t ModelSidecar::seed() const {
  switch (kind) {
    case ModelKind::kFeatures:
      return feature_options.seed;
    case ModelKind::kUpsampler:
      return upsampler_options.seed;
    default:
      return options.seed;
  }
}

std::string UpsamplerConfigYaml(const UpsamplerTrainOptions& u, int indent) {
  std::ostringstream y;
  WriteFields(y, UpsamplerSettingsFields(), u, indent);
  return y.str();
}

std::string TrainConfigYaml(const TrainOptions& o, int indent) {
  std::ostringstream y;
  WriteFields(y, TrainSettingsFields(), o, indent);
  return y.str();
}

std::string SidecarYaml(const ModelSidecar& s) {
  std::ostringstream y;
  y << "format: " << kModelFormatName << "\n"
    << "version: " << kModelFormatVersion << "\n"
    << "kind: " << ToString(s.kind) << "\n"
    << "code_version: " << Quote(s.code_version) << "\n"
    << "torch_version: " << Quote(s.torch_version) << "\n"
    << "seed: " << s.seed() << "\n"
    << "world_size: " << s.world_size << "\n"
    << "dataset: ";
  WriteFlowFields(y, DatasetInfoFields(), s.dataset);
  y << "\n";
  if (s.kind == ModelKind::kReconstruction) {
    y << "architecture:\n";
    WriteFields(y, TrainArchitectureFields(), s.options, 2);
    y << "config:\n" << TrainConfigYaml(s.options, 2);
  } else if (s.kind == ModelKind::kUpsampler) {
    y << "architecture:\n";
    WriteFields(y, UpsamplerNetworkFields(), s.upsampler_options.network, 2);
    y << "config:\n"
      << UpsamplerConfigYaml(s.upsampler_options, 2) << "threshold: " << FormatNumber(s.threshold)
      << "  # pixel probability at or above which a point\n";
  } else {
    y << "architecture: {network: denoising_autoencoder}\n"
      << "config:\n";
    WriteFields(y, FeatureTrainOptionsFields(), s.feature_options, 2);
  }
  y << "progress: ";
  WriteFlowFields(y, ModelProgressFields(), s.progress);
  y << "\nmetrics:" << (s.metrics.empty() ? " []\n" : "\n");
  for (const EpochMetrics& m : s.metrics) {
    y << "  - ";
    WriteFlowFields(y, EpochMetricsFields(s.kind), m);
    y << "\n";
  }
  return y.str();
}

std::string SidecarPath(const std::string& model_dir) {
  return model_dir + "/" + kModelSidecarFile;
}

}  // namespace millimap::models
