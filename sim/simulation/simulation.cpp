#include "sim/simulation/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <sstream>

#include "sim/core/error.h"
#include "sim/core/parallel_for.h"
#include "sim/core/progress.h"
#include "sim/core/thread_cpu_time.h"
#include "sim/lidar/lidar_scan.h"
#include "sim/recording/recording_writer.h"
#include "sim/scene/truth/ground_truth.h"
#include "sim/simulation/simulation_internal.h"
#include "sim/simulation/survey_simulation.h"
#include "sim/smoke/smoke_field.h"
#include "sim/trajectory/trajectory_recording.h"

namespace millimap {
namespace {

using simulation_internal::CutToDuration;
using simulation_internal::FrameSeed;
using simulation_internal::kFramesPerBatch;
using simulation_internal::kLidarStream;
using simulation_internal::kOdometryStream;
using simulation_internal::kRadarStream;

struct Route {
  Trajectory truth;
  Trajectory odom;  // wheel odometry or pedestrian dead reckoning
  CoverageRoute plan;
};

Route PlanRoute(const TriangleMesh& mesh, const SimulationOptions& options) {
  GroundTruthOptions raster;
  raster.resolution = options.ground_truth_resolution;
  const RosMap map = RasteriseGroundTruth(mesh, raster).occupancy;
  const TrajectoryConfig& config = options.trajectory;
  Route route;
  if (config.mode == "robot") {
    route.plan = PlanCoverageRoute(map, config.robot);
    route.truth = route.plan.trajectory;
    route.odom =
        SimulateWheelOdometry(route.truth, config.odometry, options.seed ^ kOdometryStream);
  } else if (config.mode == "handheld") {
    HandheldRun run = SimulateHandheld(map, config.handheld, options.seed);
    route.truth = std::move(run.truth);
    route.odom = std::move(run.pdr);
    route.plan = std::move(run.route);
  } else {
    ThrowInputError("--mode", "'" + config.mode + "': expected robot, handheld or survey");
  }
  route.truth = CutToDuration(route.truth, options.duration_s);
  return route;
}

// Sensor pose and world velocity at t (central difference over 10 ms).
Eigen::Isometry3d SensorAt(const Trajectory& truth, const SensorExtrinsic& extrinsic, double t) {
  return ToIsometry(SensorPose(truth.PoseAt(t), extrinsic));
}

Eigen::Vector3d VelocityAt(const Trajectory& truth, const SensorExtrinsic& extrinsic, double t) {
  const double dt = 0.01;
  return (SensorAt(truth, extrinsic, t + dt).translation() -
          SensorAt(truth, extrinsic, t - dt).translation()) /
         (2 * dt);
}

std::vector<double> FrameTimes(double start, double end, double rate_hz) {
  std::vector<double> times;
  for (size_t k = 0;; ++k) {
    const double t = start + static_cast<double>(k) / rate_hz;
    if (t > end) break;
    times.push_back(t);
  }
  return times;
}

}  // namespace

bool SimulationOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (!with_radar && !with_lidar) return fail("no sensor: enable the radar or the lidar");
  if (with_radar && !radar.IsValid(error)) return false;
  if (with_radar && !radar_simulator.IsValid(error)) return false;
  if (with_lidar && !lidar.IsValid(error)) return false;
  if (!smoke.IsValid(error)) return false;
  if (!(duration_s >= 0)) return fail("duration: expected >= 0 s");
  if (!(ground_truth_resolution > 0)) return fail("ground_truth_resolution: expected > 0");
  if (threads < 1) return fail("threads: expected >= 1");
  return true;
}

RecordingHeader SimulationHeader(const SimulationOptions& options) {
  RecordingHeader header;
  header.scene = options.scene_path;
  header.seed = options.seed;
  header.smoke_extinction_per_m =
      options.smoke.kind == SmokeOptions::Kind::kUniform ? options.smoke.uniform.Extinction() : 0;
  header.smoke = options.smoke_description;
  header.mode = options.trajectory.mode;
  header.source = "millimap simulate";
  return header;
}

std::string SimulationSummary::ToString() const {
  std::ostringstream s;
  if (survey_stops > 0 || range_profiles > 0) {
    s << survey_stops << " survey stops, " << range_profiles << " range profiles (";
    for (int c = 0; c < kNumSemanticClasses; ++c) {
      s << (c > 0 ? ", " : "") << millimap::ToString(static_cast<SemanticClass>(c)) << " "
        << profiles_per_class[static_cast<size_t>(c)];
    }
    s << ")";
  } else {
    s << radar_frames << " radar frames (" << radar_points << " points), " << lidar_scans
      << " lidar scans (" << lidar_points << " points)";
  }
  s << " over " << duration_s << " s and " << route_length_m << " m driven";
  if (covered_reachable_area) {
    s << " (the whole reachable area, " << reachable_area_m2 << " m^2, covered";
    if (requested_duration_s > 0) s << " before the requested " << requested_duration_s << " s";
    s << ")";
  }
  s << ", in " << wall_s << " s";
  return s.str();
}

std::string SimulationTiming::ToString() const {
  const double total = total_s();
  auto share = [total](double s) {
    std::ostringstream p;
    p << s << " s (" << std::round(total > 0 ? 100 * s / total : 0) << " %)";
    return p.str();
  };
  std::ostringstream s;
  s << "time: setup " << share(setup_s) << ", frames " << share(frames_s) << " on " << threads
    << " threads, writing " << share(writing_s) << "; CPU s in the frames: radar tracing "
    << radar.tracing_s << ", radar signal " << radar.signal.total_s() << " (noise "
    << radar.signal.noise_s << ", its FFTs " << radar.signal.noise_fft_s << ", paths "
    << radar.signal.paths_s << ", detection " << radar.signal.detection_s << ", image "
    << radar.signal.image_s << "), ghost labels " << radar.labelling_s << ", lidar " << lidar_cpu_s;
  return s.str();
}

SimulationSummary RunSimulation(const TriangleMesh& mesh, const EmbreeScene& scene,
                                const ConstructionLibrary& library,
                                const SimulationOptions& options, const std::string& out_dir,
                                Progress* progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  std::string error;
  if (!options.IsValid(&error)) ThrowInputError("simulate", error);
  if (options.trajectory.mode == "survey") {
    return RunSurveySimulation(scene, library, options, out_dir, progress);
  }
  const Route route = PlanRoute(mesh, options);
  const Trajectory& truth = route.truth;
  if (truth.empty()) ThrowInputError(options.scene_path, "no route could be planned");

  RecordingHeader header = SimulationHeader(options);
  const double radar_rate = 1000.0 / options.radar.frame.period_ms;
  if (options.with_radar) {
    header.radar.present = true;
    header.radar.sensor = options.radar.sensor;
    header.radar.config = options.radar_config_path;
    header.radar.rate_hz = radar_rate;
    header.radar.extrinsic = options.radar_extrinsic;
    if (options.radar.range_azimuth_image.enabled) {
      StreamInfo& images = header.radar_images;
      images.present = true;
      images.sensor = header.radar.sensor + ", RadarHD range-azimuth image";
      images.config = header.radar.config;
      images.rate_hz = radar_rate;
      images.extrinsic = options.radar_extrinsic;
      images.rows = options.radar.range_azimuth_image.rows;
      images.columns = options.radar.range_azimuth_image.columns;
    }
  }
  const SensorExtrinsic lidar_extrinsic = SensorExtrinsic::FromIsometry(options.lidar.mount);
  if (options.with_lidar) {
    header.lidar.present = true;
    header.lidar.sensor = options.lidar.sensor;
    header.lidar.config = options.lidar_config_path;
    header.lidar.rate_hz = options.lidar.rotation_hz;
    header.lidar.extrinsic = lidar_extrinsic;
  }
  RecordingWriter writer(out_dir, header, {}, options.start);
  // Radar frames and their images are written in step: a resumed run restarts both at the
  // frame the two have.
  FrameCounts done = writer.frames();
  if (header.radar_images.present) {
    done.radar = done.radar_images = std::min(done.radar, done.radar_images);
  }
  writer.KeepFrames(done);
  AddTrajectoryPoses(truth, route.odom, options.trajectory.pose_rate_hz, &writer);
  writer.Checkpoint();

  const std::vector<double> radar_times =
      options.with_radar ? FrameTimes(truth.start_time(), truth.end_time(), radar_rate)
                         : std::vector<double>{};
  const std::vector<double> lidar_times =
      options.with_lidar
          ? FrameTimes(truth.start_time(), truth.end_time(), options.lidar.rotation_hz)
          : std::vector<double>{};
  // The smoke acts on both sensors through their own physics (radar: Rayleigh attenuation).
  const std::unique_ptr<SmokeField> smoke = CreateSmokeField(options.smoke);
  std::unique_ptr<RadarSimulator> radar;
  if (options.with_radar) {
    radar = std::make_unique<RadarSimulator>(scene, library, options.radar, options.radar_simulator,
                                             options.threads);
    radar->SetSmoke(smoke.get());
  }
  std::unique_ptr<LidarSimulator> lidar;
  if (options.with_lidar) {
    lidar =
        std::make_unique<LidarSimulator>(options.lidar, scene, LidarSurfacesForMesh(mesh, library));
  }

  SimulationSummary summary;
  summary.duration_s = truth.duration();
  summary.route_length_m = truth.Length();  // driven: the route up to the cut at --duration
  summary.requested_duration_s = options.duration_s;
  summary.reachable_area_m2 = route.plan.reachable_area_m2;
  // Not cut short: the route ran to its end, which covers every candidate it can reach.
  summary.covered_reachable_area = route.plan.covered == route.plan.candidates &&
                                   truth.end_time() >= route.plan.trajectory.end_time() - 1e-9;
  SimulationTiming& timing = summary.timing;
  timing.threads = options.threads;
  std::mutex timing_mutex;
  auto seconds_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  timing.setup_s = seconds_since(wall_start);
  const size_t batch = kFramesPerBatch * static_cast<size_t>(options.threads);
  // Radar and lidar frames go through the same batches, interleaved by time.
  std::vector<RadarFrame> radar_out;
  std::vector<RadarImage> image_out;  // with the radar_images stream
  std::vector<LidarScan> lidar_out;
  RequireInput(done.radar <= radar_times.size() && done.lidar <= lidar_times.size(), out_dir,
               "holds more frames than this run makes: made with other options");
  size_t next_radar = done.radar, next_lidar = done.lidar;
  summary.radar_frames = done.radar;
  summary.lidar_scans = done.lidar;
  for (const IndexEntry& e : writer.radar_index()) summary.radar_points += e.records;
  for (const IndexEntry& e : writer.lidar_index()) summary.lidar_points += e.records;
  while (next_radar < radar_times.size() || next_lidar < lidar_times.size()) {
    const double horizon =
        std::min(next_radar < radar_times.size()
                     ? radar_times[std::min(next_radar + batch, radar_times.size()) - 1]
                     : 1e300,
                 next_lidar < lidar_times.size()
                     ? lidar_times[std::min(next_lidar + batch, lidar_times.size()) - 1]
                     : 1e300);
    size_t radar_end = next_radar, lidar_end = next_lidar;
    while (radar_end < radar_times.size() && radar_times[radar_end] <= horizon) ++radar_end;
    while (lidar_end < lidar_times.size() && lidar_times[lidar_end] <= horizon) ++lidar_end;
    const size_t n_radar = radar_end - next_radar, n_lidar = lidar_end - next_lidar;
    radar_out.assign(n_radar, {});
    image_out.assign(n_radar, {});
    lidar_out.assign(n_lidar, {});
    const auto frames_start = std::chrono::steady_clock::now();
    ParallelFor(0, n_radar + n_lidar, options.threads, [&](size_t job) {
      if (job < n_radar) {
        const size_t k = next_radar + job;
        const double t = radar_times[k];
        RadarTiming frame_timing;
        RadarDetections detections =
            radar->Simulate(SensorAt(truth, options.radar_extrinsic, t),
                            VelocityAt(truth, options.radar_extrinsic, t),
                            FrameSeed(options.seed, kRadarStream, k), &frame_timing, t);
        radar_out[job] = detections.ToFrame(t);
        image_out[job] = std::move(detections.range_azimuth_image);
        const std::lock_guard<std::mutex> lock(timing_mutex);
        timing.radar += frame_timing;
      } else {
        const size_t k = next_lidar + job - n_radar;
        const double t = lidar_times[k];
        const double cpu_start = ThreadCpuSeconds();
        lidar_out[job - n_radar] = lidar->Scan(SensorAt(truth, lidar_extrinsic, t), *smoke, t,
                                               FrameSeed(options.seed, kLidarStream, k));
        const double cpu_s = ThreadCpuSeconds() - cpu_start;
        const std::lock_guard<std::mutex> lock(timing_mutex);
        timing.lidar_cpu_s += cpu_s;
      }
      if (progress != nullptr) progress->Advance();
    });
    const auto writing_start = std::chrono::steady_clock::now();
    timing.frames_s += seconds_since(frames_start);
    for (size_t j = 0; j < n_radar; ++j) {
      writer.WriteRadar(radar_out[j]);
      if (header.radar_images.present) writer.WriteRadarImage(image_out[j]);
      summary.radar_points += radar_out[j].points.size();
    }
    for (const LidarScan& s : lidar_out) {
      writer.WriteLidar(s);
      summary.lidar_points += s.points.size();
    }
    summary.radar_frames += n_radar;
    summary.lidar_scans += n_lidar;
    next_radar = radar_end;
    next_lidar = lidar_end;
    timing.writing_s += seconds_since(writing_start);
  }
  const auto finish_start = std::chrono::steady_clock::now();
  writer.Finish();
  timing.writing_s += seconds_since(finish_start);
  summary.wall_s = seconds_since(wall_start);
  return summary;
}

}  // namespace millimap
