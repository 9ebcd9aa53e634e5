#pragma once
// Trajectories into a Recording: ground truth and odometry sampled at one rate, written to
// poses_truth.txt and poses_odom.txt (same times in both; odometry clamps outside its span).

#include "sim/recording/recording_writer.h"
#include "sim/trajectory/trajectory.h"

namespace millimap {

// Adds truth and odom poses every 1/rate_hz s over the truth's time span. `odom` may be empty
// (then no odometry poses are written).
void AddTrajectoryPoses(const Trajectory& truth, const Trajectory& odom, double rate_hz,
                        RecordingWriter* writer);

}  // namespace millimap
