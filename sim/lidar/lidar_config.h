#pragma once
// A spinning multi-beam lidar such as the Velodyne VLP-16 (its datasheet): rings of fixed
// elevation swept in azimuth, a 905 nm pulsed laser and a thresholded receiver. Defaults are the
// VLP-16 at 10 Hz; configs/lidar/vlp16.yaml holds the same values with their sources.

#include <Eigen/Geometry>
#include <string>

#include "sim/core/field_table.h"
#include "sim/core/physical_constants.h"

namespace millimap {

struct LidarConfig {
  std::string sensor = "Velodyne VLP-16";  // the lidar's name, as the Recordings' headers give it
  int ring_count = 16;                // number of channels (rings), >= 1
  double elevation_min_deg = -15.0;   // deg, elevation of the lowest ring
  double elevation_max_deg = 15.0;    // deg, elevation of the highest ring (2 deg steps)
  double azimuth_step_deg = 0.2;      // deg between firings of one ring (0.2 deg at 10 Hz)
  double rotation_hz = 10.0;          // Hz, revolutions per second (scan period 1 / rate)
  double max_range_m = 100.0;         // m, beams are traced this far
  double range_noise_sigma_m = 0.03;  // m, Gaussian range noise sigma (about 3 cm accuracy)
  double wavelength_nm = 905.0;       // nm, laser wavelength (surface data are for 905 nm)
  double pulse_half_power_ns = 20.0;  // ns, tau_H of the sin^2 pulse (Hahner et al.: 20 ns)
  // Receiver threshold, expressed as the target that just reaches it: a Lambertian target of
  // this reflectance at this range, seen head-on in clear air (threshold = rho / (pi R^2)).
  double threshold_reflectance = 0.1;  // in (0, 1]
  double threshold_range_m = 100.0;    // m, > 0
  // Transmitter/receiver overlap (the crossover function xi(r) of Hahner et al.): no signal
  // closer than overlap_start_m, full overlap beyond overlap_full_m, linear between. Our
  // assumption for a VLP-16-sized biaxial head.
  double overlap_start_m = 0.9;  // m, >= 0
  double overlap_full_m = 1.0;   // m, > overlap_start_m
  double soft_step_m = 0.05;     // m, range step of the smoke-echo integral
  int max_surface_layers = 4;    // surfaces a beam may pass through (glass) before it stops
  // Pose of the sensor in the robot base frame (REP-103: x forward, y left, z up): 0.4 m up, as
  // the bundled configs/lidar/vlp16.yaml, so a partial config does not put the lidar on the floor.
  Eigen::Isometry3d mount = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.4));

  // The rules of LidarConfigFields(), then the keys against each other; `error` is
  // "key '<key>': <what>".
  bool IsValid(std::string* error) const;
  std::string ToString() const;

  int AzimuthCount() const;  // firings per ring per revolution (1800 at 0.2 deg)
  int BeamCount() const { return ring_count * AzimuthCount(); }
  double ElevationRad(int ring) const;
  double AzimuthRad(int column) const;
  // Unit direction of beam (ring, column) in the sensor frame.
  Eigen::Vector3d BeamDirection(int ring, int column) const;
  // Pulse length in range, L = c tau_H, m.
  double PulseRangeLength() const;
  // Normalised threshold power q_th = rho_th / (pi R_th^2), 1/(m^2 sr) (see lidar_beam.h).
  double ReceiverThreshold() const;
};

// The keys of a lidar config (configs/lidar/vlp16.yaml), with their rules and comments
// (sim/core/field_table.h); the mount is read by tools/config/mount_config.h.
const FieldTable<LidarConfig>& LidarConfigFields();

}  // namespace millimap
