#include "models/features/soi_dataset.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "models/features/soi.h"
#include "sim/core/error.h"
#include "sim/recording/recording_reader.h"
#include "sim/recording/survey_stops.h"

namespace millimap {

bool SoiOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (width < 1 || width > 64) return fail("soi width: expected 1 to 64 bins");
  if (!(search_min_m >= 0 && search_max_m > search_min_m)) {
    return fail("soi search window: expected 0 <= min < max (m)");
  }
  if (!(group_gap_s > 0)) return fail("group gap: expected > 0 s");
  return true;
}

std::array<size_t, kNumSemanticClasses> SoiDataset::CountByClass() const {
  std::array<size_t, kNumSemanticClasses> counts{};
  for (const SoiSample& s : samples) ++counts[static_cast<size_t>(s.label)];
  return counts;
}

std::string SoiDataset::ToString() const {
  std::ostringstream s;
  s << samples.size() << " SOIs of " << num_groups << " stops from " << runs.size()
    << (runs.size() == 1 ? " run (" : " runs (");
  const auto counts = CountByClass();
  for (int c = 0; c < kNumSemanticClasses; ++c) {
    s << (c > 0 ? ", " : "") << millimap::ToString(static_cast<SemanticClass>(c)) << " "
      << counts[static_cast<size_t>(c)];
  }
  s << ")";
  if (skipped > 0) s << ", " << skipped << " profiles without an SOI";
  return s.str();
}

void AddRunSois(const std::string& run_dir, SoiDataset* dataset, IncompleteRuns incomplete) {
  const RecordingReader reader = RecordingReader::Open(run_dir, incomplete);
  const StreamInfo& stream = reader.header().profiles;
  if (!stream.present || reader.num_profiles() == 0) {
    throw InputError(run_dir +
                     ": no range profiles (expected a survey run, `millimap simulate "
                     "--mode survey`, or an import with a profiles stream)");
  }
  if (!(stream.bin_size_m > 0)) {
    throw InputError(run_dir + ": profiles stream has no bin_size_m");
  }
  if (dataset->runs.empty() && dataset->samples.empty()) {
    dataset->bin_m = stream.bin_size_m;
    dataset->unit = stream.unit;
  } else if (std::abs(stream.bin_size_m - dataset->bin_m) > 1e-3 * dataset->bin_m) {
    throw InputError(run_dir + ": profiles of " + std::to_string(stream.bin_size_m) +
                     " m a bin, expected " + std::to_string(dataset->bin_m) +
                     " m (the other runs' or the model's)");
  }
  const SoiOptions& o = dataset->options;
  const int begin = static_cast<int>(std::floor(o.search_min_m / dataset->bin_m));
  const int end = static_cast<int>(std::ceil(o.search_max_m / dataset->bin_m)) + 1;
  const int run = static_cast<int>(dataset->runs.size());
  dataset->runs.push_back(run_dir);
  const std::vector<SurveyStopRecord> stops = ReadSurveyStops(run_dir);
  size_t stop = 0;  // profiles come in time order, and so do the stops
  double last_time = -1e300;
  SemanticClass last_label = SemanticClass::kOther;
  for (size_t i = 0; i < reader.num_profiles(); ++i) {
    const RangeProfile profile = reader.ReadProfile(i);
    if (i == 0 || profile.time - last_time > o.group_gap_s || profile.label != last_label) {
      ++dataset->num_groups;
    }
    last_time = profile.time;
    last_label = profile.label;
    const int start = SoiStart(profile.bins, o.width, begin, end);
    if (start < 0) {
      ++dataset->skipped;
      continue;
    }
    SoiSample sample;
    sample.soi.assign(profile.bins.begin() + start, profile.bins.begin() + start + o.width);
    sample.label = profile.label;
    sample.group = dataset->num_groups - 1;
    sample.run = run;
    sample.profile = i;
    sample.time = profile.time;
    sample.start_bin = start;
    sample.peak_bin =
        start + static_cast<int>(std::max_element(sample.soi.begin(), sample.soi.end()) -
                                 sample.soi.begin());
    while (stop < stops.size() && stops[stop].dwell_end_s < profile.time - 1e-9) ++stop;
    if (stop < stops.size() && stops[stop].dwell_start_s <= profile.time + 1e-9) {
      sample.kind = stops[stop].construction;
    }
    dataset->samples.push_back(std::move(sample));
  }
}

SoiDataset KeepOutOfSetKinds(const SoiDataset& data, const std::vector<std::string>& kinds) {
  SoiDataset kept = data;
  kept.samples.clear();
  for (const SoiSample& s : data.samples) {
    if (s.label != SemanticClass::kOther ||
        std::find(kinds.begin(), kinds.end(), s.kind) != kinds.end()) {
      kept.samples.push_back(s);
    }
  }
  return kept;
}

std::vector<std::string> OutOfSetKindsIn(const SoiDataset& data) {
  std::set<std::string> kinds;
  for (const SoiSample& s : data.samples) {
    if (s.label == SemanticClass::kOther) kinds.insert(s.kind);
  }
  return {kinds.begin(), kinds.end()};
}

SoiDataset LoadSoiDataset(const std::vector<std::string>& runs, const SoiOptions& options,
                          IncompleteRuns incomplete) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError(error);
  if (runs.empty()) throw InputError("--runs: expected at least one survey run");
  SoiDataset dataset;
  dataset.options = options;
  for (const std::string& run : runs) AddRunSois(run, &dataset, incomplete);
  return dataset;
}

}  // namespace millimap
