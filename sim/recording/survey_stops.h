#pragma once
// A survey run's stops (`simulate --mode survey`), beside its Recording as survey_stops.csv:
// one line per stop, after a header line,
//   stop,label,construction,dwell_start_s,dwell_end_s
// numbers in their shortest round-trip form. The profiles stream says each profile's class;
// this file says which construction it faced (a table's, a fridge's), which lets a surface
// classifier be trained on some out-of-set kinds and tested on others. Imported real runs have
// no such file.

#include <string>
#include <vector>

#include "sim/core/semantic_class.h"

namespace millimap {

inline constexpr const char* kSurveyStopsFile = "survey_stops.csv";

struct SurveyStopRecord {
  SemanticClass label = SemanticClass::kOther;
  std::string construction;  // of the surface faced
  double dwell_start_s = 0, dwell_end_s = 0;
};

std::string FormatSurveyStops(const std::vector<SurveyStopRecord>& stops);

// InputError "file:line: ..." for a bad header, field count, class, number or an end before
// its start.
std::vector<SurveyStopRecord> ParseSurveyStops(const std::string& text, const std::string& file);

// The stops beside the run at `run_dir`, or none when it has no such file.
std::vector<SurveyStopRecord> ReadSurveyStops(const std::string& run_dir);

}  // namespace millimap
