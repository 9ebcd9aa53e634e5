#pragma once
// Timing of the radar simulator (`millimap bench radar`): frames per second on one core in a
// generated office of about 1,100 m^2, the split by stage (tracing; synthesis: the noise, its
// FFTs, the paths; CFAR and angles; the range-azimuth image where the radar config turns it on;
// ghost labels), and the ratio of the whole frame to the bare Embree cost of the same rays.
//
// The generator's office floor is ~275 m^2, so the scene is `tiles` floors of one generated
// office building (seed `building_seed`, floors 0..tiles-1, each with its own outer walls) laid
// side by side in a 2 x 2 grid: one level of ~1,100 m^2 of offices, corridors and atria. Frames
// are taken along the corridors (yaw along the corridor, walking at 1 m/s).
// Bare Embree: every Intersect and Occluded batch the tracer issued for the frame (RayLog), sent
// again through EmbreeScene's batch calls with none of the tracer's logic.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sim/radar/config/radar_config.h"
#include "sim/radar/radar_simulator.h"
#include "sim/scene/mesh/triangle_mesh.h"
#include "sim/scene/model/construction.h"

namespace millimap {

struct RadarBenchOptions {
  RadarConfig radar;               // sensor profile (default: the AWR1443 best-range profile)
  RadarSimulatorOptions simulator;
  int frames = 60;                 // frames timed, >= 1
  uint64_t seed = 1;               // thermal-noise seed of frame i: seed + i
  uint64_t building_seed = 0;      // generator seed of the office
  int tiles = 4;                   // office floors laid side by side, 1 to 4
  double height_m = 0.3;           // m, sensor height above the floor (milliMap's robot)
  bool IsValid(std::string* error) const;
};

struct RadarBenchResult {
  int frames = 0;
  double floor_area_m2 = 0;             // area of the tiles' spaces
  size_t triangles = 0;
  double frames_per_s_one_core = 0;     // frames per second of thread CPU time (whole frame)
  double tracing_ms = 0;                // per frame, thread CPU ms: path tracing
  double synthesis_ms = 0;              // synthesis: noise_ms + noise_fft_ms + paths_ms
  double noise_ms = 0;                  //   the noise's ADC samples
  double noise_fft_ms = 0;              //   their range and Doppler FFTs
  double paths_ms = 0;                  //   the paths into the range-Doppler cube
  double fft_cfar_ms = 0;               // the channels' sum, CFAR, peak grouping, angles, labels
  double image_ms = 0;                  // the range-azimuth image (0 when it is off)
  double labelling_ms = 0;              // geometric ghost labels
  double bare_embree_ms = 0;            // the frame's rays through bare Embree
  double ratio_to_bare_embree = 0;      // whole frame / bare Embree
  double rays_intersected_per_frame = 0;
  double rays_occluded_per_frame = 0;
  double shadow_rays_per_frame = 0;  // of both, the diffuse returns' shadow rays
  double paths_per_frame = 0;
  double points_per_frame = 0;
  std::string ToString() const;
  std::string ToJson() const;
};

// The benchmark scene: `tiles` office floors side by side; `area_m2` (may be null) gets the area
// of their spaces and `poses` (may be null) gets `count` sensor poses along their corridors.
TriangleMesh RadarBenchScene(const RadarBenchOptions& options, const ConstructionLibrary& library,
                             int count, std::vector<Eigen::Isometry3d>* poses, double* area_m2);

// Builds the scene and times the frames on the calling thread.
RadarBenchResult BenchRadar(const RadarBenchOptions& options, const ConstructionLibrary& library);

}  // namespace millimap
