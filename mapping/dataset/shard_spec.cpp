#include "mapping/dataset/shard_spec.h"

#include <cctype>
#include <limits>

#include "sim/core/error.h"

namespace millimap::mapping {
namespace {

// A decimal integer of 1 to 9 digits, nothing else; -1 otherwise.
int ParseCount(const std::string& text) {
  if (text.empty() || text.size() > 9) return -1;
  int value = 0;
  for (const char c : text) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return -1;
    value = value * 10 + (c - '0');
  }
  return value;
}

}  // namespace

std::string ShardSpec::ToString() const {
  return std::to_string(index) + "/" + std::to_string(count);
}

std::string ShardSpec::ManifestName() const {
  return "manifest-" + std::to_string(index) + "-of-" + std::to_string(count) + ".csv";
}

ShardSpec ParseShardSpec(const std::string& text, const std::string& where) {
  const std::string expected = "expected k/N with integers 1 <= k <= N (k is 1-based), got '" +
                               text + "'";
  const size_t slash = text.find('/');
  RequireInput(slash != std::string::npos, where, expected);
  const int k = ParseCount(text.substr(0, slash));
  const int n = ParseCount(text.substr(slash + 1));
  RequireInput(k >= 1 && n >= 1 && k <= n, where, expected);
  return ShardSpec{k, n};
}

}  // namespace millimap::mapping
