#include "models/semantic/stop_probabilities.h"

#include <algorithm>
#include <map>

namespace millimap::models {

std::vector<StopProbabilities> CombineStops(const SoiDataset& data,
                                            const std::vector<float>& probabilities, size_t k) {
  std::map<int, std::vector<size_t>> rows_of_stop;
  for (size_t i = 0; i < data.samples.size(); ++i) rows_of_stop[data.samples[i].group].push_back(i);
  std::vector<StopProbabilities> stops;
  for (auto& [stop, rows] : rows_of_stop) {
    StopProbabilities s;
    s.stop = stop;
    s.mean.assign(k, 0.0);
    for (size_t r : rows) {
      for (size_t c = 0; c < k; ++c) s.mean[c] += probabilities[r * k + c];
    }
    for (double& m : s.mean) m /= static_cast<double>(rows.size());
    s.best = static_cast<size_t>(std::max_element(s.mean.begin(), s.mean.end()) - s.mean.begin());
    s.confidence = s.mean[s.best];
    s.rows = std::move(rows);
    stops.push_back(std::move(s));
  }
  return stops;
}

}  // namespace millimap::models
