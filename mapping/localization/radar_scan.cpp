#include "mapping/localization/radar_scan.h"

#include <cmath>

#include "sim/core/error.h"

namespace millimap::mapping {

bool RadarScanOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (!(half_fov_rad > 0 && half_fov_rad <= 3.14159265358979323846)) {
    return fail("half_fov_rad: expected an angle in (0, pi]");
  }
  if (beams < 2) return fail("beams: expected at least 2");
  if (!(range_min >= 0 && range_max > range_min)) {
    return fail("range_min, range_max: expected 0 <= range_min < range_max");
  }
  return true;
}

RangeScan RadarPointsToScan(const std::vector<Eigen::Vector2d>& points,
                            const RadarScanOptions& options) {
  std::string error;
  RequireInput(options.IsValid(&error), "radar scan options", error);
  RangeScan scan;
  scan.angle_increment = 2 * options.half_fov_rad / options.beams;
  scan.angle_min = -options.half_fov_rad + 0.5 * scan.angle_increment;
  scan.range_max = options.range_max;
  scan.ranges.assign(static_cast<size_t>(options.beams), options.range_max);
  for (const Eigen::Vector2d& p : points) {
    const double range = p.norm();
    if (!(range >= options.range_min && range < options.range_max)) continue;
    const double bearing = std::atan2(p.y(), p.x());
    const int beam = static_cast<int>(
        std::floor((bearing + options.half_fov_rad) / scan.angle_increment));
    if (beam < 0 || beam >= options.beams) continue;
    double& r = scan.ranges[static_cast<size_t>(beam)];
    if (range < r) r = range;
  }
  return scan;
}

}  // namespace millimap::mapping
