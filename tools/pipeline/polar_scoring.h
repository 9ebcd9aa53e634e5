#pragma once
// RadarHD-layout polar images (an upsampler's L_<traj>_<i>.png, or raw radar images
// R_<traj>_<i>.png) scored against the lidar labels of the same names with RadarHD's metric
// (mapping/radarhd/polar_evaluation.h; `millimap evaluate --polar`): per frame Chamfer and
// modified Hausdorff, their median and mean, and the CDF of both. With an output folder, writes
// out/polar_scores.json and out/polar_cdf.png (what `report --upsampling DIR` shows).

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "mapping/radarhd/polar_evaluation.h"
#include "sim/core/json.h"

namespace millimap::pipeline {

struct PolarScoringOptions {
  std::string predictions;         // folder of the images scored
  std::string labels;              // folder of the lidar labels
  int min_pixel = 1;               // pixels at or above this are points (RadarHD's script: 2)
  std::vector<std::string> plots;  // PNG paths the CDF plot is also written to
  std::string out;                 // folder for polar_scores.json and polar_cdf.png; empty: none
  int threads = 1;
};

struct PolarScore {
  mapping::PolarEvaluation evaluation;
  Json json;  // predictions, labels, min_pixel and the evaluation's figures
};

// InputError naming the folder or image that is missing or malformed, or no labels given.
PolarScore ScorePolarImages(const PolarScoringOptions& options);

// The CDFs over the frames of both distances.
cv::Mat PolarCdfPlot(const mapping::PolarEvaluation& evaluation);

}  // namespace millimap::pipeline
