#pragma once
// The subcommands of millimap-models, the program that `millimap` forwards its libtorch
// commands to (tools/commands/model_forwarding.h lists them; keep the two in step).

#include <CLI/CLI.hpp>

#include "tools/cli/command_line.h"

namespace millimap::tools {

void AddSelfcheckCommand(CLI::App& app, CommandContext& context);
void AddClassifyTrainCommand(CLI::App& app, CommandContext& context);
void AddClassifyEvalCommand(CLI::App& app, CommandContext& context);
void AddClassifyMapCommand(CLI::App& app, CommandContext& context);
void AddBenchClassifyCommand(CLI::App& app, CommandContext& context);
void AddExperimentSemanticCommand(CLI::App& app, CommandContext& context);

}  // namespace millimap::tools
