#pragma once
// `millimap reconstruct` run for another command (stress, report): the reconstruction model
// needs libtorch, which only millimap-models loads (tools/commands/model_forwarding.h), so the
// map is made by that program as a child process and read back.

#include <string>

#include "mapping/recording_mapper.h"
#include "sim/core/ros_map.h"

namespace millimap::tools {

// Runs `millimap-models -q reconstruct --run RUN --model MODEL --poses POSES --out OUT_YAML`
// (`poses`: those the caller builds the maps beside it with) and loads the map it wrote.
// InputError naming --model when this build has no reconstruct command or it rejected the model
// (exit 2); runtime_error when it could not run or failed otherwise.
RosMap ReconstructInChild(const std::string& model, const std::string& run_dir,
                          mapping::PoseSource poses, const std::string& out_yaml);

}  // namespace millimap::tools
