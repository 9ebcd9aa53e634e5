// millimap-import: the `millimap import` subcommands, apart because reading ROS 1 bags loads
// Debian's ROS libraries (rosbag_storage and about 20 more, Python's among them). Users run
// them as `millimap import ...`, which starts this program on the same arguments
// (tools/commands/model_forwarding.h); it can also be run directly.

#include "tools/cli/command_line.h"
#include "tools/import_commands/import_commands.h"

int main(int argc, char** argv) {
  using namespace millimap::tools;
  return RunCommandLine(argc, argv, [](CLI::App& app, CommandContext& context) {
    AddImportCommands(app, context);
  });
}
