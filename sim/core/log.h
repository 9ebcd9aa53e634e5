#pragma once
// Logging with levels, on stderr, through spdlog. Use MM_LOG_INFO(...) etc. with fmt syntax.

#include <spdlog/spdlog.h>

namespace millimap {

enum class Verbosity { kQuiet, kNormal, kVerbose };

// Sets the log level for the whole process: quiet shows warnings and errors only, and also
// silences progress reports; verbose adds debug messages.
void ConfigureLogging(Verbosity verbosity);
Verbosity CurrentVerbosity();

}  // namespace millimap

#define MM_LOG_DEBUG(...) ::spdlog::debug(__VA_ARGS__)
#define MM_LOG_INFO(...) ::spdlog::info(__VA_ARGS__)
#define MM_LOG_WARN(...) ::spdlog::warn(__VA_ARGS__)
#define MM_LOG_ERROR(...) ::spdlog::error(__VA_ARGS__)
