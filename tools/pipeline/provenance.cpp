#include "tools/pipeline/provenance.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "millimap_version.h"

namespace millimap::pipeline {

std::string ConfigHash(const std::string& text) {
  uint64_t hash = 14695981039346656037ull;  // FNV offset basis
  for (const unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;  // FNV prime
  }
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

std::string ConfigFileText(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  std::ifstream in(path, std::ios::binary);
  if (!in) return name + " (absent)\n";
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return name + "\n" + bytes.str();
}

Json Provenance::ToJson() const {
  return {{"millimap_version", MILLIMAP_VERSION},
          {"git_hash", MILLIMAP_GIT_HASH},
          {"config_hash", "fnv1a64:" + ConfigHash(settings)},
          {"seeds", seeds}};
}

}  // namespace millimap::pipeline
