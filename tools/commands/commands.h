#pragma once
// The subcommands of `millimap`. Each file in tools/commands adds one subcommand to the app; its
// callback is a thin shell over library calls. Callbacks report failure by throwing
// millimap::InputError (bad input: exit 2) or by setting CommandContext::exit_code.

#include <CLI/CLI.hpp>

#include <string>

namespace millimap::tools {

struct CommandContext {
  int exit_code = 0;  // what `millimap` returns when the callback finishes without throwing
};

// The subcommand `name` of `parent`, created with `description` on first use. Lets several
// files add to one group, e.g. `scene generate` and `scene import`, or `bench radar`.
CLI::App* CommandGroup(CLI::App& parent, const std::string& name, const std::string& description);

// One line per subcommand file; main.cpp calls each.
void AddSelfcheckCommand(CLI::App& app, CommandContext& context);
void AddSimulateCommand(CLI::App& app, CommandContext& context);
void AddBenchMappingCommand(CLI::App& app, CommandContext& context);
void AddBenchDatasetCommand(CLI::App& app, CommandContext& context);
void AddEvaluateCommand(CLI::App& app, CommandContext& context);
void AddSceneImportCommand(CLI::App& app, CommandContext& context);
void AddSceneRasterCommand(CLI::App& app, CommandContext& context);
void AddSceneShowCommand(CLI::App& app, CommandContext& context);
void AddSceneGenerateCommand(CLI::App& app, CommandContext& context);
void AddBenchLidarCommand(CLI::App& app, CommandContext& context);
void AddRadarImportCfgCommand(CLI::App& app, CommandContext& context);
void AddMapCommand(CLI::App& app, CommandContext& context);
void AddDatasetCommand(CLI::App& app, CommandContext& context);
void AddRadarFrameCommand(CLI::App& app, CommandContext& context);
void AddBenchRadarCommand(CLI::App& app, CommandContext& context);
void AddRadarStatsCommand(CLI::App& app, CommandContext& context);

}  // namespace millimap::tools
