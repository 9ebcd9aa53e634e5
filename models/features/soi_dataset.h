#pragma once
// The surface classifier's samples: the SOI (soi.h) of every labelled range profile of one or
// more Recordings, simulated or imported, with the stop each profile belongs to.
//
// Kinds: a simulated survey says which construction each stop faced (survey_stops.csv), so
// out-of-set samples can be split by kind (a table's, a fridge's).
//
// Stops: a survey records a burst of profiles at 10 Hz in front of each surface (milliMap,
// Lu et al. 2020, section 5); profiles closer in time than `group_gap_s` and of the same label
// are one stop. A stop's profiles are near-duplicates, so cross-validation splits by stop
// (grouped_folds.h), never by profile.
//
// Search window: the steepest rise is looked for between search_min_m and search_max_m, which
// keeps out the bins next to the radar (a real board's TX-to-RX leakage lives there) and echoes
// of other objects far behind the surveyed one (the stop is 0.5 m in front of it).

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "sim/core/semantic_class.h"
#include "sim/recording/recording_reader.h"

namespace millimap {

struct SoiOptions {
  // W, bins: 12, about 49 cm at 4.1 cm a bin, where milliMap takes 6 (24 cm): the wider
  // window, which holds a surface's layers and what lies behind them, won leave-one-building-
  // out cross-validation over widths 3 to 16 in `experiment semantic` (README, surface table).
  int width = 12;
  double search_min_m = 0.15;  // range window of the steepest-rise search, m
  double search_max_m = 1.5;
  double group_gap_s = 0.5;  // profiles further apart than this start a new stop, s

  bool IsValid(std::string* error) const;
};

struct SoiSample {
  std::vector<float> soi;  // `width` values, the profile's unit (dB)
  SemanticClass label = SemanticClass::kOther;
  int group = 0;       // stop, numbered across the whole dataset
  int run = 0;         // index into SoiDataset::runs
  size_t profile = 0;  // index of the profile in its run
  double time = 0;     // s
  int start_bin = 0;   // the SOI's first bin
  int peak_bin = 0;    // the profile's largest bin inside the SOI
  // The construction the stop faced (the run's survey_stops.csv, sim/recording/survey_stops.h):
  // an out-of-set sample's kind. Empty where the run does not say (imported runs).
  std::string kind;
};

struct SoiDataset {
  SoiOptions options;
  double bin_m = 0;  // range per bin of every run's profiles, m
  std::string unit;  // the profiles' unit (first run's)
  std::vector<std::string> runs;
  std::vector<SoiSample> samples;
  int num_groups = 0;
  size_t skipped = 0;  // profiles without an SOI (too short, or no rise in the window)

  std::array<size_t, kNumSemanticClasses> CountByClass() const;
  // "812 SOIs of 27 stops from 1 run (wall 500, door 120, ...)".
  std::string ToString() const;
};

// Appends the SOIs of the Recording at `run_dir` to `dataset` (its options must be set).
// InputError naming the run when it has no profiles stream or no profiles, or when its bin size
// differs from the dataset's by more than 0.1 %, or when it is incomplete unless `incomplete`
// allows it.
void AddRunSois(const std::string& run_dir, SoiDataset* dataset,
                IncompleteRuns incomplete = IncompleteRuns::kRefuse);

// `data` with all its known samples (wall, door, glass, lift) and those out-of-set samples whose
// kind is one of `kinds`; stop numbers are kept.
SoiDataset KeepOutOfSetKinds(const SoiDataset& data, const std::vector<std::string>& kinds);

// The kinds of `data`'s out-of-set samples, sorted, each once.
std::vector<std::string> OutOfSetKindsIn(const SoiDataset& data);

// A dataset of `runs` (at least one). Same errors; InputError on invalid options.
SoiDataset LoadSoiDataset(const std::vector<std::string>& runs, const SoiOptions& options,
                          IncompleteRuns incomplete = IncompleteRuns::kRefuse);

}  // namespace millimap
