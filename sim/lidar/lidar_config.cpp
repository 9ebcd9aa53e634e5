#include "sim/lidar/lidar_config.h"

#include <cmath>
#include <sstream>

namespace millimap {

static bool Fail(std::string* error, const std::string& key, const std::string& what) {
  if (error != nullptr) *error = "key '" + key + "': " + what;
  return false;
}

const FieldTable<LidarConfig>& LidarConfigFields() {
  using L = LidarConfig;
  static const FieldTable<LidarConfig> table = {
      Field("sensor", &L::sensor, AnyValue(), "the name the Recordings give"),
      Field("ring_count", &L::ring_count, AtLeast(1, "ring"),
            "channels (rings); ring 0 is the lowest"),
      Field("elevation_min_deg", &L::elevation_min_deg, AtLeast(-90, "deg"),
            "deg, lowest ring (VLP-16: -15 to +15 deg in 2 deg steps)"),
      Field("elevation_max_deg", &L::elevation_max_deg, AtMost(90, "deg"), "deg, highest ring"),
      Field("azimuth_step_deg", &L::azimuth_step_deg, Within("(]", 0, 360, "deg"),
            "deg between firings of a ring (VLP-16: 0.1-0.4 deg at 5-20 Hz; 0.2 at 10 Hz)"),
      Field("rotation_hz", &L::rotation_hz, Above(0, "Hz"), "Hz, revolutions per second"),
      Field("max_range_m", &L::max_range_m, Above(0, "m"),
            "m, beams are traced this far (VLP-16 datasheet: 100 m)"),
      Field("range_noise_sigma_m", &L::range_noise_sigma_m, AtLeast(0, "m"),
            "m, Gaussian range noise sigma (datasheet accuracy about +-3 cm)"),
      Field("wavelength_nm", &L::wavelength_nm, Above(0, "nm"),
            "nm, laser wavelength; surfaces use their 905 nm reflectance"),
      Field("pulse_half_power_ns", &L::pulse_half_power_ns, Above(0, "ns"),
            "ns, half-power width tau_H of the sin^2 pulse (Hahner et al. 2021)"),
      Field("threshold_reflectance", &L::threshold_reflectance, Within("(]", 0, 1),
            "receiver threshold: a head-on Lambertian target of this reflectance ..."),
      Field("threshold_range_m", &L::threshold_range_m, Above(0, "m"),
            "... at this range just reaches it, m (datasheet: 100 m for a 10 % target)"),
      Field("overlap_start_m", &L::overlap_start_m, AtLeast(0, "m"),
            "m, nothing is received from closer (transmitter/receiver overlap, Hahner et al.)"),
      Field("overlap_full_m", &L::overlap_full_m, AnyValue(), "m, full overlap beyond"),
      Field("soft_step_m", &L::soft_step_m, Above(0, "m"),
            "m, range step for integrating the smoke's own echo"),
      Field("max_surface_layers", &L::max_surface_layers, AtLeast(1, "surface"),
            "surfaces (glass panes) a beam may pass through before it stops"),
  };
  return table;
}

// The rules of each key are in the table above; what follows checks keys against each other.
bool LidarConfig::IsValid(std::string* error) const {
  std::string rule;
  if (!CheckFields(LidarConfigFields(), *this, &rule)) {
    const size_t colon = rule.find(": ");
    return Fail(error, rule.substr(0, colon), rule.substr(colon + 2));
  }
  if (!(elevation_max_deg >= elevation_min_deg)) {
    return Fail(error, "elevation_max_deg", "expected >= elevation_min_deg");
  }
  if (ring_count > 1 && elevation_max_deg == elevation_min_deg) {
    return Fail(error, "elevation_max_deg", "expected > elevation_min_deg for several rings");
  }
  if (!(overlap_full_m > overlap_start_m)) {
    return Fail(error, "overlap_full_m", "expected a range > overlap_start_m");
  }
  if (!(soft_step_m <= 0.5 * PulseRangeLength())) {
    return Fail(error, "soft_step_m", "expected a step in (0, c tau_H / 2] m");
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
