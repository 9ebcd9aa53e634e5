#pragma once
// The trajectory config (configs/trajectory/default.yaml): which motion mode a run uses and the
// options of each mode, parsed and validated into the library structs. Every error names the
// file, line and key.

#include <string>

#include "sim/core/config_node.h"
#include "sim/trajectory/trajectory_options.h"

namespace millimap::config {

using millimap::TrajectoryConfig;

// Parses a trajectory config; absent keys keep the defaults of the structs.
TrajectoryConfig LoadTrajectoryConfig(const std::string& path);
// Parses one already loaded (root of the document).
TrajectoryConfig ParseTrajectoryConfig(const ConfigNode& root);

}  // namespace millimap::config
