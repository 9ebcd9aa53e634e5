#include "sim/recording/import/ros_messages.h"

namespace millimap {

std::string NormaliseRosType(const std::string& type) {
  std::string out = type;
  const size_t msg = out.find("/msg/");
  if (msg != std::string::npos) out.erase(msg, 4);  // "pkg/msg/Type" -> "pkg/Type"
  if (out == kTfMessageTypeRos1Legacy) out = kTfMessageType;
  return out;
}

bool IsReadableRosType(const std::string& type) {
  for (const char* known :
       {kPointCloud2Type, kLaserScanType, kOdometryType, kImuType, kTfMessageType}) {
    if (type == known) return true;
  }
  return false;
}

}  // namespace millimap
