#include "tools/config/lidar_config.h"

#include "tools/config/field_table_yaml.h"
#include "tools/config/mount_config.h"

namespace millimap::config {

LidarConfig ParseLidarConfig(const ConfigNode& root) {
  root.RequireMap();
  LidarConfig c;
  ReadFields(root, LidarConfigFields(), &c, {"mount"});
  if (root.Has("mount")) c.mount = ParseMount(root["mount"]);
  std::string error;
  if (!c.IsValid(&error)) FailAtKey(root, error);
  return c;
}

LidarConfig LoadLidarConfig(const std::string& path) {
  return ParseLidarConfig(ConfigNode::LoadFile(path));
}

}  // namespace millimap::config
