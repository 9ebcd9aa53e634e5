#include "tools/commands/reconstruct_child.h"

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <vector>

#include "sim/core/error.h"
#include "sim/core/ros_map_io.h"
#include "tools/commands/model_forwarding.h"

namespace millimap::tools {

RosMap ReconstructInChild(const std::string& model, const std::string& run_dir,
                          mapping::PoseSource poses, const std::string& out_yaml) {
  bool available = false;
  for (const ModelCommand& c : ModelCommands()) {
    available |= c.path == std::vector<std::string>{"reconstruct"};
  }
  if (!available) {
    throw InputError("--model: this build has no `millimap reconstruct` command to run it with");
  }
  const std::string program =
      (std::filesystem::read_symlink("/proc/self/exe").parent_path() / "millimap-models").string();
  const pid_t child = fork();
  if (child == 0) {
    execl(program.c_str(), program.c_str(), "-q", "reconstruct", "--run", run_dir.c_str(),
          "--model", model.c_str(), "--poses", mapping::ToString(poses), "--out", out_yaml.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  if (child < 0 || waitpid(child, &status, 0) != child || !WIFEXITED(status)) {
    throw std::runtime_error("could not run " + program + " reconstruct");
  }
  if (WEXITSTATUS(status) == 2) throw InputError("--model " + model + ": reconstruct rejected it");
  if (WEXITSTATUS(status) != 0) {
    throw std::runtime_error(program + " reconstruct exited " +
                             std::to_string(WEXITSTATUS(status)));
  }
  return LoadRosMap(out_yaml);
}

}  // namespace millimap::tools
