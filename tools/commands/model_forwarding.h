#pragma once
// The subcommands that need libtorch run in a second program, millimap-models, built beside
// `millimap` (tools/model_commands); the `import` subcommands, which load the ROS 1 libraries,
// in millimap-import (tools/import_commands). `millimap` lists them in its help like its own
// and, when one is chosen, replaces itself with that program on the same arguments (execv), so
// that no other command pays for loading their shared libraries at start-up.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace millimap::tools {

struct ModelCommand {
  std::vector<std::string> path;  // e.g. {"selfcheck"} or {"bench", "reconstruct"}
  std::string description;
  std::string program = "millimap-models";  // the program beside `millimap` that serves it
};

// Every subcommand millimap-models and millimap-import serve (their main.cpp add exactly
// these).
const std::vector<ModelCommand>& ModelCommands();

// Adds each model command to `app` as a placeholder whose callback forwards the whole command
// line, help flags included, to millimap-models.
void AddModelCommandForwarding(CLI::App& app, int argc, char** argv);

}  // namespace millimap::tools
