#pragma once
// Where the bundled configs and scenes are found: $MILLIMAP_DATA_DIR if set, else the source
// tree this binary was built from.

#include <string>

namespace millimap::config {

// The folder that holds configs/ and scenes/.
std::string DataDir();

// DataDir() + "/configs/" + relative, e.g. BundledConfig("radar/awr1443.yaml").
std::string BundledConfig(const std::string& relative);

}  // namespace millimap::config
