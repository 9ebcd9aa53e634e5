#pragma once
// One simulated radar frame at a pose: ray-traced paths (path_tracer.h) through the signal chain
// (radar_signal_chain.h), with each point then labelled a ghost when no surface of the scene
// lies within `ghost_distance_m` of it (sim/scene/surface_distance.h). Ghosts are never added:
// they are the detections that multi-bounce paths leave where nothing is.

#include <Eigen/Geometry>

#include <memory>
#include <string>

#include "sim/radar/path_tracer.h"
#include "sim/radar/radar_config.h"
#include "sim/radar/radar_detections.h"
#include "sim/radar/radar_signal_chain.h"
#include "sim/scene/surface_distance.h"

namespace millimap {

struct RadarSimulatorOptions {
  PathTracerOptions tracer;
  // m: a point farther than this from every surface is a ghost. About 3 range bins, and the
  // lateral error of a 15-degree beam's peak estimate at a wall seen face-on.
  double ghost_distance_m = 0.2;

  bool IsValid(std::string* error) const;
};

// CPU seconds spent in each stage of the frames simulated so far (the benchmark's split).
struct RadarTiming {
  double tracing_s = 0;    // path tracing, Embree queries included
  double signal_s = 0;     // synthesis, FFTs, CFAR, angles
  double labelling_s = 0;  // ghost labels
  size_t frames = 0;
  size_t paths = 0;
};

class RadarSimulator {
 public:
  // Everything passed in must outlive the simulator. Throws InputError on invalid options.
  RadarSimulator(const EmbreeScene& scene, const ConstructionLibrary& library,
                 const RadarConfig& config, const RadarSimulatorOptions& options);

  // The detections of one frame of a radar at `world_T_sensor` moving at `velocity_world`;
  // thermal noise from `seed`. Thread-safe; `timing` (may be null) is not shared across threads.
  RadarDetections Simulate(const Eigen::Isometry3d& world_T_sensor,
                           const Eigen::Vector3d& velocity_world, uint64_t seed,
                           RadarTiming* timing = nullptr) const;

  const RadarPathTracer& tracer() const { return tracer_; }
  const RadarSignalChain& chain() const { return chain_; }

 private:
  RadarSimulatorOptions options_;
  RadarPathTracer tracer_;
  RadarSignalChain chain_;
  SurfaceDistance surfaces_;
};

}  // namespace millimap
