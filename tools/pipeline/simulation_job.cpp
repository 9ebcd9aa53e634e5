#include "tools/pipeline/simulation_job.h"

#include <chrono>
#include <filesystem>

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
#include "tools/config/config_paths.h"
#include "tools/config/construction_config.h"
#include "tools/config/randomisation_config.h"
#include "tools/pipeline/provenance.h"

namespace millimap::pipeline {
namespace {

constexpr const char* kProvenanceFile = "simulate.json";  // beside recording.yaml

// What makes the run's bytes: the code, every flag but --threads (the bytes do not depend on
// it), every config file's content, and the seed.
Json SimulateProvenance(const SimulationJobOptions& f, const std::string& constructions) {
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
bool ResumesARun(const SimulationJobOptions& flags, const Json& provenance) {
  namespace fs = std::filesystem;
  if (!fs::exists(flags.out) || fs::is_empty(flags.out)) return false;
  const std::string path = flags.out + "/" + kProvenanceFile;
  RequireInput(fs::exists(path), flags.out,
               std::string("holds no ") + kProvenanceFile +
                   ": not a run simulate began, so it cannot be resumed (--force replaces it)");
  const Json begun = Json::parse(ReadWholeFile(path), nullptr, /*allow_exceptions=*/false);
  if (begun != provenance) {
    const bool same_code =
        begun.is_object() && begun.value("git_hash", "") == provenance.value("git_hash", "");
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

}  // namespace

SimulationSummary RunSimulationJob(const SimulationJobOptions& flags) {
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

  ConstructionLibrary library =
      config::LoadSceneConstructionLibrary(flags.scene, flags.constructions);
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
  return summary;
}

}  // namespace millimap::pipeline
