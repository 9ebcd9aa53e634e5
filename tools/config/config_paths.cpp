#include "tools/config/config_paths.h"

#include <cstdlib>

namespace millimap::config {

std::string DataDir() {
  const char* env = std::getenv("MILLIMAP_DATA_DIR");
  return (env != nullptr && *env != '\0') ? env : MILLIMAP_SOURCE_DIR;
}

std::string BundledConfig(const std::string& relative) {
  return DataDir() + "/configs/" + relative;
}

}  // namespace millimap::config
