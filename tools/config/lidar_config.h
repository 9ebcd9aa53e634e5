#pragma once
// Lidar sensor configs (configs/lidar/*.yaml) into LidarConfig.

#include <string>

#include "sim/core/config_node.h"
#include "sim/lidar/lidar_config.h"

namespace millimap::config {

// Parses a lidar config file; errors name the file, line and key. Absent keys keep the
// LidarConfig defaults (the VLP-16).
LidarConfig LoadLidarConfig(const std::string& path);
LidarConfig ParseLidarConfig(const ConfigNode& root);

}  // namespace millimap::config
