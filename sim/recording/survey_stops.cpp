#include "sim/recording/survey_stops.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/core/error.h"
#include "sim/core/number_text.h"

namespace millimap {
namespace {

constexpr const char* kHeader = "stop,label,construction,dwell_start_s,dwell_end_s";

}  // namespace

std::string FormatSurveyStops(const std::vector<SurveyStopRecord>& stops) {
  std::ostringstream s;
  s << kHeader << "\n";
  for (size_t i = 0; i < stops.size(); ++i) {
    const SurveyStopRecord& r = stops[i];
    s << i << "," << ToString(r.label) << "," << r.construction << ","
      << FormatNumber(r.dwell_start_s) << "," << FormatNumber(r.dwell_end_s) << "\n";
  }
  return s.str();
}

std::vector<SurveyStopRecord> ParseSurveyStops(const std::string& text, const std::string& file) {
  std::vector<SurveyStopRecord> stops;
  ForEachLine(text, [&](std::string_view line, int number) {
    const std::string where = file + ":" + std::to_string(number);
    if (number == 1) {
      RequireInput(line == kHeader, where, std::string("expected the header '") + kHeader + "'");
      return;
    }
    if (line.empty()) return;
    const std::vector<std::string_view> fields = SplitCommas(line);
    const std::vector<std::string> f(fields.begin(), fields.end());
    RequireInput(f.size() == 5, where,
                 "expected 5 comma-separated fields, got " + std::to_string(f.size()));
    SurveyStopRecord r;
    const std::optional<SemanticClass> label = ParseSemanticClass(f[1]);
    RequireInput(label.has_value(), where, "unknown class '" + f[1] + "'");
    r.label = *label;
    r.construction = f[2];
    const std::optional<double> start = ParseNumber(f[3]), end = ParseNumber(f[4]);
    RequireInput(start && end, where, "expected the dwell's start and end in s");
    RequireInput(*end >= *start, where, "the dwell ends before it starts");
    r.dwell_start_s = *start;
    r.dwell_end_s = *end;
    stops.push_back(r);
  });
  return stops;
}

std::vector<SurveyStopRecord> ReadSurveyStops(const std::string& run_dir) {
  const std::string path = run_dir + "/" + kSurveyStopsFile;
  if (!std::filesystem::exists(path)) return {};
  std::ifstream in(path);
  RequireInput(static_cast<bool>(in), path, "cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseSurveyStops(text.str(), path);
}

}  // namespace millimap
