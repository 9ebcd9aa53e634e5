#include "mapping/dataset/manifest.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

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

// The comma-separated fields of one row (its newline dropped), CSV quotes undone.
std::vector<std::string> CsvFields(const std::string& row) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  const size_t end = !row.empty() && row.back() == '\n' ? row.size() - 1 : row.size();
  for (size_t i = 0; i < end; ++i) {
    const char c = row[i];
    if (quoted && c == '"' && i + 1 < end && row[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

}  // namespace

std::vector<ManifestRow> ReadManifest(const std::string& path) {
  std::vector<ManifestRow> rows;
  const std::vector<std::string> lines = RowsOf(path);
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string where = path + ":" + std::to_string(i + 2);
    const std::vector<std::string> f = CsvFields(lines[i]);
    RequireInput(f.size() == 9, where, "expected 9 fields (" +
                                           ManifestHeader().substr(0, ManifestHeader().size() - 1) +
                                           "), got " + std::to_string(f.size()));
    ManifestRow row;
    row.scene = f[0];
    try {
      size_t used = 0;
      row.floor = std::stoi(f[1], &used);
      RequireInput(used == f[1].size(), where, "floor: expected an integer");
      row.pose_x = std::stod(f[2]);
      row.pose_y = std::stod(f[3]);
      row.pose_yaw = std::stod(f[4]);
      row.smoke = std::stod(f[5]);
      row.seed = std::stoull(f[6]);
    } catch (const std::logic_error&) {
      ThrowInputError(where, "expected numbers in floor, pose_x, pose_y, pose_yaw, smoke, seed");
    }
    row.split = f[7];
    RequireInput(row.split == "train" || row.split == "test", where,
                 "split: expected train or test, got '" + row.split + "'");
    row.file = f[8];
    RequireInput(!row.file.empty() && row.file.find('/') == std::string::npos, where,
                 "file: expected a file name without a folder");
    rows.push_back(row);
  }
  return rows;
}

std::string ManifestHeader() {
  return "scene,floor,pose_x,pose_y,pose_yaw,smoke,seed,split,file\n";
}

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
