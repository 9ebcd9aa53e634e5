#include "sim/radar/radar_simulator.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "sim/core/error.h"
#include "sim/core/thread_cpu_time.h"

namespace millimap {
namespace {

const RadarSimulatorOptions& Validated(const RadarSimulatorOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) ThrowInputError("radar simulator", error);
  return options;
}

// The tracer's options with min_return_gain2 from min_path_snr_db: |gain|^2 = SNR / (the most
// SNR a path of unit |gain|^2 can have, at boresight and unfiltered).
PathTracerOptions TracerOptions(const RadarSimulatorOptions& options,
                                const RadarSignalChain& chain) {
  PathTracerOptions tracer = options.tracer;
  tracer.min_return_gain2 =
      std::pow(10.0, options.min_path_snr_db / 10) / chain.MaxCellSnrPerUnitGain();
  // The IF pass band's edge as a path length, L = f c / S, a little long for Doppler shifts
  // (under 1 kHz against 4.4 MHz at walking speed).
  const RadarConfig& config = chain.config();
  const IfFilterChain filter(config);
  tracer.passband_length_m =
      1.001 * filter.passband_edge_hz() * kSpeedOfLight / config.SlopeHzPerS();
  tracer.stopband_gain2 = filter.stopband_gain() * filter.stopband_gain();
  // The SNR floor: DropWeakPaths applies it after the trace, and the tracer to its diffuse
  // returns as it forms them (a copy of the chain, so the test does not depend on where the
  // simulator lives).
  const double min_snr = std::pow(10.0, options.min_path_snr_db / 10);
  auto snr = std::make_shared<const RadarSignalChain>(chain);
  tracer.keep_return = [snr, min_snr](const RadarPath& p) { return snr->CellSnr(p) >= min_snr; };
  return tracer;
}

}  // namespace

const FieldTable<RadarSimulatorOptions>& RadarSimulatorFields() {
  using O = RadarSimulatorOptions;
  static const FieldTable<RadarSimulatorOptions> table = Join<O>({
      Inline("", &O::tracer, PathTracerFields()),
      Inline("", &O::ghost, GeometricGhostFields()),
      {Field("min_path_snr_db", &O::min_path_snr_db, Finite(),
             "dB: returns weaker than this in a range-Doppler cell (at boresight) are dropped"),
       Field("layered_spectra", &O::layered_spectra, AnyValue(),
             "paths off layered walls take their reflection across the chirp band (internal "
             "echoes), not only at the carrier")},
  });
  return table;
}

bool RadarSimulatorOptions::IsValid(std::string* error) const {
  if (!tracer.IsValid(error)) return false;
  return CheckFields(RadarSimulatorFields(), *this, error);
}

RadarSimulator::RadarSimulator(const EmbreeScene& scene, const ConstructionLibrary& library,
                               const RadarConfig& config, const RadarSimulatorOptions& options,
                               int threads)
    : options_(Validated(options)),
      chain_(config),
      tracer_(scene, library, config.CenterFrequencyHz(), TracerOptions(options_, chain_)),
      geometric_(scene.mesh(), library, config.CenterFrequencyHz(), options_.ghost) {
  if (options_.layered_spectra) {
    layered_ = std::make_unique<LayeredRangeSpectra>(scene.mesh().construction_names, library,
                                                     chain_.config(), threads);
  }
}

RadarDetections RadarSimulator::Simulate(const Eigen::Isometry3d& world_T_sensor,
                                         const Eigen::Vector3d& velocity_world, uint64_t seed,
                                         RadarTiming* timing, double time_s) const {
  const double t0 = ThreadCpuSeconds();
  std::vector<RadarPath> paths = tracer_.Trace(world_T_sensor, velocity_world);
  AttenuateInSmoke(world_T_sensor, time_s, &paths);
  DropWeakPaths(&paths);
  const double t1 = ThreadCpuSeconds();
  RadarDetections detections = chain_.ProcessFrame(paths, seed, layered_.get(),
                                                   timing != nullptr ? &timing->signal : nullptr);
  detections.range_azimuth_image.time = time_s;
  const double t2 = ThreadCpuSeconds();
  const Eigen::Vector3d sensor = world_T_sensor.translation();
  for (RadarPoint& p : detections.points) {
    const Eigen::Vector3d world = world_T_sensor * Eigen::Vector3d(p.x, p.y, p.z);
    p.is_geometric_ghost = geometric_.IsGhost(sensor, world);
  }
  const double t3 = ThreadCpuSeconds();
  if (timing != nullptr) {
    timing->tracing_s += t1 - t0;
    timing->labelling_s += t3 - t2;
    timing->frames += 1;
    timing->paths += paths.size();
  }
  return detections;
}

void RadarSimulator::DropWeakPaths(std::vector<RadarPath>* paths) const {
  const auto& keep = tracer_.options().keep_return;  // the SNR floor (TracerOptions)
  paths->erase(
      std::remove_if(paths->begin(), paths->end(), [&](const RadarPath& p) { return !keep(p); }),
      paths->end());
}

void RadarSimulator::SetSmoke(const SmokeField* smoke, const RadarSmokeOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) ThrowInputError("radar smoke", error);
  smoke_ = smoke;
  radar_per_optical_ = RadarPerOpticalExtinction(tracer_.wavelength_m(), options);
}

void RadarSimulator::AttenuateInSmoke(const Eigen::Isometry3d& world_T_sensor, double time_s,
                                      std::vector<RadarPath>* paths) const {
  if (smoke_ == nullptr || smoke_->IsClear(time_s)) return;
  const Eigen::Vector3d sensor = world_T_sensor.translation();
  for (RadarPath& path : *paths) {
    const Eigen::Vector3d far =
        sensor + (0.5 * path.length_m) * (world_T_sensor.linear() * path.arrival);
    // Out and back along the arrival leg: tau_radar = 2 ratio tau_opt; amplitude exp(-tau / 2).
    const double tau_radar = 2 * radar_per_optical_ * smoke_->OpticalDepth(sensor, far, time_s);
    path.gain *= std::exp(-0.5 * tau_radar);
  }
}

}  // namespace millimap
