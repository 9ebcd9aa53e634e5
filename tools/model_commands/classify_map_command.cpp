// `millimap classify map --model MODEL_DIR --run SURVEY_RUN --map MAP.yaml --out semantic.png
// [--poses truth|odom] [--scale 4]`: the semantic layer of a map (models/semantic/
// semantic_layer.h): every stop of a survey run (simulated or real: an SOI needs a stop facing
// the surface) classified and drawn where it lies on the map (a ROS map: reconstructed, lidar
// or truth), with a legend; semantic.csv beside the picture lists each surface's position,
// class and confidence.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "mapping/recording_mapper.h"
#include "models/semantic/semantic_layer.h"
#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/core/log.h"
#include "sim/core/ros_map_io.h"
#include "sim/recording/recording_reader.h"
#include "tools/cli/number_checks.h"
#include "tools/model_commands/model_commands.h"

namespace millimap::tools {

void AddClassifyMapCommand(CLI::App& app, CommandContext& context) {
  CLI::App* classify = CommandGroup(app, "classify", "Surface classifier: train, evaluate, map");
  CLI::App* cmd = classify->add_subcommand(
      "map", "Classify a survey run's surfaces and draw them on a map, with a CSV beside it");
  struct Flags {
    std::string model = DefaultSurfaceModelDir(), run, map, out, poses = "truth";
    int scale = 4;
    bool allow_incomplete = false;
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("--model", flags->model,
                  "Model folder (classify train; default: the shipped CNN)");
  cmd->add_option("--run", flags->run, "Survey Recording")->required();
  cmd->add_option("--map", flags->map, "ROS map YAML to draw on")->required();
  cmd->add_option("--out", flags->out, "Picture to write (PNG); the CSV goes beside it")
      ->required();
  cmd->add_option("--poses", flags->poses, "Poses that place the stops: truth or odom")
      ->check(CLI::IsMember({"truth", "odom"}))
      ->capture_default_str();
  cmd->add_option("--scale", flags->scale, "Picture pixels per map cell")
      ->check(Between(1, 16))
      ->capture_default_str();
  AddAllowIncompleteFlag(cmd, &flags->allow_incomplete);
  cmd->callback([flags, &context] {
    const models::SurfaceModel model = models::SurfaceModel::Load(flags->model);
    const IncompleteRuns incomplete = AllowIncomplete(flags->allow_incomplete);
    const SoiDataset data = LoadSoiDataset({flags->run}, model.info().soi, incomplete);
    model.CheckCompatible(data, flags->run);
    const RosMap map = LoadRosMap(flags->map);
    const RecordingReader reader = RecordingReader::Open(flags->run, incomplete);
    const auto& poses = flags->poses == "truth" ? reader.truth_poses() : reader.odom_poses();
    RequireInput(!poses.empty(), flags->run, "no " + flags->poses + " poses to place the stops");
    std::vector<models::SemanticSurface> surfaces = models::ClassifyStops(model, data);
    models::PlaceSurfaces(poses, reader.header().profiles.extrinsic, &surfaces);
    WriteImage(flags->out, models::DrawSemanticLayer(map, surfaces, flags->scale));
    const std::string csv = std::filesystem::path(flags->out).replace_extension(".csv").string();
    WriteFileAtomic(csv, models::SemanticSurfacesCsv(surfaces));
    size_t placed = 0, unknown = 0;
    for (const auto& s : surfaces) {
      placed += s.placed ? 1 : 0;
      unknown += s.label < 0 ? 1 : 0;
    }
    std::printf("%s: %zu surfaces (%zu placed, %zu unknown), listed in %s\n", flags->out.c_str(),
                surfaces.size(), placed, unknown, csv.c_str());
    context.exit_code = 0;
  });
}

}  // namespace millimap::tools
