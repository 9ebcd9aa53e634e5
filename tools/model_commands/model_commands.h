#pragma once
// The subcommands of millimap-models, the program that `millimap` forwards its libtorch
// commands to (tools/commands/model_forwarding.h lists them; keep the two in step).

#include <CLI/CLI.hpp>
#include <string>

#include "tools/cli/command_line.h"

namespace millimap::tools {

void AddSelfcheckCommand(CLI::App& app, CommandContext& context);
void AddTrainCommand(CLI::App& app, CommandContext& context);
void AddTrainFeaturesCommand(CLI::App& app, CommandContext& context);
void AddReconstructCommand(CLI::App& app, CommandContext& context);
void AddBenchReconstructCommand(CLI::App& app, CommandContext& context);
void AddExperimentReconstructionCommand(CLI::App& app, CommandContext& context);
void AddClassifyTrainCommand(CLI::App& app, CommandContext& context);
void AddClassifyEvalCommand(CLI::App& app, CommandContext& context);
void AddClassifyMapCommand(CLI::App& app, CommandContext& context);
void AddBenchClassifyCommand(CLI::App& app, CommandContext& context);
void AddExperimentSemanticCommand(CLI::App& app, CommandContext& context);

// The shipped reconstruction model's directory (models/pretrained/reconstruction in the data
// folder), the default of --model.
std::string DefaultModelDir();

}  // namespace millimap::tools
