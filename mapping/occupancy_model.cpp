#include "mapping/occupancy_model.h"

#include <cmath>
#include <sstream>

namespace millimap::mapping {

double LogOdds(double probability) { return std::log(probability / (1.0 - probability)); }

double Probability(double log_odds) { return 1.0 / (1.0 + std::exp(-log_odds)); }

bool OccupancyModel::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (!(clamp_min > 0 && clamp_min < prob_miss))
    return fail("clamp_min: expected 0 < clamp_min < prob_miss");
  if (!(prob_miss < 0.5)) return fail("prob_miss: expected below 0.5");
  if (!(prob_hit > 0.5)) return fail("prob_hit: expected above 0.5");
  if (!(clamp_max > prob_hit && clamp_max < 1))
    return fail("clamp_max: expected prob_hit < clamp_max < 1");
  if (!(occupied_thresh >= clamp_min && occupied_thresh <= clamp_max)) {
    return fail("occupied_thresh: expected between clamp_min and clamp_max");
  }
  return true;
}

std::string OccupancyModel::ToString() const {
  std::ostringstream s;
  s << "OccupancyModel{hit " << prob_hit << ", miss " << prob_miss << ", clamp [" << clamp_min
    << ", " << clamp_max << "], thresh " << occupied_thresh << "}";
  return s.str();
}

}  // namespace millimap::mapping
