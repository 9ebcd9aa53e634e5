#include "models/semantic/surface_evaluation.h"

#include <algorithm>
#include <cstdio>

#include "models/features/detection_scores.h"
#include "models/semantic/stop_probabilities.h"
#include "sim/core/error.h"

namespace millimap::models {
namespace {

void EvaluateStops(const SoiDataset& data, const std::vector<float>& p, double threshold,
                   SurfaceEvaluation::Stops* out) {
  const size_t k = KnownSurfaceClasses().size();
  std::vector<int> truth, predicted;
  std::vector<double> known_scores, other_scores;
  for (const StopProbabilities& stop : CombineStops(data, p, k)) {
    const int label = KnownClassIndex(data.samples[stop.rows.front()].label);
    const bool unknown = stop.confidence < threshold;
    (label < 0 ? other_scores : known_scores).push_back(1.0 - stop.confidence);
    if (label < 0) {
      ++out->out_of_set;
      out->out_of_set_detected += unknown ? 1 : 0;
      continue;
    }
    truth.push_back(label);
    predicted.push_back(static_cast<int>(stop.best));
    out->known_rejected += unknown ? 1 : 0;
  }
  out->closed_set = MakeReport(truth, predicted, KnownClassNames());
  out->known_rejected_rate = truth.empty() ? 0.0 : double(out->known_rejected) / truth.size();
  out->detection_rate =
      out->out_of_set > 0 ? double(out->out_of_set_detected) / out->out_of_set : 0.0;
  out->auroc = Auroc(other_scores, known_scores);
  out->detection_at_5pct = DetectionAtFalseRate(other_scores, known_scores, 0.05);
}

}  // namespace

SurfaceEvaluation EvaluateSurfaceModel(const SurfaceModel& model, const SoiDataset& data) {
  model.CheckCompatible(data, data.runs.empty() ? "dataset" : data.runs.front());
  const size_t k = KnownSurfaceClasses().size();
  const std::vector<float> p = model.Probabilities(SoiFeatures(data));
  const std::vector<int> decided = model.Decide(p);
  std::vector<int> truth, closed, open;
  SurfaceEvaluation e;
  e.unknown_threshold = model.info().unknown_threshold;
  std::vector<double> known_scores, other_scores;  // 1 - top probability
  for (size_t i = 0; i < data.samples.size(); ++i) {
    const int label = KnownClassIndex(data.samples[i].label);
    const float* row = p.data() + i * k;
    (label < 0 ? other_scores : known_scores).push_back(1.0 - *std::max_element(row, row + k));
    if (label < 0) {
      ++e.out_of_set;
      e.out_of_set_detected += decided[i] == kUnknownLabel ? 1 : 0;
      continue;
    }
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
  e.auroc = Auroc(other_scores, known_scores);
  EvaluateStops(data, p, e.unknown_threshold, &e.stops);
  return e;
}

Json SurfaceEvaluation::ToJson() const {
  return {{"closed_set", closed_set.ToJson()},
          {"open_set", open_set.ToJson()},
          {"unknown_threshold", unknown_threshold},
          {"known_rejected", known_rejected},
          {"known_rejected_rate", known_rejected_rate},
          {"out_of_set", out_of_set},
          {"out_of_set_detected", out_of_set_detected},
          {"detection_rate", detection_rate},
          {"auroc", auroc},
          {"stops",
           {{"closed_set", stops.closed_set.ToJson()},
            {"known_rejected", stops.known_rejected},
            {"known_rejected_rate", stops.known_rejected_rate},
            {"out_of_set", stops.out_of_set},
            {"out_of_set_detected", stops.out_of_set_detected},
            {"detection_rate", stops.detection_rate},
            {"auroc", stops.auroc},
            {"detection_at_5pct_rejected", stops.detection_at_5pct}}}};
}

std::string SurfaceEvaluation::ToText() const {
  char line[400];
  std::string text = "closed set (most probable class):\n" + closed_set.ToText();
  std::snprintf(line, sizeof line,
                "out-of-set threshold %.2f: %ld of %ld known samples called unknown (%.1f %%)",
                unknown_threshold, known_rejected, closed_set.samples, 100 * known_rejected_rate);
  text += line;
  if (out_of_set > 0) {
    std::snprintf(line, sizeof line, "; %ld of %ld out-of-set samples detected (%.1f %%)",
                  out_of_set_detected, out_of_set, 100 * detection_rate);
    text += line;
  }
  std::snprintf(line, sizeof line,
                "\nper stop (mean of its profiles' probabilities): accuracy %.3f, macro-F1 %.3f "
                "over %ld known stops; %ld called unknown (%.1f %%)",
                stops.closed_set.accuracy, stops.closed_set.macro_f1, stops.closed_set.samples,
                stops.known_rejected, 100 * stops.known_rejected_rate);
  text += line;
  if (out_of_set == 0) return text + "\nno out-of-set samples (class other) to detect\n";
  std::snprintf(line, sizeof line,
                "; %ld of %ld out-of-set stops detected (%.1f %%), %.1f %% where 5 %% of known "
                "stops are rejected\nout-of-set AUROC (score 1 - top probability): %.3f per "
                "sample, %.3f per stop\n",
                stops.out_of_set_detected, stops.out_of_set, 100 * stops.detection_rate,
                100 * stops.detection_at_5pct, auroc, stops.auroc);
  return text + line;
}

}  // namespace millimap::models
