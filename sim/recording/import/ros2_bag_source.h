#pragma once
// ROS 2 bags, read by our own code (Debian ships no ROS 2 library): a bag folder (metadata.yaml
// and its split files, read in the order metadata.yaml lists them) or one storage file, in
//   - MCAP (mcap_reader.h), or
//   - SQLite .db3 (sqlite_bag_reader.h),
// with rosbag2's own zstd compression of whole files (compression_mode FILE) or of each
// message (MESSAGE) where metadata.yaml declares it, and messages in CDR (ros2_messages.h).
// Refused with one line naming the file: a folder without metadata.yaml, a storage that is not
// the one asked for, a compression other than zstd, a message encoding other than CDR, and what
// the readers refuse. Per-message errors name the file and offset (MCAP) or row id (SQLite).

#include <memory>
#include <string>

#include "sim/recording/import/ros_bag_source.h"

namespace millimap {

enum class Ros2Storage { kMcap, kSqlite };
const char* ToString(Ros2Storage storage);  // "mcap", "sqlite3"

// Opens `path` (a bag folder or a .mcap / .db3 file) expecting `storage`.
std::unique_ptr<RosBagSource> OpenRos2Bag(const std::string& path, Ros2Storage storage);

}  // namespace millimap
