#pragma once
// --threads, spelled once for the commands of every program: how many work at once, N >= 1.

#include <CLI/CLI.hpp>
#include <string>

#include "tools/cli/number_checks.h"

namespace millimap::tools {

// --threads into `threads`; `what` says what runs at once and whether the output depends on the
// count. --help shows the default when it is a count (above 0); a default of 0 stands for
// another source's count (a config's), which `what` names.
template <typename T>
void AddThreadsFlag(CLI::App* command, T* threads, const std::string& what) {
  CLI::Option* option = command->add_option("--threads", *threads, what)->check(Above(0));
  if (*threads > 0) option->capture_default_str();
}

}  // namespace millimap::tools
