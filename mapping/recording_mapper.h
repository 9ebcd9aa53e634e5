#pragma once
// An occupancy grid from a Recording (sim/recording/recording.h): the frames of one sensor
// stream, each placed at the pose of the body at the frame's time, through the stream's
// extrinsic (sensor in body), inserted into an OccupancyGrid.
//
// - Radar: every detected point is a hit (ghosts included: a real radar cannot tell them),
//   points beyond the sensing radius dropped (milliMap: 6 m, Lu et al. 2020); no height
//   slice by default (a single-chip radar's elevation is coarse); the inverse sensor model
//   learnt against the lidar (RadarOccupancyModel).
// - Lidar: the points inside a horizontal height slice of the world frame are hits; the rays
//   to them clear free space.
// Poses are the ground truth or the drifting odometry (the user's choice). A frame's pose is
// interpolated between the two poses around its time (position linearly, orientation by
// slerp); frames outside the poses' time span are skipped and counted.
//
// The sensor's trajectory (world x, y of the sensor at every inserted frame) comes with the
// grid, for the trajectory channel of training patches (mapping/patches.h).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "mapping/occupancy_grid.h"
#include "sim/recording/recording.h"
#include "sim/recording/recording_reader.h"

namespace millimap {
class Progress;
}

namespace millimap::mapping {

enum class MapSensor { kRadar, kLidar };
enum class PoseSource { kOdometry, kTruth };

const char* ToString(MapSensor sensor);    // "radar", "lidar"
const char* ToString(PoseSource source);   // "odom", "truth"
// Parses "radar"/"lidar" and "odom"/"truth"; InputError naming `where` otherwise.
MapSensor ParseMapSensor(const std::string& text, const std::string& where);
PoseSource ParsePoseSource(const std::string& text, const std::string& where);

// The radar map's inverse sensor model: OctoMap's clamps and threshold with prob_hit and
// prob_miss learnt by `millimap radar fit-occupancy` (mapping/inverse_model_fit.h).
OccupancyModel RadarOccupancyModel();

struct RecordingMapOptions {
  MapSensor sensor = MapSensor::kLidar;   // which stream to map
  PoseSource poses = PoseSource::kOdometry;  // odometry (what a robot knows) or ground truth
  double resolution = 0.1;                // m per cell (milliMap: 0.1 m, Lu et al. 2020)
  double radar_sensing_radius = 6.0;      // m; radar points farther are dropped (milliMap)
  double radar_z_min = -std::numeric_limits<double>::infinity();  // m, world-frame radar slice
  double radar_z_max = std::numeric_limits<double>::infinity();   // m
  double lidar_z_min = 0.2;               // m, world-frame lidar slice, above the floor slab
  double lidar_z_max = 1.8;               // m, below lintels and the ceiling
  double lidar_max_range = 30.0;          // m; longer lidar rays only clear free space
  // The inverse sensor models. The lidar keeps OctoMap's (tuned on laser scans); the radar's is
  // learnt against the lidar (RadarOccupancyModel).
  OccupancyModel radar_model = RadarOccupancyModel();
  OccupancyModel lidar_model;
  // s; a frame more than this outside the poses' time span is skipped (within it, the first or
  // last pose is used).
  double pose_time_tolerance_s = 0.05;

  bool IsValid(std::string* error) const;  // error names the key
  std::string ToString() const;
};

struct RecordingMap {
  OccupancyGrid grid;
  std::vector<Eigen::Vector2d> trajectory;  // world x, y of the sensor per inserted frame, m
  size_t frames_inserted = 0;
  size_t frames_skipped = 0;  // outside the poses' time span
  std::string ToString() const;
};

// The body pose at time `t` from `poses` (sorted by time): linear in position, slerp in
// orientation between the two poses around `t`; the end pose within `tolerance` s beyond the
// ends. Returns false when `t` lies farther outside or `poses` is empty.
bool InterpolatePose(const std::vector<PoseStamped>& poses, double t, double tolerance,
                     Eigen::Isometry3d* pose);

// Maps the chosen stream of `reader`. Throws InputError naming the recording directory when the
// stream is absent or has no frames, when the chosen poses are missing, or when no frame falls
// inside the poses' time span. `progress`, when given, advances once per frame.
RecordingMap MapRecording(const RecordingReader& reader, const RecordingMapOptions& options,
                          Progress* progress = nullptr);

}  // namespace millimap::mapping
