#pragma once
// A frozen evaluation suite written for regression-testing mappers (`millimap suite export`; its
// layout in tools/pipeline/suite_manifest.h): versioned scenes (two generated floors and the real
// small_house plan), runs through them (robot and hand-held routes, fixed seeds, clear air and
// smoke), the true maps, the observed region of each run's lidar and radar, and the golden
// figures of our raw radar and lidar maps of each run (mapped with the odometry, as a robot knows
// its poses). Every file is deterministic in the code version, the duration and the seeds;
// suite.json's provenance records them.

#include <string>
#include <vector>

#include "tools/pipeline/suite_manifest.h"

namespace millimap::pipeline {

struct SuiteExportOptions {
  std::string out;                // suite folder
  double duration_s = 30;         // simulated seconds of each run
  std::vector<std::string> only;  // export only these run ids; empty: all
  int threads = 1;                // the suite does not depend on it
};

// The ids of the suite's runs, in their order.
std::vector<std::string> SuiteRunIds();

// Writes the suite and returns its manifest (as written to out/suite.json). InputError for an
// unknown id in `only`, a duration not above 0 or threads below 1.
SuiteManifest ExportSuite(const SuiteExportOptions& options);

}  // namespace millimap::pipeline
