#pragma once
// amcl on the radar over many trials (`millimap localize`; mapping/localization): trials that
// start at random places on the run's route with amcl's default initial belief, run on the radar
// frames with the run's odometry, and take the error against the true pose at the trial's last
// frame. Any ROS map works: a reconstruction, a raw radar or lidar map, a true map. Writes into
// the output folder localization.csv (one line per trial), localization.json (the means,
// medians and provenance) and localization_cdf.png (the CDFs of both errors).

#include <opencv2/core.hpp>
#include <string>

#include "mapping/localization/localization_trials.h"
#include "sim/core/json.h"

namespace millimap::pipeline {

struct LocalizationStudyOptions {
  std::string map;  // map_server YAML
  std::string run;  // Recording with radar frames, true and odometry poses
  std::string out;  // output folder
  bool allow_incomplete = false;
  mapping::LocalizationTrialOptions trials;
};

struct LocalizationStudy {
  mapping::LocalizationReport report;
  Json json;  // localization.json's content
};

// Runs the trials and writes the three files. InputError naming the file for a map that amcl
// cannot use or a run without radar frames, true or odometry poses.
LocalizationStudy RunLocalizationStudy(const LocalizationStudyOptions& options);

// localization.csv's text: a header, then one line per trial.
std::string LocalizationCsv(const mapping::LocalizationReport& report);

// The CDFs of the translation and orientation errors, side by side, titled `title`.
cv::Mat LocalizationCdfPlot(const mapping::LocalizationReport& report, const std::string& title);

}  // namespace millimap::pipeline
