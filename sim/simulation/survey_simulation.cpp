#include "sim/simulation/survey_simulation.h"

#include <algorithm>
#include <chrono>
#include <vector>

#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/core/parallel_for.h"
#include "sim/core/progress.h"
#include "sim/radar/synthesis/survey_profiles.h"
#include "sim/recording/range_profile_unit.h"
#include "sim/recording/recording_writer.h"
#include "sim/recording/survey_stops.h"
#include "sim/scene/truth/ground_truth.h"
#include "sim/simulation/simulation_internal.h"
#include "sim/trajectory/survey_targets.h"
#include "sim/trajectory/trajectory_recording.h"
#include "sim/trajectory/wheel_odometry.h"

namespace millimap {
namespace {

using simulation_internal::CutToDuration;
using simulation_internal::FrameSeed;
using simulation_internal::kFramesPerBatch;
using simulation_internal::kOdometryStream;
using simulation_internal::kProfileStream;

// The stops whose dwell ends by start + duration_s (all when duration_s <= 0), and the
// trajectory cut there.
SurveyRun CutSurvey(SurveyRun run, double duration_s) {
  if (!(duration_s > 0)) return run;
  const double end = run.trajectory.start_time() + duration_s;
  run.stops.erase(std::remove_if(run.stops.begin(), run.stops.end(),
                                 [end](const SurveyStop& s) { return s.dwell_end > end; }),
                  run.stops.end());
  run.trajectory = CutToDuration(run.trajectory, duration_s);
  return run;
}

}  // namespace

SimulationSummary RunSurveySimulation(const EmbreeScene& scene, const ConstructionLibrary& library,
                                      const SimulationOptions& options, const std::string& out_dir,
                                      Progress* progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  RequireInput(options.with_radar, "--no-radar",
               "survey mode records the radar's range profiles and needs the radar");
  RequireInput(options.smoke.kind == SmokeOptions::Kind::kClear, "--smoke",
               "survey mode simulates range profiles in clear air only; expected clear");
  const TrajectoryConfig& config = options.trajectory;
  std::string error;
  RequireInput(options.range_profiles.IsValid(&error), "range profile options", error);

  GroundTruthOptions raster;
  raster.resolution = options.ground_truth_resolution;
  const RosMap map = RasteriseGroundTruth(scene.mesh(), raster).occupancy;
  const double sensor_height =
      config.survey.route.body_height_m + options.radar_extrinsic.translation().z();
  const SurveyTargetSet targets = SelectSurveyTargets(scene, map, config.survey,
                                                      config.survey_targets, sensor_height,
                                                      options.seed);
  RequireInput(!targets.targets.empty(), options.scene_path,
               "no surface of the survey classes can be reached for a stop (" +
                   targets.ToString() + ")");
  MM_LOG_INFO("{}: {}", options.scene_path, targets.ToString());
  const SurveyRun run = CutSurvey(
      PlanSurvey(map, targets.start, targets.targets, config.survey, options.seed),
      options.duration_s);
  const Trajectory odom =
      SimulateWheelOdometry(run.trajectory, config.odometry, options.seed ^ kOdometryStream);

  const RangeProfileSimulator simulator(scene, library, options.radar, options.range_profiles);
  SurveyProfileOptions profile_options;
  profile_options.rate_hz = config.survey_profile_rate_hz;
  profile_options.body_T_sensor =
      ToIsometry(SensorPose(PoseStamped{}, options.radar_extrinsic));
  const std::vector<SurveyProfileSlot> slots = SurveyProfileSlots(run, profile_options);
  const uint64_t profile_seed = FrameSeed(options.seed, kProfileStream, 0);

  RecordingHeader header = SimulationHeader(options);
  header.profiles.present = true;
  header.profiles.sensor = options.radar.sensor;
  header.profiles.config = options.radar_config_path;
  header.profiles.rate_hz = profile_options.rate_hz;
  header.profiles.extrinsic = options.radar_extrinsic;
  header.profiles.unit = kRangeProfileUnit;
  header.profiles.bin_size_m = simulator.range_bin_m();
  RecordingWriter writer(out_dir, header, {}, options.start);
  std::vector<SurveyStopRecord> stops;
  for (const SurveyStop& stop : run.stops) {
    stops.push_back(
        {stop.label, targets.targets[stop.target].construction, stop.dwell_start, stop.dwell_end});
  }
  WriteFileAtomic(out_dir + "/" + kSurveyStopsFile, FormatSurveyStops(stops));
  AddTrajectoryPoses(run.trajectory, odom, config.pose_rate_hz, &writer);
  writer.Checkpoint();

  SimulationSummary summary;
  summary.duration_s = run.trajectory.duration();
  summary.route_length_m = run.trajectory.Length();
  summary.survey_stops = run.stops.size();
  const size_t batch = kFramesPerBatch * static_cast<size_t>(options.threads);
  std::vector<RangeProfile> out;
  const size_t done = writer.frames().profiles;  // resumed: the profiles written before
  RequireInput(done <= slots.size(), out_dir, "holds more range profiles than this survey makes");
  for (const IndexEntry& e : writer.profile_index()) {
    ++summary.profiles_per_class[static_cast<size_t>(e.label)];
  }
  summary.range_profiles = done;
  for (size_t begin = done; begin < slots.size(); begin += batch) {
    const size_t end = std::min(slots.size(), begin + batch);
    out.assign(end - begin, {});
    ParallelFor(begin, end, options.threads, [&](size_t i) {
      out[i - begin] = SimulateSurveyProfile(simulator, run, slots[i], i, profile_seed,
                                             profile_options);
      if (progress != nullptr) progress->Advance();
    });
    for (const RangeProfile& profile : out) {
      writer.WriteProfile(profile);
      ++summary.profiles_per_class[static_cast<size_t>(profile.label)];
    }
    summary.range_profiles += out.size();
  }
  writer.Finish();
  summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return summary;
}

}  // namespace millimap
