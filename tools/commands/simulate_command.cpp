// `millimap simulate --scene S [--radar R] [--lidar L] [--smoke K] [--mode robot|handheld|survey]
//   [--trajectory T] [--duration SECONDS] [--threads N] [--randomise RANGES] --seed N --out RUN
//   [--resume | --force]`:
// a run through a scene, radar and lidar along the route, in smoke, written as a Recording
// (tools/pipeline/simulation_job.h: --randomise's draws in RUN/rig.yaml, the provenance in
// RUN/simulate.json that --resume checks).
// Survey mode stops at walls, doors, glass and lift doors and records labelled range profiles
// (and poses) only (sim/simulation/survey_simulation.h).
// With --verbose, a robot or hand-held run also logs where its time went (SimulationTiming):
// scene and Embree, setup, the parallel frames, the serial writing, and each stage's CPU s.

#include <algorithm>
#include <memory>
#include <string>
#include <thread>

#include "tools/cli/number_checks.h"
#include "tools/commands/commands.h"
#include "tools/commands/shared_flags.h"
#include "tools/pipeline/simulation_job.h"

namespace millimap::tools {

void AddSimulateCommand(CLI::App& app, CommandContext& /*context*/) {
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Simulate a run (radar, lidar, trajectory, smoke) through a scene into a Recording");
  auto flags = std::make_shared<pipeline::SimulationJobOptions>();
  flags->threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  cmd->add_option("--scene", flags->scene, "Scene: floor-plan, mesh-scene or ROS-map YAML")
      ->required();
  cmd->add_option("--out", flags->out, "Recording folder to write")->required();
  cmd->add_option("--seed", flags->seed, "Seed of every random draw of the run")->required();
  AddRunConfigFlags(cmd, &flags->files);
  cmd->add_option("--smoke", flags->files.smoke,
                  "Smoke config YAML, or a bare spec: clear, visibility=V (m, at 550 nm), soot=RHO "
                  "(g/m^3)")
      ->capture_default_str();
  cmd->add_option("--mode", flags->files.mode,
                  "robot (coverage route), handheld (walker + PDR) or survey (stops in front of "
                  "walls, doors, glass, lifts; records labelled radar range profiles and poses, "
                  "no point clouds; clear air only) (default: the trajectory config's)")
      ->check(CLI::IsMember({"robot", "handheld", "survey"}));
  cmd->add_option("--duration", flags->duration_s,
                  "Simulated seconds (0: the whole route; a robot route that covers all it can "
                  "reach sooner ends there and says so; survey: every stop, else the stops whose "
                  "dwell ends in time)")
      ->check(AtLeast(0))
      ->capture_default_str();
  AddThreadsFlag(cmd, &flags->threads, "Frames simulated at once (output is the same)");
  cmd->add_option("--constructions", flags->constructions,
                  "Construction library YAML (default: the bundled configs/constructions.yaml)");
  cmd->add_option(
      "--randomise", flags->randomise,
      "Domain randomisation: draw the rig (radar height and pitch, chain gain and "
      "phase errors, noise figure) and the surfaces' roughness and scattering lobe "
      "from --seed within this YAML's ranges (e.g. configs/randomisation/radarhd.yaml); "
      "the draws go to OUT/rig.yaml");
  cmd->add_flag("--no-radar", flags->no_radar, "Do not simulate the radar");
  cmd->add_flag("--no-lidar", flags->no_lidar,
                "Do not simulate the lidar (survey mode never does)");
  cmd->add_flag("--force", flags->force, "Replace a non-empty output folder");
  cmd->add_flag("--resume", flags->resume,
                "Continue the interrupted run in --out from its last whole frame, into the bytes "
                "an uninterrupted run writes (the same flags, configs, seed and build; --threads "
                "may differ); start it when --out is empty; exit 2 when it is complete");
  cmd->callback([flags] { pipeline::RunSimulationJob(*flags); });
}

}  // namespace millimap::tools
