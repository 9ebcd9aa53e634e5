#pragma once
// The subcommands of `millimap`. Each file in tools/commands adds one subcommand to the app; its
// callback is a thin shell over library calls. Callbacks report failure by throwing
// millimap::InputError (bad input: exit 2) or by setting CommandContext::exit_code.

#include <CLI/CLI.hpp>

namespace millimap::tools {

struct CommandContext {
  int exit_code = 0;  // what `millimap` returns when the callback finishes without throwing
};

void AddSelfcheckCommand(CLI::App& app, CommandContext& context);

}  // namespace millimap::tools
