#pragma once
// The flags several commands share, each spelled once here:
//   --radar, --lidar, --trajectory  the config files of a simulated run (simulate, stress)
//   --threads N                     how many work at once, N >= 1 (every command that has it)

#include <CLI/CLI.hpp>
#include <string>

#include "tools/cli/number_checks.h"
#include "tools/config/simulation_config.h"

namespace millimap::tools {

// --radar, --lidar and --trajectory into `files` (defaults: the bundled configs, shown in --help).
void AddRunConfigFlags(CLI::App* command, config::SimulationConfigFiles* files);

// --threads into `threads` (its default shown in --help); `what` says what runs at once and
// whether the output depends on the count.
template <typename T>
void AddThreadsFlag(CLI::App* command, T* threads, const std::string& what) {
  command->add_option("--threads", *threads, what)->check(Above(0))->capture_default_str();
}

}  // namespace millimap::tools
