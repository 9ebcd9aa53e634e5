#include "tools/config/mount_config.h"

#include <cmath>

namespace millimap::config {

Eigen::Isometry3d ParseMount(const ConfigNode& node) {
  node.RequireMap();
  node.RejectUnknownKeys({"xyz_m", "rpy_deg"});
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
  const std::vector<double> xyz = node.Get("xyz_m", std::vector<double>{0, 0, 0});
  const std::vector<double> rpy = node.Get("rpy_deg", std::vector<double>{0, 0, 0});
  if (xyz.size() != 3) node["xyz_m"].Fail("expected three numbers [x, y, z] in m");
  if (rpy.size() != 3) node["rpy_deg"].Fail("expected three numbers [roll, pitch, yaw] in deg");
  const double k = M_PI / 180.0;
  // REP-103 fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
  mount.linear() = (Eigen::AngleAxisd(rpy[2] * k, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(rpy[1] * k, Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(rpy[0] * k, Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
  mount.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  return mount;
}

}  // namespace millimap::config
