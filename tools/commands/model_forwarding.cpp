#include "tools/commands/model_forwarding.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "sim/core/error.h"
#include "tools/cli/command_line.h"

namespace millimap::tools {
namespace {

// `name` beside this program (resolved through /proc/self/exe, so symbolic links and
// relative invocations find the real build or install folder).
std::string ProgramBeside(const std::string& name) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot resolve /proc/self/exe: " + ec.message());
  return (self.parent_path() / name).string();
}

[[noreturn]] void ForwardTo(const std::string& name, int argc, char** argv) {
  const std::string program = ProgramBeside(name);
  std::vector<char*> args(argv, argv + argc);
  args.push_back(nullptr);
  execv(program.c_str(), args.data());
  // execv returns only on failure: the build or install is incomplete, not the user's input.
  throw std::runtime_error("cannot start " + program + " (" + std::strerror(errno) +
                           "); build it with `cmake --build build --target " + name + "`");
}

// Descriptions of the groups that only model commands add to (as millimap-models words them).
std::string GroupDescription(const std::string& group) {
  if (group == "classify") return "Surface classifier: train, evaluate, map";
  if (group == "experiment") return "Experiments of the paper, end to end";
  return "";
}

}  // namespace

const std::vector<ModelCommand>& ModelCommands() {
  static const std::vector<ModelCommand> commands = {
      {{"selfcheck"}, "Check that this build's libraries (libtorch included) work here"},
      {{"train"},
       "Train the reconstruction cGAN (radar + trajectory -> map), or on RadarHD-layout pairs "
       "the upsampler, on a training set"},
      {{"train-features"}, "Train the perceptual loss's feature network on a training set's maps"},
      {{"reconstruct"}, "Reconstruct a run's dense map from its radar with a trained model"},
      {{"bench", "reconstruct"}, "Inference ms per patch (1 and 2 cores)"},
      {{"bench", "train"}, "Training ms a step by stage, steps a second (1, 2 cores)"},
      {{"experiment", "reconstruction"}, "The paper's reconstruction tables in our setting"},
      {{"classify", "train"},
       "Train a surface classifier on survey runs (grouped cross-validation by stop)"},
      {{"classify", "eval"},
       "Evaluate a surface classifier on survey runs (per-class F1, confusion, unknowns)"},
      {{"classify", "map"},
       "Classify a survey run's surfaces and draw them on a map, with a CSV beside it"},
      {{"bench", "classify"}, "Time the surface classifier on one core: microseconds per SOI"},
      {{"experiment", "semantic"},
       "Surface classification table: every classifier cross-floor and cross-building"},
      {{"upsample"}, "RadarHD radar images (R_<traj>_<i>.png) to lidar-like images with a model"},
      {{"bench", "upsample"}, "Upsampler inference ms per frame on one core"},
      {{"import", "bag"}, "A ROS 1 bag (rosbag_storage: none, bz2, lz4 chunks)", "millimap-import"},
      {{"import", "mcap"}, "A ROS 2 bag in MCAP storage (file or bag folder)", "millimap-import"},
      {{"import", "db3"}, "A ROS 2 bag in SQLite storage (file or bag folder)", "millimap-import"},
      {{"import", "ti-uart"},
       "A TI mmWave demo UART capture (points, side info, range profiles)",
       "millimap-import"},
  };
  return commands;
}

void AddModelCommandForwarding(CLI::App& app, int argc, char** argv) {
  for (const ModelCommand& command : ModelCommands()) {
    CLI::App* parent = &app;
    for (size_t i = 0; i + 1 < command.path.size(); ++i) {
      parent = CommandGroup(*parent, command.path[i], GroupDescription(command.path[i]));
    }
    CLI::App* placeholder = parent->add_subcommand(command.path.back(), command.description);
    // Everything after the name, --help included, is millimap-models' to parse.
    placeholder->prefix_command();
    placeholder->set_help_flag();
    placeholder->fallthrough(false);  // nested under a group, flags must not climb to it
    const std::string program = command.program;
    placeholder->callback([program, argc, argv] { ForwardTo(program, argc, argv); });
  }
}

}  // namespace millimap::tools
