#include "models/features/detection_scores.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace millimap {

double Auroc(const std::vector<double>& positives, const std::vector<double>& negatives) {
  if (positives.empty() || negatives.empty()) return 0.5;
  std::vector<double> neg = negatives;
  std::sort(neg.begin(), neg.end());
  double wins = 0;
  for (const double p : positives) {
    const auto lower = std::lower_bound(neg.begin(), neg.end(), p);
    const auto upper = std::upper_bound(lower, neg.end(), p);
    wins += static_cast<double>(lower - neg.begin()) + 0.5 * static_cast<double>(upper - lower);
  }
  return wins / (static_cast<double>(positives.size()) * static_cast<double>(neg.size()));
}

double DetectionAtFalseRate(const std::vector<double>& positives,
                            const std::vector<double>& negatives, double max_false_rate) {
  if (positives.empty()) return 0;
  std::vector<double> neg = negatives;
  std::sort(neg.begin(), neg.end(), std::greater<double>());
  // At most `allowed` negatives may lie above the threshold: it is the (allowed + 1)-th largest
  // negative score (scores equal to it are not flagged).
  const size_t allowed =
      static_cast<size_t>(std::floor(max_false_rate * static_cast<double>(neg.size()) + 1e-9));
  const double threshold =
      allowed < neg.size() ? neg[allowed] : -std::numeric_limits<double>::infinity();
  const auto detected = std::count_if(positives.begin(), positives.end(),
                                      [threshold](double p) { return p > threshold; });
  return static_cast<double>(detected) / static_cast<double>(positives.size());
}

}  // namespace millimap
