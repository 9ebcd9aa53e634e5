#pragma once
// Localisation trials on a run's radar frames: how well amcl (amcl_filter.h) finds the robot on
// a map from the radar alone, as milliMap evaluates localisation on its reconstructed maps.
//
// Trial k (its draws from Random(seed, k), so trials run in parallel with the same result):
//  1. a start frame drawn uniformly among the radar frames that leave `frames` frames to run;
//  2. the stated initial belief: a Gaussian of standard deviations initial_sigma (amcl's
//     default initial covariance: 0.5 m, 0.5 m, pi/12 rad), centred on the true body pose
//     plus one draw from that same Gaussian (the belief is wrong by a typical amount);
//  3. every radar frame from there, turned into a scan (radar_scan.h; with frames_per_scan > 1
//     the points of the latest frames, brought into the newest one by the odometry), with the
//     odometry's body pose at its time, fed to the filter;
//  4. the error at the stated point: the filter's estimate against the true body pose at the
//     trial's last frame (translation, m, and |heading difference|, rad).

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "mapping/localization/amcl_filter.h"
#include "mapping/localization/likelihood_field.h"
#include "mapping/localization/radar_scan.h"
#include "sim/recording/recording_reader.h"

namespace millimap::mapping {

struct LocalizationTrialOptions {
  int trials = 50;
  uint64_t seed = 0;
  int frames = 300;  // radar frames a trial runs (10 s at the AWR1443 profile's 30 Hz)
  int frames_per_scan = 1;
  // amcl's initial_cov_xx, initial_cov_yy (0.25 m^2) and initial_cov_aa ((pi/12)^2), as sigmas.
  Eigen::Vector3d initial_sigma{0.5, 0.5, 3.14159265358979323846 / 12};
  // amcl's defaults but for odom_alpha1..4, calibrated to 0.02 (amcl's 0.2 is ten times
  // that): the simulator's wheel odometry (UMBmark's calibrated LabMate) errs by 0.0008 rad
  // and 0.1 mm rms per 0.2 m filter update on small_house and willow-full, where 0.2 assumes
  // 0.13 rad and 0.09 m, so the filter lost ~8 degrees of heading at every update and its set
  // stayed at max_particles. 0.02 (still 50 times the measured error) is where the mean error
  // stopped falling on a calibration floor apart from the plans it is reported on (an office
  // of `scene generate --seed 7`, run seed 3, 50 trials: truth map 0.51 m / 0.16 rad at 0.2,
  // 0.22 m / 0.033 rad at 0.02, 0.22 m / 0.029 rad at 0.01). A hand-held run's PDR errs more
  // (0.17 rad rms per update) and still localised better at 0.02 (small_house truth map, 50
  // trials: 0.125 m against 0.25 m). `localize --odom-alpha` sets them.
  AmclOptions amcl = [] {
    AmclOptions o;
    o.motion = {0.02, 0.02, 0.02, 0.02};
    return o;
  }();  // its sensor_in_body is replaced by the run's radar extrinsic
  RadarScanOptions scan;
  int threads = 1;

  bool IsValid(std::string* error) const;  // error names the field
};

struct LocalizationTrial {
  size_t start_frame = 0;
  size_t end_frame = 0;  // the frame the error is taken at
  double start_time = 0;  // s
  Pose2 initial_belief;   // the belief's mean
  Pose2 truth;            // at end_frame
  Pose2 estimate;
  double initial_error_m = 0;
  double translation_error_m = 0;
  double orientation_error_rad = 0;
  int updates = 0;          // filter updates
  size_t particles = 0;     // at the end
  double mean_returns = 0;  // scan beams with a return, per frame
};

struct LocalizationReport {
  std::vector<LocalizationTrial> trials;
  double mean_translation_m = 0, median_translation_m = 0;
  double mean_orientation_rad = 0, median_orientation_rad = 0;
  size_t radar_frames = 0;  // usable frames of the run (with both poses)
  std::string ToString() const;
};

// Throws InputError naming the run when it has no radar frames, no true or no odometry poses,
// or fewer usable frames than `frames`.
LocalizationReport RunLocalizationTrials(const LikelihoodField& field, const RecordingReader& run,
                                         const LocalizationTrialOptions& options);

}  // namespace millimap::mapping
