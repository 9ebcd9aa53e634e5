// `millimap simulate --scene S [--radar R] [--lidar L] [--smoke K] [--mode robot|handheld|survey]
//   [--trajectory T] [--duration SECONDS] [--threads N] [--randomise RANGES] --seed N --out RUN
//   [--resume | --force]`:
// a run through a scene, radar and lidar along the route, in smoke, written as a Recording
// (sim/simulation). --randomise draws the rig and the surfaces from the seed
// (sim/simulation/rig_randomisation.h) and writes what it drew to RUN/rig.yaml.
// RUN/simulate.json is the run's provenance (code version, a hash of its flags and of every
// config file's content, the seed): --resume continues an interrupted run only when it is the
// same, so that the resumed run is byte for byte the uninterrupted one.
// Survey mode stops at walls, doors, glass and lift doors and records labelled range profiles
// (and poses) only (sim/simulation/survey_simulation.h).
// With --verbose, a robot or hand-held run also logs where its time went (SimulationTiming):
// scene and Embree, setup, the parallel frames, the serial writing, and each stage's CPU s.

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/json.h"
#include "sim/core/log.h"
#include "sim/core/number_text.h"
#include "sim/core/progress.h"
#include "sim/recording/record_codec.h"
#include "sim/recording/recording_reader.h"
#include "sim/scene/embree/embree_scene.h"
#include "sim/scene/io/scene_loader.h"
#include "sim/simulation/rig_randomisation.h"
#include "sim/simulation/simulation.h"
#include "tools/cli/number_checks.h"
#include "tools/commands/commands.h"
#include "tools/commands/provenance.h"
#include "tools/commands/scene_inputs.h"
#include "tools/commands/shared_flags.h"
#include "tools/config/config_paths.h"
#include "tools/config/randomisation_config.h"
#include "tools/config/simulation_config.h"

namespace millimap::tools {
namespace {

struct SimulateFlags {
  std::string scene, out, constructions, randomise;
  config::SimulationConfigFiles files;  // --radar, --lidar, --trajectory, --smoke, --mode
  double duration_s = 0;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  uint64_t seed = 0;
  bool no_radar = false, no_lidar = false, force = false, resume = false;
};

constexpr const char* kProvenanceFile = "simulate.json";  // beside recording.yaml

// What makes the run's bytes: the code, every flag but --threads (the bytes do not depend on
// it), every config file's content, and the seed.
Json SimulateProvenance(const SimulateFlags& f, const std::string& constructions) {
  Provenance provenance;
  provenance.settings = "simulate scene=" + f.scene + " duration=" + FormatNumber(f.duration_s) +
                        " mode=" + f.files.mode + " smoke=" + f.files.smoke +
                        " radar=" + (f.no_radar ? "no" : "yes") +
                        " lidar=" + (f.no_lidar ? "no" : "yes") + " randomise=" + f.randomise +
                        "\n" + ConfigFileText(f.scene) + ConfigFileText(f.files.radar) +
                        ConfigFileText(f.files.lidar) + ConfigFileText(f.files.trajectory) +
                        ConfigFileText(f.files.smoke) + ConfigFileText(constructions) +
                        (f.randomise.empty() ? "" : ConfigFileText(f.randomise));
  provenance.seeds = {f.seed};
  return provenance.ToJson();
}

// --resume: whether there is an interrupted run to continue (false: none was begun, so the run
// starts afresh). InputError when the folder holds another run, or one that is complete.
bool ResumesARun(const SimulateFlags& flags, const Json& provenance) {
  namespace fs = std::filesystem;
  if (!fs::exists(flags.out) || fs::is_empty(flags.out)) return false;
  const std::string path = flags.out + "/" + kProvenanceFile;
  RequireInput(fs::exists(path), flags.out,
               std::string("holds no ") + kProvenanceFile +
                   ": not a run simulate began, so it cannot be resumed (--force replaces it)");
  const Json begun = Json::parse(ReadWholeFile(path), nullptr, /*allow_exceptions=*/false);
  if (begun != provenance) {
    const bool same_code = begun.is_object() && begun.value("git_hash", "") ==
                                                    provenance.value("git_hash", "");
    ThrowInputError(path, same_code
                              ? "the run was begun with other flags, configs or seed; resume it "
                                "with the same ones (--force replaces it)"
                              : "the run was begun by another build of millimap (" +
                                    (begun.is_object() ? begun.value("git_hash", "?") : "?") +
                                    "), whose frames this one may not reproduce bit for bit: "
                                    "run it again (--force)");
  }
  if (!fs::exists(flags.out + "/" + kRecordingHeaderFile)) return false;  // killed at its start
  const RecordingReader run = RecordingReader::Open(flags.out);
  RequireInput(!run.header().complete, flags.out + "/" + kRecordingHeaderFile,
               "complete: nothing to resume");
  MM_LOG_INFO("{}: resuming an interrupted run after {}", flags.out, run.ExtentText());
  return true;
}

void RunSimulate(const SimulateFlags& flags) {
  namespace fs = std::filesystem;
  if (flags.resume && flags.force) {
    throw InputError("--resume and --force: give one (continue the run, or replace it)");
  }
  if (fs::exists(flags.out) && !fs::is_empty(flags.out) && !flags.force && !flags.resume) {
    throw InputError(flags.out +
                     ": output folder exists and is not empty (use --force to replace it, or "
                     "--resume to continue an interrupted run)");
  }
  config::SimulationConfigFiles files = flags.files;
  files.with_radar = !flags.no_radar;
  files.with_lidar = !flags.no_lidar;
  SimulationOptions options = config::LoadSimulationOptions(files);
  options.scene_path = flags.scene;
  options.duration_s = flags.duration_s;
  options.threads = flags.threads;
  options.seed = flags.seed;

  ConstructionLibrary library = SceneConstructionLibrary(flags.constructions);
  const Json provenance = SimulateProvenance(
      flags, flags.constructions.empty() ? config::BundledConfig("constructions.yaml")
                                         : flags.constructions);
  if (flags.resume && ResumesARun(flags, provenance)) options.start = RecordingStart::kResume;
  std::string rig;
  if (!flags.randomise.empty()) {
    const RigDraw draw =
        DrawRig(config::LoadRigRandomisation(flags.randomise), options, flags.seed);
    ApplyRig(draw, &options, &library);
    rig = draw.ToYaml();
  }
  const auto scene_start = std::chrono::steady_clock::now();
  const TriangleMesh mesh = LoadSceneMesh(flags.scene, library);
  const auto scene = EmbreeScene::Create(mesh);
  const double scene_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - scene_start).count();
  if (flags.force) fs::remove_all(flags.out);
  CreateDirectories(flags.out);
  RemoveStaleTemporaries(flags.out);  // of a killed run
  WriteFileAtomic(flags.out + "/" + kProvenanceFile, provenance.dump(2) + "\n");
  if (!rig.empty()) WriteFileAtomic(flags.out + "/" + kRigFile, rig);
  Progress progress("simulate " + flags.out, 0);
  const SimulationSummary summary =
      RunSimulation(mesh, *scene, library, options, flags.out, &progress);
  progress.Finish();
  MM_LOG_INFO("{}: {}", flags.out, summary.ToString());
  if (summary.timing.frames_s > 0) {
    MM_LOG_DEBUG("{}: scene and Embree {} s; {}", flags.out, scene_s, summary.timing.ToString());
  }
}

}  // namespace

void AddSimulateCommand(CLI::App& app, CommandContext& /*context*/) {
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Simulate a run (radar, lidar, trajectory, smoke) through a scene into a Recording");
  auto flags = std::make_shared<SimulateFlags>();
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
  cmd->callback([flags] { RunSimulate(*flags); });
}

}  // namespace millimap::tools
