#include "sim/core/log.h"

#include <spdlog/sinks/stdout_color_sinks.h>

#include <atomic>

namespace millimap {
namespace {
std::atomic<Verbosity> g_verbosity{Verbosity::kNormal};
}

void ConfigureLogging(Verbosity verbosity) {
  g_verbosity = verbosity;
  auto logger = spdlog::stderr_color_mt("millimap");
  logger->set_pattern("[%l] %v");
  spdlog::set_default_logger(logger);
  switch (verbosity) {
    case Verbosity::kQuiet: spdlog::set_level(spdlog::level::warn); break;
    case Verbosity::kNormal: spdlog::set_level(spdlog::level::info); break;
    case Verbosity::kVerbose: spdlog::set_level(spdlog::level::debug); break;
  }
}

Verbosity CurrentVerbosity() { return g_verbosity; }

}  // namespace millimap
