#pragma once
// A sensor's `mount` section (its pose in the body frame, REP-103), shared by the radar and
// lidar configs:
//   mount:
//     xyz_m: [0.1, 0.0, 0.35]   # m
//     rpy_deg: [0, 0, 0]        # deg, roll, pitch, yaw (fixed axes, R = Rz Ry Rx)

#include <Eigen/Geometry>

#include "sim/core/config_node.h"

namespace millimap::config {

// Errors name the file, line and key.
Eigen::Isometry3d ParseMount(const ConfigNode& node);

}  // namespace millimap::config
