// `millimap suite export --out DIR [--duration 30] [--only ID,...] [--threads N]`: the frozen
// suite of tools/pipeline/suite_export.h written into DIR.

#include <algorithm>
#include <memory>
#include <string>
#include <thread>

#include "tools/cli/command_line.h"
#include "tools/cli/number_checks.h"
#include "tools/commands/commands.h"
#include "tools/commands/shared_flags.h"
#include "tools/pipeline/suite_export.h"

namespace millimap::tools {

void AddSuiteExportCommand(CLI::App& app, CommandContext& /*context*/) {
  CLI::App* suite = CommandGroup(app, "suite", "A frozen evaluation suite: export, score");
  CLI::App* cmd = suite->add_subcommand(
      "export", "Write the suite: scenes, runs, true maps, observed regions, golden figures");
  auto f = std::make_shared<pipeline::SuiteExportOptions>();
  f->threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  cmd->add_option("--out", f->out, "Suite folder to write")->required();
  cmd->add_option("--duration", f->duration_s, "Simulated seconds of each run")
      ->check(Above(0))
      ->capture_default_str();
  std::string ids;
  for (const std::string& id : pipeline::SuiteRunIds()) ids += (ids.empty() ? "" : ", ") + id;
  cmd->add_option("--only", f->only, "Export only these runs, comma-separated: " + ids)
      ->delimiter(',');
  AddThreadsFlag(cmd, &f->threads, "Threads (the suite does not depend on it)");
  cmd->callback([f] { pipeline::ExportSuite(*f); });
}

}  // namespace millimap::tools
