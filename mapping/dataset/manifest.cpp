#include "mapping/dataset/manifest.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "sim/core/atomic_file.h"
#include "sim/core/error.h"

namespace millimap::mapping {
namespace fs = std::filesystem;
namespace {

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  RequireInput(static_cast<bool>(in), path, "cannot read file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The lines of a manifest after its header; InputError naming `path` on a wrong header.
std::vector<std::string> RowsOf(const std::string& path) {
  const std::string text = ReadText(path);
  const std::string header = ManifestHeader();
  RequireInput(text.compare(0, header.size(), header) == 0, path + ":1",
               "expected the manifest header " + header.substr(0, header.size() - 1));
  std::vector<std::string> rows;
  size_t start = header.size();
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    RequireInput(end != std::string::npos, path, "expected the last row to end in a newline");
    // A quoted scene may hold newlines: a row ends at a newline outside quotes.
    size_t quotes = 0;
    for (size_t i = start; i < end; ++i) quotes += text[i] == '"';
    while (quotes % 2 == 1) {
      const size_t next = text.find('\n', end + 1);
      RequireInput(next != std::string::npos, path, "unterminated quoted field");
      for (size_t i = end + 1; i < next; ++i) quotes += text[i] == '"';
      end = next;
    }
    rows.push_back(text.substr(start, end + 1 - start));
    start = end + 1;
  }
  return rows;
}

}  // namespace

std::string ManifestHeader() { return "scene,floor,pose_x,pose_y,pose_yaw,smoke,seed,split,file\n"; }

std::string ManifestLine(const ManifestRow& row) {
  char numbers[160];
  std::snprintf(numbers, sizeof(numbers), "%d,%.3f,%.3f,%.6f,%.6g,%llu", row.floor, row.pose_x,
                row.pose_y, row.pose_yaw, row.smoke, row.seed);
  return CsvField(row.scene) + "," + numbers + "," + row.split + "," + CsvField(row.file) + "\n";
}

std::string ManifestText(const std::vector<ManifestRow>& rows) {
  std::string text = ManifestHeader();
  for (const ManifestRow& row : rows) text += ManifestLine(row);
  return text;
}

size_t MergeShardManifests(const std::string& dir) {
  RequireInput(fs::is_directory(dir), dir, "expected a dataset directory");
  std::map<int, std::map<int, std::string>> by_count;  // N -> k -> path
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    int k = 0, n = 0;
    char tail[8] = {0};
    if (std::sscanf(name.c_str(), "manifest-%d-of-%d.%4s", &k, &n, tail) == 3 &&
        std::string(tail) == "csv" && name == "manifest-" + std::to_string(k) + "-of-" +
                                                  std::to_string(n) + ".csv") {
      by_count[n][k] = entry.path().string();
    }
  }
  RequireInput(!by_count.empty(), dir, "no shard manifests manifest-k-of-N.csv to merge");
  RequireInput(by_count.size() == 1, dir, "shard manifests of different shard counts N");
  const int n = by_count.begin()->first;
  const std::map<int, std::string>& shards = by_count.begin()->second;
  for (int k = 1; k <= n; ++k) {
    RequireInput(shards.count(k) == 1, dir,
                 "shard " + std::to_string(k) + "/" + std::to_string(n) +
                     " is missing or unfinished (no manifest-" + std::to_string(k) + "-of-" +
                     std::to_string(n) + ".csv)");
  }
  std::vector<std::vector<std::string>> rows(n);
  size_t total = 0;
  for (int k = 1; k <= n; ++k) {
    rows[k - 1] = RowsOf(shards.at(k));
    total += rows[k - 1].size();
  }
  for (int k = 1; k <= n; ++k) {
    // Shard k holds the pairs g = k - 1, k - 1 + N, ... below the total.
    const size_t expected = total > static_cast<size_t>(k - 1) ? (total - k + n) / n : 0;
    RequireInput(rows[k - 1].size() == expected, shards.at(k),
                 "expected " + std::to_string(expected) + " rows for " + std::to_string(total) +
                     " pairs in " + std::to_string(n) + " shards");
  }
  std::string text = ManifestHeader();
  for (size_t j = 0; j < total; ++j) text += rows[j % n][j / n];
  WriteFileAtomic((fs::path(dir) / kManifestFile).string(), text);
  for (const auto& [k, path] : shards) fs::remove(path);
  return total;
}

}  // namespace millimap::mapping
