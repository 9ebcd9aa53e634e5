#include "models/semantic/surface_evaluation.h"

#include <algorithm>
#include <cstdio>

#include "sim/core/error.h"

namespace millimap::models {

SurfaceEvaluation EvaluateSurfaceModel(const SurfaceModel& model, const SoiDataset& data) {
  model.CheckCompatible(data, data.runs.empty() ? "dataset" : data.runs.front());
  const size_t k = KnownSurfaceClasses().size();
  const std::vector<float> p = model.Probabilities(SoiFeatures(data));
  const std::vector<int> decided = model.Decide(p);
  std::vector<int> truth, closed, open;
  SurfaceEvaluation e;
  e.unknown_threshold = model.info().unknown_threshold;
  for (size_t i = 0; i < data.samples.size(); ++i) {
    const int label = KnownClassIndex(data.samples[i].label);
    if (label < 0) {
      ++e.out_of_set;
      e.out_of_set_detected += decided[i] == kUnknownLabel ? 1 : 0;
      continue;
    }
    const float* row = p.data() + i * k;
    truth.push_back(label);
    closed.push_back(static_cast<int>(std::max_element(row, row + k) - row));
    open.push_back(decided[i]);
    e.known_rejected += decided[i] == kUnknownLabel ? 1 : 0;
  }
  if (truth.empty()) {
    throw InputError((data.runs.empty() ? std::string("dataset") : data.runs.front()) +
                     ": no profiles of a known class (wall, door, glass, lift) to evaluate");
  }
  e.closed_set = MakeReport(truth, closed, KnownClassNames());
  e.open_set = MakeReport(truth, open, KnownClassNames());
  e.known_rejected_rate = static_cast<double>(e.known_rejected) / truth.size();
  e.detection_rate =
      e.out_of_set > 0 ? static_cast<double>(e.out_of_set_detected) / e.out_of_set : 0.0;
  return e;
}

Json SurfaceEvaluation::ToJson() const {
  return {{"closed_set", closed_set.ToJson()},          {"open_set", open_set.ToJson()},
          {"unknown_threshold", unknown_threshold},     {"known_rejected", known_rejected},
          {"known_rejected_rate", known_rejected_rate}, {"out_of_set", out_of_set},
          {"out_of_set_detected", out_of_set_detected}, {"detection_rate", detection_rate}};
}

std::string SurfaceEvaluation::ToText() const {
  char line[200];
  std::snprintf(line, sizeof line,
                "out-of-set threshold %.2f: %ld of %ld known samples called unknown (%.1f %%); "
                "%ld of %ld out-of-set samples detected (%.1f %%)\n",
                unknown_threshold, known_rejected, closed_set.samples, 100 * known_rejected_rate,
                out_of_set_detected, out_of_set, 100 * detection_rate);
  return "closed set (most probable class):\n" + closed_set.ToText() + line;
}

}  // namespace millimap::models
