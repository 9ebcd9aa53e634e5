// millimap: simulation and synthetic-data testbed for mmWave-radar indoor mapping.
// Exit status: 0 success, 1 a check or threshold failed, 2 bad input, 70 an internal error,
// 74 an I/O failure (sim/core/error.h). Commands that need libtorch run in millimap-models.

#include "tools/cli/command_line.h"
#include "tools/commands/commands.h"
#include "tools/commands/model_forwarding.h"

int main(int argc, char** argv) {
  using namespace millimap::tools;
  return RunCommandLine(argc, argv, [argc, argv](CLI::App& app, CommandContext& context) {
    AddSimulateCommand(app, context);
    AddMapCommand(app, context);
    AddDatasetCommand(app, context);
    AddEvaluateCommand(app, context);
    AddLocalizeCommand(app, context);
    AddStressCommand(app, context);
    AddSuiteExportCommand(app, context);
    AddSuiteScoreCommand(app, context);
    AddReportCommand(app, context);
    AddSceneGenerateCommand(app, context);
    AddSceneImportCommand(app, context);
    AddSceneRasterCommand(app, context);
    AddSceneShowCommand(app, context);
    AddRadarFrameCommand(app, context);
    AddRadarStatsCommand(app, context);
    AddRadarFitOccupancyCommand(app, context);
    AddRadarImportCfgCommand(app, context);
    AddRadarCompareCommand(app, context);
    AddBenchRadarCommand(app, context);
    AddBenchLidarCommand(app, context);
    AddBenchMappingCommand(app, context);
    AddBenchDatasetCommand(app, context);
    CommandGroup(app, "import", "Import real recordings (ROS 1 and 2 bags, TI UART captures)");
    AddModelCommandForwarding(app, argc, argv);
  });
}
