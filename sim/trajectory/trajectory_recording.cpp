#include "sim/trajectory/trajectory_recording.h"

namespace millimap {

void AddTrajectoryPoses(const Trajectory& truth, const Trajectory& odom, double rate_hz,
                        RecordingWriter* writer) {
  for (const PoseStamped& pose : truth.Sample(rate_hz)) {
    writer->AddTruthPose(pose);
    if (!odom.empty()) writer->AddOdomPose(odom.PoseAt(pose.t));
  }
}

}  // namespace millimap
