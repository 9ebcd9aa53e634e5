#pragma once
// The flags several commands share, each spelled once here:
//   --radar, --lidar, --trajectory  the config files of a simulated run (simulate, stress)
//   --threads N                     how many work at once (tools/cli/threads_flag.h)
//   --min-iou, --min-fscore, --max-chamfer  the evaluation gates (evaluate, stress, suite score)

#include <CLI/CLI.hpp>
#include <string>

#include "tools/cli/threads_flag.h"
#include "tools/config/simulation_config.h"
#include "tools/pipeline/evaluation_gates.h"

namespace millimap::tools {

// --radar or --lidar alone into `path` (the command that simulates one sensor); default shown.
void AddRadarConfigFlag(CLI::App* command, std::string* path);
void AddLidarConfigFlag(CLI::App* command, std::string* path);

// --radar, --lidar and --trajectory into `files` (defaults: the bundled configs, shown in --help).
void AddRunConfigFlags(CLI::App* command, config::SimulationConfigFiles* files);

// --min-iou, --min-fscore and --max-chamfer into `gates`.
void AddEvaluationGateFlags(CLI::App* command, pipeline::EvaluationGates* gates);

}  // namespace millimap::tools
