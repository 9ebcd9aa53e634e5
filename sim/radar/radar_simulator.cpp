#include "sim/radar/radar_simulator.h"

#include <ctime>

#include "sim/core/error.h"

namespace millimap {
namespace {

double ThreadSeconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

bool RadarSimulatorOptions::IsValid(std::string* error) const {
  if (!tracer.IsValid(error)) return false;
  if (!(ghost_distance_m > 0)) {
    if (error != nullptr) *error = "ghost_distance_m: expected > 0";
    return false;
  }
  return true;
}

RadarSimulator::RadarSimulator(const EmbreeScene& scene, const ConstructionLibrary& library,
                               const RadarConfig& config, const RadarSimulatorOptions& options)
    : options_(options),
      tracer_(scene, library, config.CenterFrequencyHz(), options.tracer),
      chain_(config),
      surfaces_(scene.mesh()) {
  std::string error;
  if (!options_.IsValid(&error)) ThrowInputError("radar simulator", error);
}

RadarDetections RadarSimulator::Simulate(const Eigen::Isometry3d& world_T_sensor,
                                         const Eigen::Vector3d& velocity_world, uint64_t seed,
                                         RadarTiming* timing) const {
  const double t0 = ThreadSeconds();
  const std::vector<RadarPath> paths = tracer_.Trace(world_T_sensor, velocity_world);
  const double t1 = ThreadSeconds();
  RadarDetections detections = chain_.ProcessFrame(paths, seed);
  const double t2 = ThreadSeconds();
  const float radius = static_cast<float>(options_.ghost_distance_m);
  for (RadarPoint& p : detections.points) {
    const Eigen::Vector3d world = world_T_sensor * Eigen::Vector3d(p.x, p.y, p.z);
    p.is_ghost = surfaces_.Distance(world.cast<float>(), radius) >= radius;
  }
  const double t3 = ThreadSeconds();
  if (timing != nullptr) {
    timing->tracing_s += t1 - t0;
    timing->signal_s += t2 - t1;
    timing->labelling_s += t3 - t2;
    timing->frames += 1;
    timing->paths += paths.size();
  }
  return detections;
}

}  // namespace millimap
