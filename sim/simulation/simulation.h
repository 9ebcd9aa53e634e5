#pragma once
// A simulated run: a trajectory through a scene (robot, hand-held or survey mode), the radar and
// the lidar sampled along it at their own rates, in smoke, written to a Recording. Survey mode
// records the radar's labelled range profiles instead (survey_simulation.h).
//
// Frames are computed in parallel, `threads` at a time, each from its own seed stream
// (Random(seed, stream + frame)), and written in order, so the bytes are the same whatever the
// thread count, and an interrupted run leaves complete frames and a header that says how many
// (RecordingWriter checkpoints). With the same options, RecordingStart::kResume continues such
// a run from its last whole frame into the bytes an uninterrupted run writes.

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <string>

#include "sim/lidar/lidar_config.h"
#include "sim/radar/config/radar_config.h"
#include "sim/radar/radar_simulator.h"
#include "sim/radar/synthesis/range_profile_simulator.h"
#include "sim/recording/recording.h"
#include "sim/recording/recording_writer.h"
#include "sim/recording/sensor_extrinsic.h"
#include "sim/scene/embree/embree_scene.h"
#include "sim/scene/model/construction.h"
#include "sim/smoke/smoke_options.h"
#include "sim/trajectory/trajectory_options.h"

namespace millimap {

class Progress;

struct SimulationOptions {
  std::string scene_path;             // written into the Recording's header
  TrajectoryConfig trajectory;        // mode, route, odometry, hand-held, survey
  bool with_radar = true;
  RadarConfig radar;
  RadarSimulatorOptions radar_simulator;
  RangeProfileOptions range_profiles; // survey mode: the profiles' tracer and spectra
  std::string radar_config_path;      // for the header
  // Radar pose in the body frame: on the robot, 0.1 m ahead and 0.35 m up, just below the lidar,
  // looking forward (milliMap's rig: radar and lidar co-located). Hand-held: at the rig.
  SensorExtrinsic radar_extrinsic =
      SensorExtrinsic::FromNumbers({0.1, 0, 0.35, 0, 0, 0, 1}, "the default radar extrinsic");
  bool with_lidar = true;
  LidarConfig lidar;                  // its `mount` is the lidar's extrinsic
  std::string lidar_config_path;
  SmokeOptions smoke;
  std::string smoke_description = "clear";
  double duration_s = 0;              // s; 0: the whole route (survey: every stop)
  double ground_truth_resolution = 0.05;  // m per cell of the raster the route is planned on
  int threads = 2;                    // frames computed at once, >= 1
  uint64_t seed = 0;
  // kResume: continue the interrupted run in the output folder, made with these options.
  RecordingStart start = RecordingStart::kNew;

  bool IsValid(std::string* error) const;
};

// Where a robot or hand-held run's time went (`simulate --verbose` prints it). Frames are made in
// parallel batches, and each batch is written before the next starts: wall seconds of the
// three phases, and the CPU seconds of each sensor's stages summed over the threads.
struct SimulationTiming {
  double setup_s = 0;    // wall: route, simulators and their tables, before the first frame
  double frames_s = 0;   // wall: the parallel batches
  double writing_s = 0;  // wall: writing the batches (serial), and finishing the Recording
  int threads = 1;
  RadarTiming radar;         // CPU: tracing, signal chain (with the RadarHD image), ghost labels
  double lidar_cpu_s = 0;    // CPU: lidar scans
  double total_s() const { return setup_s + frames_s + writing_s; }
  std::string ToString() const;
};

struct SimulationSummary {
  size_t radar_frames = 0;
  size_t lidar_scans = 0;
  size_t radar_points = 0;
  size_t lidar_points = 0;
  double duration_s = 0;       // simulated time
  double route_length_m = 0;   // driven (up to the cut at the requested duration), m
  double requested_duration_s = 0;     // 0: the whole route
  bool covered_reachable_area = false; // the route ran to its end: all it can reach is covered
  double reachable_area_m2 = 0;        // free area the robot can reach, m^2
  double wall_s = 0;
  SimulationTiming timing;  // robot and hand-held runs
  // Survey mode.
  size_t survey_stops = 0;
  size_t range_profiles = 0;
  std::array<size_t, kNumSemanticClasses> profiles_per_class{};  // by SemanticClass value
  std::string ToString() const;
};

// The header fields every mode shares (scene, seed, smoke, mode, source); no streams.
RecordingHeader SimulationHeader(const SimulationOptions& options);

// Simulates the run into `out_dir` (a new Recording, or the rest of an interrupted one). The
// summary counts the whole run, resumed or not. InputError on bad options, a scene with no
// reachable route, or (kResume) a Recording that another run made. Survey mode: see
// survey_simulation.h.
SimulationSummary RunSimulation(const TriangleMesh& mesh, const EmbreeScene& scene,
                                const ConstructionLibrary& library,
                                const SimulationOptions& options, const std::string& out_dir,
                                Progress* progress = nullptr);

}  // namespace millimap
