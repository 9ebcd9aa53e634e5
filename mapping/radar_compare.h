#pragma once
// Simulated against real radar (`millimap radar compare`): the distributions of what a board
// reports, side by side for two Recordings, each with the two-sample Kolmogorov-Smirnov
// distance D = sup_x |F_sim(x) - F_real(x)| (F the empirical CDFs; 0 alike, 1 disjoint).
// Quantities: points per frame; and per point its range (m), |azimuth| (deg, atan2(y, x) in the
// sensor frame), SNR (dB) and radial velocity (m/s). A quantity that either run does not
// measure (no snr_db or velocity field: see sim/recording/README.md) is reported as missing,
// never compared with zeros. Points beyond `max_range_m` are left out of both runs (a real
// board's configured range may differ from the simulated one); frames still count with their
// remaining points. D is a distance, not a test: points of one frame are not independent, so no
// p-value is given.
//
// This is how a user calibrates the simulator to their own board: the knobs a real board has
// (CFAR threshold, noise figure, RX gain), never the equations.

#include <limits>
#include <string>
#include <vector>

#include "sim/recording/recording_reader.h"

namespace millimap::mapping {

struct RadarCompareOptions {
  double max_range_m = std::numeric_limits<double>::infinity();  // m
  bool IsValid(std::string* error) const;
};

struct RadarQuantityComparison {
  std::string name;  // "points_per_frame", "range_m", "abs_azimuth_deg", "snr_db", ...
  std::string unit;
  bool compared = false;     // both runs measure it
  std::string missing;       // why not, when not compared
  std::vector<double> sim, real;
  double ks_distance = std::numeric_limits<double>::quiet_NaN();
  double sim_median = std::numeric_limits<double>::quiet_NaN();
  double real_median = std::numeric_limits<double>::quiet_NaN();
};

struct RadarComparison {
  std::string sim_run, real_run;
  size_t sim_frames = 0, real_frames = 0;
  std::vector<RadarQuantityComparison> quantities;
  std::string ToString() const;  // one line per quantity
  std::string ToJson() const;    // one object; NaN as null
};

// Two-sample Kolmogorov-Smirnov distance; NaN when either sample is empty.
double KolmogorovSmirnovDistance(std::vector<double> a, std::vector<double> b);

// InputError naming the run that has no radar frames, or the option that is invalid.
RadarComparison CompareRadarRuns(const RecordingReader& sim, const RecordingReader& real,
                                 const RadarCompareOptions& options = {});

}  // namespace millimap::mapping
