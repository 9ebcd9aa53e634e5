#pragma once
// How the pipeline reconstructs a run's radar map (`stress --model`, `report --model`) without
// linking libtorch itself: the caller passes the reconstruction, e.g. `millimap reconstruct` run
// as a child process (tools/commands/reconstruct_child.h), or a test's stand-in.

#include <functional>
#include <string>

#include "mapping/recording_mapper.h"
#include "sim/core/ros_map.h"

namespace millimap::pipeline {

// The map of the Recording at `run_dir` reconstructed by the model folder `model`, mapped with
// `poses`, also written to `out_yaml` (a ROS map YAML with its image beside it).
using MapReconstructor =
    std::function<RosMap(const std::string& model, const std::string& run_dir,
                         mapping::PoseSource poses, const std::string& out_yaml)>;

}  // namespace millimap::pipeline
