// millimap-models: the millimap subcommands that need libtorch. Users run them as `millimap
// <command>`, which starts this program on the same arguments; it can also be run directly.

#include "tools/cli/command_line.h"
#include "tools/model_commands/model_commands.h"

int main(int argc, char** argv) {
  using namespace millimap::tools;
  return RunCommandLine(argc, argv, [](CLI::App& app, CommandContext& context) {
    AddSelfcheckCommand(app, context);
    AddTrainCommand(app, context);
    AddTrainFeaturesCommand(app, context);
    AddReconstructCommand(app, context);
    AddBenchReconstructCommand(app, context);
    AddBenchTrainCommand(app, context);
    AddExperimentReconstructionCommand(app, context);
    AddClassifyTrainCommand(app, context);
    AddClassifyEvalCommand(app, context);
    AddClassifyMapCommand(app, context);
    AddBenchClassifyCommand(app, context);
    AddExperimentSemanticCommand(app, context);
    AddUpsampleCommand(app, context);
    AddBenchUpsampleCommand(app, context);
  });
}
