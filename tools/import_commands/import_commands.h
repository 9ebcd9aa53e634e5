#pragma once
// The subcommands of millimap-import (tools/import_commands/main.cpp): `import bag|mcap|db3|
// ti-uart`, real recordings into Recordings. `millimap import ...` starts that program
// (tools/commands/model_forwarding.h).

#include <CLI/CLI.hpp>

#include "tools/cli/command_line.h"

namespace millimap::tools {

void AddImportCommands(CLI::App& app, CommandContext& context);

}  // namespace millimap::tools
