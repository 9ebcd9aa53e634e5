// `millimap selfcheck`: checks that the libraries this build links work on this machine, with
// known answers, and that the bundled configs parse (tools/experiments/selfcheck.h). Prints a
// line per check as it ends and the tally; exit status 0 when every check passed, else 1.

#include <cstdio>
#include <vector>

#include "tools/experiments/selfcheck.h"
#include "tools/model_commands/model_commands.h"

namespace millimap::tools {
namespace {

void PrintCheck(const experiments::SelfcheckResult& r) {
  std::printf("%-40s %s\n", r.name.c_str(), r.passed() ? "ok" : ("FAIL: " + r.problem).c_str());
}

int PrintTally(const std::vector<experiments::SelfcheckResult>& results) {
  int failures = 0;
  for (const experiments::SelfcheckResult& r : results) failures += r.passed() ? 0 : 1;
  std::printf("%zu passed, %d failed\n", results.size() - failures, failures);
  return failures == 0 ? 0 : 1;
}

}  // namespace

void AddSelfcheckCommand(CLI::App& app, CommandContext& context) {
  CLI::App* cmd = app.add_subcommand("selfcheck", "Check that this build's libraries work here");
  cmd->callback(
      [&context] { context.exit_code = PrintTally(experiments::RunSelfchecks(PrintCheck)); });
}

}  // namespace millimap::tools
