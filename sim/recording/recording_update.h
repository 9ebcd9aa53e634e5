#pragma once
// Changes to a finished Recording that leave its frames alone: the odometry poses, replaced by
// an estimate computed afterwards (e.g. radar ego-motion for a recording with no odometry), and
// the IMU samples.

#include <string>
#include <vector>

#include "sim/recording/recording.h"

namespace millimap {

// Rewrites <dir>/poses_odom.txt with `poses` (non-decreasing times) and the header's count,
// keeping the header's `complete` flag. The header is first rewritten as incomplete, then the
// pose file, then the header with the new count, each atomically: an interruption leaves a
// recording that reads as incomplete, never one whose header counts more poses than the file
// holds. InputError when `dir` is not a Recording or the times go back.
void ReplaceOdomPoses(const std::string& dir, const std::vector<PoseStamped>& poses);

// The same for imu.txt (an IMU logged apart from the radar, e.g. beside a TI UART capture):
// writes `samples` (non-decreasing times; none removes the IMU) and the header's count.
void ReplaceImuSamples(const std::string& dir, const std::vector<ImuSample>& samples);

}  // namespace millimap
