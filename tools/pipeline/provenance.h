#pragma once
// What made an output, written into every report, suite and stress result: the code version
// (millimap_version.h: the project version and the git hash it was built from), a hash of the
// settings that produced it, and the seeds of its random draws. Same code, settings and seeds
// give the same output bytes.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/core/json.h"

namespace millimap::pipeline {

// 64-bit FNV-1a of `text` (Fowler, Noll and Vo; the IETF draft-eastlake-fnv), as 16 hex digits.
std::string ConfigHash(const std::string& text);

// The bytes of a config file for hashing: its file name, a newline, then its content (or
// "name (absent)\n"): the folder it lies in does not change the hash.
std::string ConfigFileText(const std::string& path);

struct Provenance {
  std::string settings;         // canonical text of every setting and config file used
  std::vector<uint64_t> seeds;  // of the random draws
  // {"millimap_version", "git_hash", "config_hash": "fnv1a64:...", "seeds"}
  Json ToJson() const;
};

}  // namespace millimap::pipeline
