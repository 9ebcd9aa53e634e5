#pragma once
// The report (`millimap report`): one HTML page a person can read (DIR/index.html, its
// figures in DIR/figures/), gathered from runs and from what the other commands wrote:
//   - with --model: the model's training (its sidecar: data, steps, time) and its training
//     curve, the validation IoU after each epoch;
//   - each simulated --run: its truth, lidar map, raw radar map and (with --model) the
//     reconstruction side by side on the truth's grid, each with a legend and a scale bar, and
//     their scores over the region each sensor observed (mapping/map_evaluation.h);
//   - each real --run (--real): its raw radar map (odometry poses) and reconstruction, and its
//     radar's statistics beside the first simulated run's (mapping/radar_compare.h);
//   - the output folders of `stress` (the curves and their table), `localize` (the CDFs and the
//     errors), `experiment` (its table.csv) and `evaluate --polar --out` (the upsampler's
//     scores with RadarHD's metric and their CDF), and `classify map` pictures;
// each figure's caption names the command and the seeds that made it. index.html is written
// last, in one step: a failed report leaves the previous page whole.

#include <string>
#include <vector>

#include "tools/pipeline/map_reconstructor.h"

namespace millimap::pipeline {

struct ReportOptions {
  std::string out;  // folder of index.html, figures/ and work/
  std::string title = "millimap report";
  std::string poses = "truth";   // "truth" or "odom": the simulated runs are mapped with these
  std::string model;             // reconstruction model folder; empty: no reconstruction
  MapReconstructor reconstruct;  // runs `model`; needed when it is given
  std::vector<std::string> runs, real;  // simulated and real Recordings
  std::vector<std::string> stress, localize, semantic, experiments, upsampling;  // outputs
  int threads = 1;  // casting the observed regions (same result)
};

// Writes out/index.html and its figures. InputError when there is nothing to report, for a model
// without a reconstructor, or naming the file that is missing or malformed.
void WriteReport(const ReportOptions& options);

}  // namespace millimap::pipeline
