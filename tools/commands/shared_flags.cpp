#include "tools/commands/shared_flags.h"

namespace millimap::tools {

void AddRadarConfigFlag(CLI::App* command, std::string* path) {
  command->add_option("--radar", *path, "Radar config YAML")->capture_default_str();
}

void AddLidarConfigFlag(CLI::App* command, std::string* path) {
  command->add_option("--lidar", *path, "Lidar config YAML")->capture_default_str();
}

void AddRunConfigFlags(CLI::App* command, config::SimulationConfigFiles* files) {
  AddRadarConfigFlag(command, &files->radar);
  AddLidarConfigFlag(command, &files->lidar);
  command->add_option("--trajectory", files->trajectory, "Trajectory config YAML")
      ->capture_default_str();
}

void AddEvaluationGateFlags(CLI::App* command, pipeline::EvaluationGates* gates) {
  command
      ->add_option("--min-iou", gates->min_iou,
                   "Fail (exit 1) below this occupied-class IoU over the scored region")
      ->check(Between(0, 1));
  command
      ->add_option("--min-fscore", gates->min_fscore,
                   "Fail (exit 1) below this F-score at the first --tau (default 0.1 m)")
      ->check(Between(0, 1));
  command->add_option("--max-chamfer", gates->max_chamfer, "Fail (exit 1) above this Chamfer, m")
      ->check(AtLeast(0));
}

}  // namespace millimap::tools
