#include "tools/pipeline/localization_study.h"

#include <algorithm>
#include <sstream>

#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/core/log.h"
#include "sim/core/number_text.h"
#include "sim/core/ros_map_io.h"
#include "sim/recording/recording_reader.h"
#include "tools/figures/line_plot.h"
#include "tools/pipeline/provenance.h"

namespace millimap::pipeline {

std::string LocalizationCsv(const mapping::LocalizationReport& report) {
  std::ostringstream csv;
  csv << "trial,start_frame,end_frame,start_time_s,initial_error_m,true_x,true_y,true_yaw,"
         "estimate_x,estimate_y,estimate_yaw,translation_error_m,orientation_error_rad,updates,"
         "particles,mean_scan_returns\n";
  for (size_t k = 0; k < report.trials.size(); ++k) {
    const mapping::LocalizationTrial& t = report.trials[k];
    csv << k << "," << t.start_frame << "," << t.end_frame << "," << FormatNumber(t.start_time)
        << "," << FormatNumber(t.initial_error_m) << "," << FormatNumber(t.truth.x) << ","
        << FormatNumber(t.truth.y) << "," << FormatNumber(t.truth.yaw) << ","
        << FormatNumber(t.estimate.x) << "," << FormatNumber(t.estimate.y) << ","
        << FormatNumber(t.estimate.yaw) << "," << FormatNumber(t.translation_error_m) << ","
        << FormatNumber(t.orientation_error_rad) << "," << t.updates << "," << t.particles << ","
        << FormatNumber(t.mean_returns) << "\n";
  }
  return csv.str();
}

cv::Mat LocalizationCdfPlot(const mapping::LocalizationReport& report, const std::string& title) {
  std::vector<double> translation, orientation;
  for (const mapping::LocalizationTrial& t : report.trials) {
    translation.push_back(t.translation_error_m);
    orientation.push_back(t.orientation_error_rad);
  }
  figures::LinePlot left, right;
  left.title = title + ": translation";
  left.x_label = "error (m)";
  left.y_label = "share of trials";
  left.series.push_back(figures::CdfSeries("translation", translation));
  left.x_lo = 0;
  left.y_lo = 0, left.y_hi = 1;
  right = left;
  right.title = title + ": orientation";
  right.x_label = "error (rad)";
  right.series = {figures::CdfSeries("orientation", orientation)};
  left.x_hi = std::max(0.05, *std::max_element(translation.begin(), translation.end()));
  right.x_hi = std::max(0.05, *std::max_element(orientation.begin(), orientation.end()));
  cv::Mat image;
  cv::hconcat(figures::DrawLinePlot(left), figures::DrawLinePlot(right), image);
  return image;
}

LocalizationStudy RunLocalizationStudy(const LocalizationStudyOptions& f) {
  const RecordingReader run = RecordingReader::Open(f.run, AllowIncomplete(f.allow_incomplete));
  const RosMap map = LoadRosMap(f.map);
  mapping::LikelihoodField field = [&] {
    try {
      return mapping::LikelihoodField(map);
    } catch (const InputError& e) {
      ThrowInputError(f.map, e.what());
    }
  }();
  LocalizationStudy study;
  study.report = mapping::RunLocalizationTrials(field, run, f.trials);
  const mapping::LocalizationReport& report = study.report;
  MM_LOG_INFO("{}: {}", f.run, report.ToString());

  Provenance provenance;
  provenance.settings = "localize trials=" + std::to_string(f.trials.trials) +
                        " frames=" + std::to_string(f.trials.frames) +
                        " frames_per_scan=" + std::to_string(f.trials.frames_per_scan) +
                        " odom_alpha=" + FormatNumber(f.trials.amcl.motion.alpha1) + "," +
                        FormatNumber(f.trials.amcl.motion.alpha2) + "," +
                        FormatNumber(f.trials.amcl.motion.alpha3) + "," +
                        FormatNumber(f.trials.amcl.motion.alpha4) +
                        " map=" + ConfigFileText(f.map) +
                        (run.header().complete ? "" : " allow_incomplete=1");
  provenance.seeds = {f.trials.seed, run.header().seed};
  study.json = {
      {"map", f.map},
      {"run", f.run},
      {"trials", report.trials.size()},
      {"frames_per_trial", f.trials.frames},
      {"error_taken_at", "the trial's last radar frame"},
      {"odom_alpha",
       {f.trials.amcl.motion.alpha1, f.trials.amcl.motion.alpha2, f.trials.amcl.motion.alpha3,
        f.trials.amcl.motion.alpha4}},
      {"initial_belief_sigma",
       {f.trials.initial_sigma.x(), f.trials.initial_sigma.y(), f.trials.initial_sigma.z()}},
      {"translation_mean_m", report.mean_translation_m},
      {"translation_median_m", report.median_translation_m},
      {"orientation_mean_rad", report.mean_orientation_rad},
      {"orientation_median_rad", report.median_orientation_rad},
      {"radar_frames", report.radar_frames},
      {"provenance", provenance.ToJson()}};
  CreateDirectories(f.out);
  WriteFileAtomic(f.out + "/localization.csv", LocalizationCsv(report));
  WriteFileAtomic(f.out + "/localization.json", study.json.dump(2) + "\n");
  WriteImage(f.out + "/localization_cdf.png", LocalizationCdfPlot(report, "amcl on radar"));
  return study;
}

}  // namespace millimap::pipeline
