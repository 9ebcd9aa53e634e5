#pragma once
// Where a run's sensor was at each of its frames, as planar poses: the body pose interpolated at
// the frame's time (mapping/recording_mapper.h: InterpolatePose) composed with the stream's
// extrinsic, projected onto the floor (x, y and the heading of the sensor's x axis about +z).
// The observed region (mapping/visible_truth.h) and the localisation trials
// (mapping/localization_trials.h) both start from it.

#include <cstddef>
#include <string>
#include <vector>

#include "mapping/recording_mapper.h"
#include "sim/recording/recording_reader.h"

namespace millimap::mapping {

// A pose on the floor: position and heading of a body or sensor.
struct Pose2 {
  double x = 0;    // m, world frame
  double y = 0;    // m
  double yaw = 0;  // rad, heading of the x axis about +z (REP-103)
};

struct SensorTrackEntry {
  size_t frame = 0;  // index of the frame in its stream
  double time = 0;   // s
  Pose2 pose;
};

// The planar pose of `sensor`'s frames under `poses` (ground truth or odometry). Frames outside
// the poses' time span (by more than `tolerance_s`) are left out. Throws InputError naming the
// run (its recording.yaml) when the stream is absent or empty, when the chosen poses are missing,
// or when no frame lies within their time span.
std::vector<SensorTrackEntry> SensorTrack(const RecordingReader& run, MapSensor sensor,
                                          PoseSource poses, double tolerance_s = 0.05);

// The poses alone.
std::vector<Pose2> PosesOf(const std::vector<SensorTrackEntry>& track);

// Throws InputError naming the run when it lacks `sensor`'s stream or the chosen poses: the
// check SensorTrack makes, for commands that want to fail before doing any work.
void RequireSensorAndPoses(const RecordingReader& run, MapSensor sensor, PoseSource poses);

// The heading (rad, about +z) of the x axis of a 3-D pose.
double PlanarYaw(const Eigen::Isometry3d& pose);

}  // namespace millimap::mapping
