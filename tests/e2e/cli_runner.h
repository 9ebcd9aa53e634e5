#pragma once
// Runs the built `millimap` program for end-to-end tests and captures what it printed.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <sstream>
#include <string>

#include "sim/core/json.h"

namespace millimap::testing {

struct CliResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs `command` through the shell, stdout and stderr together.
inline CliResult RunShell(const std::string& command) {
  CliResult result;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// Runs `millimap <args>` through the shell (args are passed as written).
inline CliResult RunMillimap(const std::string& args) {
  return RunShell(std::string(MILLIMAP_BINARY) + " " + args);
}

// Runs `millimap <args>` and kills it with SIGKILL after `seconds` (timeout(1)), as a batch
// system that ends a job does. True when it was killed, false when it ended first.
inline bool RunMillimapKilledAfter(const std::string& args, double seconds) {
  const CliResult r = RunShell("timeout -s KILL " + std::to_string(seconds) + " " +
                               std::string(MILLIMAP_BINARY) + " " + args);
  return r.exit_code == 128 + 9;  // timeout(1) reports the signal that ended the command
}

// The last line of `output` that is a JSON object, parsed; a discarded (null) value if none.
inline Json LastJsonObject(const std::string& output) {
  std::istringstream lines(output);
  std::string line, last;
  while (std::getline(lines, line)) {
    if (!line.empty() && line.front() == '{') last = line;
  }
  return Json::parse(last, nullptr, /*allow_exceptions=*/false);
}

}  // namespace millimap::testing
