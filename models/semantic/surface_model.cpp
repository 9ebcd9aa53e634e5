#include "models/semantic/surface_model.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/recording/record_codec.h"

namespace millimap::models {
namespace {

constexpr const char* kSidecar = "model.json";
constexpr const char* kFormat = "millimap-surface-classifier";

Json SoiJson(const SoiOptions& o) {
  return {{"width", o.width},
          {"search_min_m", o.search_min_m},
          {"search_max_m", o.search_max_m},
          {"group_gap_s", o.group_gap_s}};
}

// j[key] as T, or InputError naming the sidecar and key.
template <typename T>
T Get(const Json& j, const std::string& key, const std::string& file) {
  if (!j.contains(key)) throw InputError(file + ": key '" + key + "': missing");
  try {
    return j.at(key).get<T>();
  } catch (const Json::exception&) {
    throw InputError(file + ": key '" + key + "': wrong type");
  }
}

}  // namespace

const std::vector<SemanticClass>& KnownSurfaceClasses() {
  static const std::vector<SemanticClass> classes = {SemanticClass::kWall, SemanticClass::kDoor,
                                                     SemanticClass::kGlass, SemanticClass::kLift};
  return classes;
}

int KnownClassIndex(SemanticClass c) {
  const auto& known = KnownSurfaceClasses();
  const auto it = std::find(known.begin(), known.end(), c);
  return it == known.end() ? -1 : static_cast<int>(it - known.begin());
}

std::vector<std::string> KnownClassNames() {
  std::vector<std::string> names;
  for (SemanticClass c : KnownSurfaceClasses()) names.push_back(ToString(c));
  return names;
}

FeatureMatrix SoiFeatures(const SoiDataset& data, const std::vector<size_t>& indices) {
  FeatureMatrix x;
  x.cols = data.options.width;
  const size_t n = indices.empty() ? data.samples.size() : indices.size();
  x.rows = static_cast<int>(n);
  x.values.reserve(n * static_cast<size_t>(x.cols));
  for (size_t k = 0; k < n; ++k) {
    const SoiSample& s = data.samples[indices.empty() ? k : indices[k]];
    if (static_cast<int>(s.soi.size()) != x.cols) {
      throw std::invalid_argument("SoiFeatures: a SOI of " + std::to_string(s.soi.size()) +
                                  " bins in a dataset of width " + std::to_string(x.cols));
    }
    x.values.insert(x.values.end(), s.soi.begin(), s.soi.end());
  }
  return x;
}

void FitStandardiser(const FeatureMatrix& x, std::vector<float>* mean, std::vector<float>* stddev) {
  mean->assign(static_cast<size_t>(x.cols), 0.0f);
  stddev->assign(static_cast<size_t>(x.cols), 1.0f);
  for (int c = 0; c < x.cols; ++c) {
    double sum = 0, sum_sq = 0;
    for (int i = 0; i < x.rows; ++i) sum += x.row(i)[c];
    const double m = x.rows > 0 ? sum / x.rows : 0;
    for (int i = 0; i < x.rows; ++i) sum_sq += (x.row(i)[c] - m) * (x.row(i)[c] - m);
    (*mean)[c] = static_cast<float>(m);
    (*stddev)[c] = static_cast<float>(std::max(1e-3, std::sqrt(sum_sq / std::max(1, x.rows))));
  }
}

FeatureMatrix ApplyStandardiser(const FeatureMatrix& x, const std::vector<float>& mean,
                                const std::vector<float>& stddev) {
  FeatureMatrix out = x;
  for (int i = 0; i < x.rows; ++i) {
    for (int c = 0; c < x.cols; ++c) {
      out.values[static_cast<size_t>(i) * x.cols + c] = (x.row(i)[c] - mean[c]) / stddev[c];
    }
  }
  return out;
}

SurfaceModel::SurfaceModel(SurfaceModelInfo info, std::unique_ptr<SurfaceClassifier> classifier)
    : info_(std::move(info)), classifier_(std::move(classifier)) {}

FeatureMatrix SurfaceModel::Standardise(const FeatureMatrix& raw) const {
  if (raw.cols != info_.soi.width) {
    throw InputError("SOIs of " + std::to_string(raw.cols) + " bins, the model reads " +
                     std::to_string(info_.soi.width));
  }
  if (!classifier_->standardised()) return raw;
  return ApplyStandardiser(raw, info_.mean, info_.stddev);
}

std::vector<float> SurfaceModel::Probabilities(const FeatureMatrix& raw) const {
  return classifier_->Predict(Standardise(raw));
}

std::vector<int> SurfaceModel::Decide(const std::vector<float>& probabilities) const {
  const size_t k = KnownSurfaceClasses().size();
  std::vector<int> out(probabilities.size() / k);
  for (size_t i = 0; i < out.size(); ++i) {
    const float* p = probabilities.data() + i * k;
    const size_t best = std::max_element(p, p + k) - p;
    out[i] = p[best] < info_.unknown_threshold ? kUnknownLabel : static_cast<int>(best);
  }
  return out;
}

void SurfaceModel::CheckCompatible(const SoiDataset& data, const std::string& what) const {
  if (data.options.width != info_.soi.width) {
    throw InputError(what + ": SOIs of width " + std::to_string(data.options.width) +
                     ", the model reads width " + std::to_string(info_.soi.width));
  }
  if (std::abs(data.bin_m - info_.bin_m) > 1e-3 * info_.bin_m) {
    throw InputError(what + ": profiles of " + std::to_string(data.bin_m) +
                     " m a bin, the model was trained on " + std::to_string(info_.bin_m) + " m");
  }
}

void SurfaceModel::Save(const std::string& dir) const {
  CreateDirectories(dir);
  Json j;
  j["format"] = kFormat;
  j["version"] = 1;
  j["classifier"] = ToString(info_.kind);
  j["hyperparameters"] = classifier_->Hyperparameters();
  j["classes"] = KnownClassNames();
  j["soi"] = SoiJson(info_.soi);
  j["profile"] = {{"bin_m", info_.bin_m}, {"unit", info_.unit}};
  if (classifier_->standardised()) j["standardise"] = {{"mean", info_.mean}, {"std", info_.stddev}};
  j["unknown_threshold"] = info_.unknown_threshold;
  j["weights"] = classifier_->WeightsFile();
  j["training"] = info_.training;
  WriteFileAtomic(dir + "/" + classifier_->WeightsFile(), classifier_->Serialise());
  WriteFileAtomic(dir + "/" + kSidecar, j.dump(2) + "\n");
}

SurfaceModel SurfaceModel::Load(const std::string& dir) {
  const std::string file = dir + "/" + kSidecar;
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError(file +
                     ": no model sidecar (expected a folder from `millimap classify "
                     "train`)");
  }
  const Json j = Json::parse(ReadWholeFile(file), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(file + ": not valid JSON");
  if (Get<std::string>(j, "format", file) != kFormat) {
    throw InputError(file + ": key 'format': expected " + kFormat);
  }
  SurfaceModelInfo info;
  const std::string kind = Get<std::string>(j, "classifier", file);
  if (!ParseClassifierKind(kind, &info.kind)) {
    throw InputError(file + ": key 'classifier': unknown '" + kind + "'");
  }
  if (Get<std::vector<std::string>>(j, "classes", file) != KnownClassNames()) {
    throw InputError(file + ": key 'classes': expected [wall, door, glass, lift]");
  }
  const Json soi = Get<Json>(j, "soi", file);
  info.soi.width = Get<int>(soi, "width", file);
  info.soi.search_min_m = Get<double>(soi, "search_min_m", file);
  info.soi.search_max_m = Get<double>(soi, "search_max_m", file);
  info.soi.group_gap_s = Get<double>(soi, "group_gap_s", file);
  std::string error;
  if (!info.soi.IsValid(&error)) throw InputError(file + ": key 'soi': " + error);
  const Json profile = Get<Json>(j, "profile", file);
  info.bin_m = Get<double>(profile, "bin_m", file);
  info.unit = Get<std::string>(profile, "unit", file);
  info.unknown_threshold = Get<double>(j, "unknown_threshold", file);
  info.training = j.value("training", Json::object());
  auto classifier = MakeClassifier(info.kind, Get<Json>(j, "hyperparameters", file));
  if (classifier->standardised()) {
    const Json s = Get<Json>(j, "standardise", file);
    info.mean = Get<std::vector<float>>(s, "mean", file);
    info.stddev = Get<std::vector<float>>(s, "std", file);
    if (static_cast<int>(info.mean.size()) != info.soi.width ||
        info.stddev.size() != info.mean.size()) {
      throw InputError(file + ": key 'standardise': expected " + std::to_string(info.soi.width) +
                       " values (the SOI width)");
    }
  }
  const std::string weights = dir + "/" + classifier->WeightsFile();
  try {
    classifier->Deserialise(ReadWholeFile(weights), static_cast<int>(KnownSurfaceClasses().size()),
                            info.soi.width);
  } catch (const InputError& e) {
    throw InputError(weights + ": " + e.what());
  }
  return SurfaceModel(std::move(info), std::move(classifier));
}

}  // namespace millimap::models
