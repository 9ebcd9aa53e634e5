#pragma once
// The subcommands of `millimap`. Each file in tools/commands adds one subcommand to the app; its
// file holds its flags, one library call (the pipeline is in tools/pipeline, tools/experiments,
// tools/training) and its printed output. Callbacks report failure by throwing
// millimap::InputError (bad input: exit 2) or IoError (exit 74), or by setting
// CommandContext::exit_code (1: a check or threshold failed).
// The commands that need libtorch live in the program millimap-models (tools/model_commands);
// `millimap` forwards them there (model_forwarding.h), so that its own start-up loads no torch.

#include <CLI/CLI.hpp>

#include "tools/cli/command_line.h"

namespace millimap::tools {

// One line per subcommand file; main.cpp calls each.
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
void AddRadarFitOccupancyCommand(CLI::App& app, CommandContext& context);
void AddRadarCompareCommand(CLI::App& app, CommandContext& context);
// import bag|mcap|db3|ti-uart: in millimap-import (tools/import_commands/import_commands.h).
void AddLocalizeCommand(CLI::App& app, CommandContext& context);
void AddStressCommand(CLI::App& app, CommandContext& context);
void AddSuiteExportCommand(CLI::App& app, CommandContext& context);
void AddSuiteScoreCommand(CLI::App& app, CommandContext& context);
void AddReportCommand(CLI::App& app, CommandContext& context);

}  // namespace millimap::tools
