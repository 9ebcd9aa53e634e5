#include "tools/commands/shared_flags.h"

namespace millimap::tools {

void AddRunConfigFlags(CLI::App* command, config::SimulationConfigFiles* files) {
  command->add_option("--radar", files->radar, "Radar config YAML")->capture_default_str();
  command->add_option("--lidar", files->lidar, "Lidar config YAML")->capture_default_str();
  command->add_option("--trajectory", files->trajectory, "Trajectory config YAML")
      ->capture_default_str();
}

}  // namespace millimap::tools
