#pragma once
// One simulated run written as a Recording (`millimap simulate`; sim/simulation): radar and
// lidar along the route through a scene, in smoke. With a randomisation file, the rig and the
// surfaces are drawn from the seed (sim/simulation/rig_randomisation.h) and what was drawn is
// written to OUT/rig.yaml. OUT/simulate.json is the run's provenance (code version, a hash of
// its settings and of every config file's content, the seed): a resumed run continues an
// interrupted one only when it is the same, so that it is byte for byte the uninterrupted one.

#include <cstdint>
#include <string>

#include "sim/simulation/simulation.h"
#include "tools/config/simulation_config.h"

namespace millimap::pipeline {

struct SimulationJobOptions {
  std::string scene;                    // floor-plan, mesh-scene or ROS-map YAML
  std::string out;                      // Recording folder
  std::string constructions;            // construction library YAML; empty: the bundled one
  std::string randomise;                // rig and surface ranges YAML; empty: none drawn
  config::SimulationConfigFiles files;  // radar, lidar, trajectory, smoke, mode
  double duration_s = 0;                // 0: the whole route
  int threads = 1;                      // the bytes do not depend on it
  uint64_t seed = 0;
  bool no_radar = false, no_lidar = false;
  bool force = false;   // replace a non-empty `out`
  bool resume = false;  // continue the interrupted run in `out` (start it when `out` is empty)
};

// Runs the simulation into `out`. InputError, before anything is written, for a non-empty `out`
// without force or resume, both given, or a resume of another or a complete run.
SimulationSummary RunSimulationJob(const SimulationJobOptions& options);

}  // namespace millimap::pipeline
