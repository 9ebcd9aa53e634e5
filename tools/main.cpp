// millimap: simulation and synthetic-data testbed for mmWave-radar indoor mapping.
// Exit status: 0 success, 1 a check or threshold failed or an internal error, 2 bad input.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>

#include "millimap_version.h"
#include "sim/core/error.h"
#include "sim/core/log.h"
#include "tools/commands/commands.h"

int main(int argc, char** argv) {
  using namespace millimap;
  CLI::App app{"millimap: simulation and synthetic-data testbed for mmWave-radar indoor mapping",
               "millimap"};
  app.set_version_flag("--version", std::string("millimap ") + MILLIMAP_VERSION + " (git " +
                                        MILLIMAP_GIT_HASH + ")");
  bool quiet = false;
  bool verbose = false;
  app.add_flag("-q,--quiet", quiet, "Print warnings and errors only; no progress reports");
  app.add_flag("-v,--verbose", verbose, "Print debug messages");
  app.require_subcommand(1);
  app.parse_complete_callback([&] {
    ConfigureLogging(quiet ? Verbosity::kQuiet : verbose ? Verbosity::kVerbose : Verbosity::kNormal);
  });

  tools::CommandContext context;
  tools::AddSelfcheckCommand(app, context);
  tools::AddSimulateCommand(app, context);
  tools::AddBenchMappingCommand(app, context);
  tools::AddBenchDatasetCommand(app, context);
  tools::AddEvaluateCommand(app, context);
  tools::AddSceneImportCommand(app, context);
  tools::AddSceneRasterCommand(app, context);
  tools::AddSceneShowCommand(app, context);
  tools::AddSceneGenerateCommand(app, context);
  tools::AddBenchLidarCommand(app, context);
  tools::AddRadarImportCfgCommand(app, context);
  tools::AddMapCommand(app, context);
  tools::AddDatasetCommand(app, context);
  tools::AddRadarFrameCommand(app, context);
  tools::AddBenchRadarCommand(app, context);
  tools::AddRadarStatsCommand(app, context);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "millimap: error: %s (see millimap --help)\n", e.what());
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "millimap: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "millimap: internal error: %s\n", e.what());
    return 1;
  }
  return context.exit_code;
}
