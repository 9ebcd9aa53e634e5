#include "sim/recording/import/csv_import.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "sim/core/error.h"
#include "sim/core/number_text.h"
#include "sim/recording/pose_file.h"
#include "sim/recording/record_codec.h"
#include "sim/recording/recording_writer.h"

namespace millimap {
namespace {

std::string Trim(std::string_view s) {
  size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r')) --b;
  return std::string(s.substr(a, b - a));
}

std::vector<std::string> SplitCells(std::string_view line) {
  std::vector<std::string> cells;
  for (std::string_view field : SplitCommas(line)) cells.push_back(Trim(field));
  return cells;
}

// Value of column `c` in `row` as a float32-exact integer in [lo, hi].
long IntegerCell(double v, long lo, long hi, const std::string& where, const std::string& name) {
  RequireInput(v == std::floor(v) && v >= lo && v <= hi, where,
               "column '" + name + "' must be an integer in [" + std::to_string(lo) + ", " +
                   std::to_string(hi) + "]");
  return static_cast<long>(v);
}

}  // namespace

int CsvTable::Column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

CsvTable ParseCsv(const std::string& text, const std::string& file) {
  CsvTable table;
  ForEachLine(text, [&](std::string_view line, int number) {
    if (Trim(line).empty()) return;
    const std::string where = file + ":" + std::to_string(number);
    std::vector<std::string> cells = SplitCells(line);
    if (table.columns.empty()) {
      for (const std::string& c : cells) {
        RequireInput(!c.empty(), where, "empty column name in the header line");
        RequireInput(!ParseNumber(c, true).has_value(), where,
                     "the first line must name the columns, got the number '" + c + "'");
      }
      table.columns = cells;
      return;
    }
    RequireInput(cells.size() == table.columns.size(), where,
                 "expected " + std::to_string(table.columns.size()) + " cells, got " +
                     std::to_string(cells.size()));
    std::vector<double> row;
    for (size_t i = 0; i < cells.size(); ++i) {
      const auto v = ParseNumber(cells[i]);
      RequireInput(v.has_value(), where,
                   "column '" + table.columns[i] + "': '" + cells[i] + "' is not a number");
      row.push_back(*v);
    }
    table.rows.push_back(std::move(row));
  });
  RequireInput(!table.columns.empty(), file, "no header line naming the columns");
  RequireInput(table.Column("x") >= 0 && table.Column("y") >= 0 && table.Column("z") >= 0, file,
               "the header line must name columns x, y and z");
  return table;
}

bool CsvImportOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (csv_dir.empty()) return fail("key 'csv_dir': expected a folder of .csv files");
  if (stream != "lidar" && stream != "radar") {
    return fail("key 'stream': expected lidar or radar, got '" + stream + "'");
  }
  if (!(rate_hz > 0)) return fail("key 'rate_hz': expected a rate > 0 Hz");
  return true;
}

RecordingHeader ImportCsv(const CsvImportOptions& options, const std::string& out_dir) {
  std::string error;
  RequireInput(options.IsValid(&error), "csv import", error);
  std::error_code ec;
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(options.csv_dir, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".csv") {
      files.push_back(entry.path().string());
    }
  }
  RequireInput(!ec, options.csv_dir, "cannot list folder: " + ec.message());
  RequireInput(!files.empty(), options.csv_dir, "holds no .csv files");
  std::sort(files.begin(), files.end());

  const bool radar = options.stream == "radar";
  RecordingHeader header;
  header.source = "csv import";
  header.scene = options.csv_dir;
  StreamInfo& stream = radar ? header.radar : header.lidar;
  stream.present = true;
  stream.sensor = options.sensor;
  stream.rate_hz = options.rate_hz;
  RecordingWriter writer(out_dir, header, RecordingWriterOptions{});
  const std::vector<FieldSpec>& fields = radar ? RadarFields() : LidarFields();
  double previous_time = 0;
  for (size_t i = 0; i < files.size(); ++i) {
    const CsvTable table = ParseCsv(ReadWholeFile(files[i]), files[i]);
    int time_column = table.Column("time");
    if (time_column < 0) time_column = table.Column("t");
    const double time = (time_column >= 0 && !table.rows.empty())
                            ? table.rows[0][time_column]
                            : static_cast<double>(i) / options.rate_hz;
    RequireInput(i == 0 || time >= previous_time, files[i],
                 "frame time " + FormatNumber(time) + " is earlier than the file before");
    previous_time = time;
    std::vector<int> columns;
    for (const FieldSpec& f : fields) columns.push_back(table.Column(f.name));
    auto value = [&](const std::vector<double>& row, size_t field, double fallback) {
      return columns[field] >= 0 ? row[columns[field]] : fallback;
    };
    const long max_id = kMaxExactFloatInteger - 1;
    if (radar) {
      RadarFrame frame{time, {}};
      for (size_t r = 0; r < table.rows.size(); ++r) {
        const auto& row = table.rows[r];
        const std::string where = files[i] + ": row " + std::to_string(r + 1);
        RadarPoint p;
        p.x = float(value(row, 0, 0));
        p.y = float(value(row, 1, 0));
        p.z = float(value(row, 2, 0));
        p.velocity = float(value(row, 3, 0));
        p.snr_db = float(value(row, 4, 0));
        p.is_ghost = IntegerCell(value(row, 5, 0), 0, 1, where, "is_ghost") == 1;
        p.bounces = int(IntegerCell(value(row, 6, 1), 0, max_id, where, "bounces"));
        p.element = uint32_t(IntegerCell(value(row, 7, 0), 0, max_id, where, "element"));
        p.semantic_class =
            static_cast<SemanticClass>(IntegerCell(value(row, 8, double(SemanticClass::kOther)), 0,
                                                   kNumSemanticClasses - 1, where, "class"));
        p.is_geometric_ghost =
            IntegerCell(value(row, 9, 0), 0, 1, where, "ghost_geometric") == 1;
        frame.points.push_back(p);
      }
      writer.WriteRadar(frame);
    } else {
      LidarScan scan{time, {}};
      for (size_t r = 0; r < table.rows.size(); ++r) {
        const auto& row = table.rows[r];
        const std::string where = files[i] + ": row " + std::to_string(r + 1);
        LidarPoint p;
        p.x = float(value(row, 0, 0));
        p.y = float(value(row, 1, 0));
        p.z = float(value(row, 2, 0));
        p.intensity = float(value(row, 3, 0));
        p.ring = int(IntegerCell(value(row, 4, -1), -1, max_id, where, "ring"));
        scan.points.push_back(p);
      }
      writer.WriteLidar(scan);
    }
  }
  if (!options.poses_file.empty()) {
    for (const PoseStamped& p : ReadPoseFile(options.poses_file)) writer.AddTruthPose(p);
  }
  writer.Finish();
  return writer.header();
}

}  // namespace millimap
