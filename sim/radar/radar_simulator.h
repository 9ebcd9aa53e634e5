#pragma once
// One simulated radar frame at a pose: ray-traced paths (path_tracer.h) through the signal chain
// (radar_signal_chain.h), which labels each point a ghost when most of its cell's power came over
// paths of two or more bounces; each point then also gets the geometric label of
// geometric_ghost_label.h (line of sight through an opaque vertical surface, or nothing vertical
// within `ghost_distance_m`). Ghosts are never added: they are the detections that multi-bounce
// paths leave where nothing is.
// Smoke (SetSmoke): each path's amplitude gain is scaled by exp(-tau_radar / 2), tau_radar the
// radar's power optical depth along the path (radar_smoke_attenuation.h: soot absorbs and
// scatters at 77 GHz in the Rayleigh regime, ~1e-3 of its optical extinction per unit length or
// less). The tracer does not keep each path's segments, so the path is approximated by its
// arrival leg: out and back along the arrival direction to half the path length, i.e.
// tau_radar = 2 * ratio * tau_optical(sensor, sensor + (L / 2) arrival). Exact for direct
// echoes; for multipath it samples the smoke along the leg where the ghost appears.

#include <Eigen/Geometry>

#include <memory>
#include <string>

#include "sim/radar/config/radar_config.h"
#include "sim/radar/detection/radar_detections.h"
#include "sim/radar/detection/radar_signal_chain.h"
#include "sim/radar/geometric_ghost_label.h"
#include "sim/radar/tracer/path_tracer.h"
#include "sim/radar/tracer/radar_smoke_attenuation.h"
#include "sim/smoke/smoke_field.h"

namespace millimap {

struct RadarSimulatorOptions {
  PathTracerOptions tracer;
  GeometricGhostOptions ghost;  // the geometric label (geometric_ghost_label.h)
  // dB: a return whose SNR alone in its range-Doppler cell (RadarSignalChain::CellSnr) is below
  // this is not synthesised. The tracer already drops those below it even at boresight (the
  // antenna pattern only lowers the SNR), before tracing their shadow rays. Thousands of weak
  // diffuse returns at -30 dB each add up to ~20 dB under the thermal noise of a cell, so the
  // detections hardly change (bench radar: 67.27 -> 67.15 points a frame).
  double min_path_snr_db = -30;
  // Paths off layered constructions take the construction's reflection across the chirp, not
  // only at the carrier (layered_range_spectra.h): internal echoes and angle-dependent ripple.
  bool layered_spectra = true;

  bool IsValid(std::string* error) const;
};

// The keys of the radar YAML's simulation: section (configs/radar/awr1443.yaml), one flat map:
// PathTracerFields(), GeometricGhostFields() and the simulator's own, with their rules and
// comments.
const FieldTable<RadarSimulatorOptions>& RadarSimulatorFields();

// CPU seconds spent in each stage of the frames simulated so far (the benchmark's split).
struct RadarTiming {
  double tracing_s = 0;      // path tracing, Embree queries included
  SignalChainTiming signal;  // synthesis, FFTs, CFAR, angles, the range-azimuth image
  double labelling_s = 0;    // geometric ghost labels
  size_t frames = 0;
  size_t paths = 0;

  double total_s() const { return tracing_s + signal.total_s() + labelling_s; }
  RadarTiming& operator+=(const RadarTiming& o) {
    tracing_s += o.tracing_s;
    signal += o.signal;
    labelling_s += o.labelling_s;
    frames += o.frames;
    paths += o.paths;
    return *this;
  }
};

class RadarSimulator {
 public:
  // Everything passed in must outlive the simulator. Throws InputError on invalid options.
  // `threads`: how many compute its construction tables (the same tables for any count).
  RadarSimulator(const EmbreeScene& scene, const ConstructionLibrary& library,
                 const RadarConfig& config, const RadarSimulatorOptions& options, int threads = 1);

  // The detections of one frame of a radar at `world_T_sensor` moving at `velocity_world`;
  // thermal noise from `seed`. Thread-safe; `timing` (may be null) is not shared across threads.
  // `time_s`: the time at which the smoke field (if any) is sampled.
  RadarDetections Simulate(const Eigen::Isometry3d& world_T_sensor,
                           const Eigen::Vector3d& velocity_world, uint64_t seed,
                           RadarTiming* timing = nullptr, double time_s = 0) const;

  // Smoke the radar sees through (null: clear air, the default); must outlive the simulator.
  // Throws InputError on invalid `options`.
  void SetSmoke(const SmokeField* smoke, const RadarSmokeOptions& options = {});
  // Scales each path's gain by its smoke transmission (see the top of this file).
  void AttenuateInSmoke(const Eigen::Isometry3d& world_T_sensor, double time_s,
                        std::vector<RadarPath>* paths) const;

  // Drops the paths below min_path_snr_db.
  void DropWeakPaths(std::vector<RadarPath>* paths) const;

  const RadarPathTracer& tracer() const { return tracer_; }
  const RadarSignalChain& chain() const { return chain_; }
  // The layered constructions' range spectra, or null when options.layered_spectra is off.
  const LayeredRangeSpectra* layered_spectra() const { return layered_.get(); }

 private:
  RadarSimulatorOptions options_;
  RadarSignalChain chain_;
  RadarPathTracer tracer_;
  GeometricGhostLabel geometric_;
  std::unique_ptr<LayeredRangeSpectra> layered_;  // null when options_.layered_spectra is off
  const SmokeField* smoke_ = nullptr;
  double radar_per_optical_ = 0;  // alpha_radar / alpha_optical
};

}  // namespace millimap
