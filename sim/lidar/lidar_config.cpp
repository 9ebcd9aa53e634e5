#include "sim/lidar/lidar_config.h"

#include <cmath>
#include <sstream>

namespace millimap {

static bool Fail(std::string* error, const std::string& key, const std::string& what) {
  if (error != nullptr) *error = "key '" + key + "': " + what;
  return false;
}

bool LidarConfig::IsValid(std::string* error) const {
  if (ring_count < 1) return Fail(error, "ring_count", "expected at least 1 ring");
  if (!(elevation_min_deg >= -90 && elevation_max_deg <= 90)) {
    return Fail(error, "elevation_min_deg", "expected elevations within [-90, 90] deg");
  }
  if (!(elevation_max_deg >= elevation_min_deg)) {
    return Fail(error, "elevation_max_deg", "expected >= elevation_min_deg");
  }
  if (ring_count > 1 && elevation_max_deg == elevation_min_deg) {
    return Fail(error, "elevation_max_deg", "expected > elevation_min_deg for several rings");
  }
  if (!(azimuth_step_deg > 0 && azimuth_step_deg <= 360)) {
    return Fail(error, "azimuth_step_deg", "expected a step in (0, 360] deg");
  }
  if (!(rotation_hz > 0)) return Fail(error, "rotation_hz", "expected a rate > 0 Hz");
  if (!(max_range_m > 0)) return Fail(error, "max_range_m", "expected a range > 0 m");
  if (!(range_noise_sigma_m >= 0)) {
    return Fail(error, "range_noise_sigma_m", "expected a sigma >= 0 m");
  }
  if (!(wavelength_nm > 0)) return Fail(error, "wavelength_nm", "expected a wavelength > 0 nm");
  if (!(pulse_half_power_ns > 0)) {
    return Fail(error, "pulse_half_power_ns", "expected a pulse width > 0 ns");
  }
  if (!(threshold_reflectance > 0 && threshold_reflectance <= 1)) {
    return Fail(error, "threshold_reflectance", "expected a reflectance in (0, 1]");
  }
  if (!(threshold_range_m > 0)) return Fail(error, "threshold_range_m", "expected a range > 0 m");
  if (!(overlap_start_m >= 0)) return Fail(error, "overlap_start_m", "expected a range >= 0 m");
  if (!(overlap_full_m > overlap_start_m)) {
    return Fail(error, "overlap_full_m", "expected a range > overlap_start_m");
  }
  if (!(soft_step_m > 0 && soft_step_m <= 0.5 * PulseRangeLength())) {
    return Fail(error, "soft_step_m", "expected a step in (0, c tau_H / 2] m");
  }
  if (max_surface_layers < 1) {
    return Fail(error, "max_surface_layers", "expected at least 1 surface");
  }
  return true;
}

std::string LidarConfig::ToString() const {
  std::ostringstream s;
  s << "Lidar(" << ring_count << " rings " << elevation_min_deg << ".." << elevation_max_deg
    << " deg, " << AzimuthCount() << " x " << azimuth_step_deg << " deg at " << rotation_hz
    << " Hz, range " << max_range_m << " m, noise " << range_noise_sigma_m << " m, "
    << wavelength_nm << " nm, pulse " << pulse_half_power_ns << " ns, threshold "
    << threshold_reflectance << " at " << threshold_range_m << " m)";
  return s.str();
}

int LidarConfig::AzimuthCount() const {
  return std::max(1, static_cast<int>(std::lround(360.0 / azimuth_step_deg)));
}

double LidarConfig::ElevationRad(int ring) const {
  const double step =
      ring_count > 1 ? (elevation_max_deg - elevation_min_deg) / (ring_count - 1) : 0.0;
  return (elevation_min_deg + ring * step) * M_PI / 180.0;
}

double LidarConfig::AzimuthRad(int column) const { return 2.0 * M_PI * column / AzimuthCount(); }

Eigen::Vector3d LidarConfig::BeamDirection(int ring, int column) const {
  const double el = ElevationRad(ring);
  const double az = AzimuthRad(column);
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

double LidarConfig::PulseRangeLength() const { return kSpeedOfLight * pulse_half_power_ns * 1e-9; }

double LidarConfig::ReceiverThreshold() const {
  return threshold_reflectance / (M_PI * threshold_range_m * threshold_range_m);
}

}  // namespace millimap
