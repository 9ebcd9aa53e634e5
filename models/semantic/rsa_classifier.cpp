#include "models/semantic/rsa_classifier.h"

#include <algorithm>
#include <stdexcept>

#include "sim/core/error.h"

namespace millimap::models {
namespace {

float Peak(const float* row, int cols) { return *std::max_element(row, row + cols); }

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// The threshold between peaks of a lower class `lo` and a higher one `hi` with the best
// balanced accuracy (mean of the two recalls).
double BestThreshold(std::vector<double> lo, std::vector<double> hi) {
  std::sort(lo.begin(), lo.end());
  std::sort(hi.begin(), hi.end());
  std::vector<double> candidates;
  for (const auto* v : {&lo, &hi}) candidates.insert(candidates.end(), v->begin(), v->end());
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  double best = candidates.front() - 1, best_score = -1;
  for (size_t i = 0; i + 1 < candidates.size(); ++i) {
    const double t = 0.5 * (candidates[i] + candidates[i + 1]);
    const double below = std::lower_bound(lo.begin(), lo.end(), t) - lo.begin();
    const double above = hi.end() - std::lower_bound(hi.begin(), hi.end(), t);
    const double score = 0.5 * (below / lo.size() + above / hi.size());
    if (score > best_score) {
      best_score = score;
      best = t;
    }
  }
  return best;
}

}  // namespace

void RsaClassifier::Train(const FeatureMatrix& x, const std::vector<int>& labels, int num_classes,
                          uint64_t /*seed*/) {
  num_classes_ = num_classes;
  std::vector<std::vector<double>> peaks(static_cast<size_t>(num_classes));
  for (int i = 0; i < x.rows; ++i) peaks[labels[i]].push_back(Peak(x.row(i), x.cols));
  std::vector<std::pair<double, int>> medians;
  for (int c = 0; c < num_classes; ++c) {
    if (peaks[c].empty()) throw std::invalid_argument("RsaClassifier: a class has no samples");
    medians.emplace_back(Median(peaks[c]), c);
  }
  std::sort(medians.begin(), medians.end());
  order_.clear();
  thresholds_.clear();
  for (const auto& [median, c] : medians) order_.push_back(c);
  for (size_t i = 0; i + 1 < order_.size(); ++i) {
    thresholds_.push_back(BestThreshold(peaks[order_[i]], peaks[order_[i + 1]]));
  }
  // Neighbouring pairs are fitted on their own; keep the thresholds increasing.
  for (size_t i = 1; i < thresholds_.size(); ++i) {
    thresholds_[i] = std::max(thresholds_[i], thresholds_[i - 1]);
  }
}

std::vector<float> RsaClassifier::Predict(const FeatureMatrix& x) const {
  std::vector<float> out(static_cast<size_t>(x.rows) * num_classes_, 0.0f);
  for (int i = 0; i < x.rows; ++i) {
    const double peak = Peak(x.row(i), x.cols);
    const size_t slot =
        std::upper_bound(thresholds_.begin(), thresholds_.end(), peak) - thresholds_.begin();
    out[static_cast<size_t>(i) * num_classes_ + order_[slot]] = 1.0f;
  }
  return out;
}

std::string RsaClassifier::Serialise() const {
  return Json{{"order", order_}, {"thresholds_db", thresholds_}}.dump(2) + "\n";
}

void RsaClassifier::Deserialise(const std::string& bytes, int num_classes, int /*soi_width*/) {
  const Json j = Json::parse(bytes, nullptr, false);
  if (j.is_discarded() || !j.contains("order") || !j.contains("thresholds_db")) {
    throw InputError("RSA weights: expected JSON with order and thresholds_db");
  }
  order_ = j["order"].get<std::vector<int>>();
  thresholds_ = j["thresholds_db"].get<std::vector<double>>();
  num_classes_ = num_classes;
  if (static_cast<int>(order_.size()) != num_classes || thresholds_.size() + 1 != order_.size()) {
    throw InputError("RSA weights: " + std::to_string(order_.size()) + " classes, expected " +
                     std::to_string(num_classes));
  }
}

}  // namespace millimap::models
