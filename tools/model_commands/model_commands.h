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
void AddBenchTrainCommand(CLI::App& app, CommandContext& context);
void AddExperimentReconstructionCommand(CLI::App& app, CommandContext& context);
void AddClassifyTrainCommand(CLI::App& app, CommandContext& context);
void AddClassifyEvalCommand(CLI::App& app, CommandContext& context);
void AddClassifyMapCommand(CLI::App& app, CommandContext& context);
void AddBenchClassifyCommand(CLI::App& app, CommandContext& context);
void AddExperimentSemanticCommand(CLI::App& app, CommandContext& context);
void AddUpsampleCommand(CLI::App& app, CommandContext& context);
void AddBenchUpsampleCommand(CLI::App& app, CommandContext& context);

// The shipped models' directories in the data folder, the defaults of --model:
// models/pretrained/reconstruction (reconstruct, bench reconstruct) and
// models/pretrained/surface_cnn (classify eval and map, bench classify),
// models/pretrained/upsampler (upsample).
std::string DefaultModelDir();
std::string DefaultSurfaceModelDir();
std::string DefaultUpsamplerDir();

}  // namespace millimap::tools
