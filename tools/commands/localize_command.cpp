// `millimap localize --map M.yaml --run RUN [--trials 50] [--seed K] [--frames 300]
//   [--frames-per-scan 1] --out DIR [--json] [--threads N]`: amcl on the radar
// (mapping/localization): trials that start at random places on the run's route with amcl's
// default initial belief, run on the radar frames with the run's odometry, and take the error
// against the true pose at the trial's last frame. Any ROS map works: a reconstruction, a raw
// radar or lidar map, a true map. Writes DIR/localization.csv (one line per trial),
// DIR/localization.json and DIR/localization_cdf.png (the CDFs of both errors); prints the
// means and medians. Exit 2 on bad input (a run without radar frames, true or odometry poses).

#include <opencv2/core.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

#include "mapping/localization/localization_trials.h"
#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/core/json.h"
#include "sim/core/log.h"
#include "sim/core/number_text.h"
#include "sim/core/ros_map_io.h"
#include "sim/recording/recording_reader.h"
#include "tools/cli/number_checks.h"
#include "tools/commands/commands.h"
#include "tools/commands/line_plot.h"
#include "tools/commands/provenance.h"
#include "tools/commands/shared_flags.h"

namespace millimap::tools {
namespace {

struct LocalizeFlags {
  std::string map, run, out;
  bool json = false;
  bool allow_incomplete = false;
  mapping::LocalizationTrialOptions trials;
};

std::string TrialsCsv(const mapping::LocalizationReport& report) {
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

cv::Mat CdfPlot(const mapping::LocalizationReport& report, const std::string& title) {
  std::vector<double> translation, orientation;
  for (const mapping::LocalizationTrial& t : report.trials) {
    translation.push_back(t.translation_error_m);
    orientation.push_back(t.orientation_error_rad);
  }
  LinePlot left, right;
  left.title = title + ": translation";
  left.x_label = "error (m)";
  left.y_label = "share of trials";
  left.series.push_back(CdfSeries("translation", translation));
  left.x_lo = 0;
  left.y_lo = 0, left.y_hi = 1;
  right = left;
  right.title = title + ": orientation";
  right.x_label = "error (rad)";
  right.series = {CdfSeries("orientation", orientation)};
  left.x_hi = std::max(0.05, *std::max_element(translation.begin(), translation.end()));
  right.x_hi = std::max(0.05, *std::max_element(orientation.begin(), orientation.end()));
  cv::Mat image;
  cv::hconcat(DrawLinePlot(left), DrawLinePlot(right), image);
  return image;
}

void RunLocalize(const LocalizeFlags& f) {
  const RecordingReader run = RecordingReader::Open(f.run, AllowIncomplete(f.allow_incomplete));
  const RosMap map = LoadRosMap(f.map);
  mapping::LikelihoodField field = [&] {
    try {
      return mapping::LikelihoodField(map);
    } catch (const InputError& e) {
      ThrowInputError(f.map, e.what());
    }
  }();
  const mapping::LocalizationReport report = mapping::RunLocalizationTrials(field, run, f.trials);
  MM_LOG_INFO("{}: {}", f.run, report.ToString());

  Provenance provenance;
  provenance.settings = "localize trials=" + std::to_string(f.trials.trials) +
                        " frames=" + std::to_string(f.trials.frames) +
                        " frames_per_scan=" + std::to_string(f.trials.frames_per_scan) +
                        " map=" + ConfigFileText(f.map) +
                        (run.header().complete ? "" : " allow_incomplete=1");
  provenance.seeds = {f.trials.seed, run.header().seed};
  const Json json = {{"map", f.map},
                     {"run", f.run},
                     {"trials", report.trials.size()},
                     {"frames_per_trial", f.trials.frames},
                     {"error_taken_at", "the trial's last radar frame"},
                     {"initial_belief_sigma", {f.trials.initial_sigma.x(),
                                               f.trials.initial_sigma.y(),
                                               f.trials.initial_sigma.z()}},
                     {"translation_mean_m", report.mean_translation_m},
                     {"translation_median_m", report.median_translation_m},
                     {"orientation_mean_rad", report.mean_orientation_rad},
                     {"orientation_median_rad", report.median_orientation_rad},
                     {"radar_frames", report.radar_frames},
                     {"provenance", provenance.ToJson()}};
  CreateDirectories(f.out);
  WriteFileAtomic(f.out + "/localization.csv", TrialsCsv(report));
  WriteFileAtomic(f.out + "/localization.json", json.dump(2) + "\n");
  WriteImage(f.out + "/localization_cdf.png", CdfPlot(report, "amcl on radar"));
  if (f.json) {
    std::printf("%s\n", JsonLine(json).c_str());
  } else {
    std::printf("%-28s %8.4f m (median %.4f m)\n", "translation error, mean",
                report.mean_translation_m, report.median_translation_m);
    std::printf("%-28s %8.4f rad (median %.4f rad)\n", "orientation error, mean",
                report.mean_orientation_rad, report.median_orientation_rad);
    std::printf("%-28s %8zu, %d frames each; wrote %s/localization_cdf.png\n", "trials",
                report.trials.size(), f.trials.frames, f.out.c_str());
  }
}

}  // namespace

void AddLocalizeCommand(CLI::App& app, CommandContext& /*context*/) {
  CLI::App* cmd = app.add_subcommand(
      "localize", "Monte Carlo localisation (amcl) on a map from a run's radar: error CDFs");
  auto f = std::make_shared<LocalizeFlags>();
  f->trials.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  cmd->add_option("--map", f->map, "Map to localise on (map_server YAML)")->required();
  cmd->add_option("--run", f->run, "Recording with radar frames, true and odometry poses")
      ->required();
  cmd->add_option("--out", f->out, "Folder for localization.csv, .json and _cdf.png")->required();
  cmd->add_option("--trials", f->trials.trials, "Trials, each from a random start on the route")
      ->check(Above(0))
      ->capture_default_str();
  cmd->add_option("--seed", f->trials.seed, "Seed of the trials' draws")->capture_default_str();
  cmd->add_option("--frames", f->trials.frames,
                  "Radar frames each trial runs; the error is taken at its last")
      ->check(Above(0))
      ->capture_default_str();
  cmd->add_option("--frames-per-scan", f->trials.frames_per_scan,
                  "Radar frames merged (through the odometry) into each scan")
      ->check(Above(0))
      ->capture_default_str();
  cmd->add_flag("--json", f->json, "Print one JSON object");
  AddThreadsFlag(cmd, &f->trials.threads, "Trials run at once (same result)");
  AddAllowIncompleteFlag(cmd, &f->allow_incomplete);
  cmd->callback([f] { RunLocalize(*f); });
}

}  // namespace millimap::tools
