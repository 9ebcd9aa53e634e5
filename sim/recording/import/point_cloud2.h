#pragma once
// sensor_msgs/PointCloud2 into the Recording's radar and lidar points. A cloud's fields are
// found by name and read whatever their datatype (INT8 .. FLOAT64) and byte order; only the
// first element of a field with count > 1 is read. Points with a non-finite x, y or z are
// dropped (organised clouds mark missing returns so). Coordinates are taken as they are: ROS
// clouds are in their frame_id with REP-103 axes (ti_mmwave_rospkg already remaps TI's
// x-right / y-forward sensor axes to x-forward / y-left before publishing).
//
// Radar: x, y, z (required), velocity (m/s, radial, + away: TI's sign, kept by the driver) and
// intensity, which ti_mmwave_rospkg fills with the SNR in dB from SDK 3.x side info but with
// 10 log10(peak value + 1) from SDK 2.x, which is not an SNR. Only `intensity_is_snr_db` makes it
// the Recording's snr_db; otherwise it is not imported.
// Lidar: x, y, z (required), intensity (times `intensity_scale`, clamped to the Recording's
// 0..1) and ring (laser channel) when present.

#include <string>
#include <vector>

#include "sim/recording/import/ros_messages.h"
#include "sim/recording/recording.h"

namespace millimap {

// Which of the optional fields a cloud carries.
struct CloudFieldsPresent {
  bool velocity = false;
  bool intensity = false;
  bool ring = false;
};
CloudFieldsPresent FindCloudFields(const RosPointCloud2& cloud);

struct RadarCloudOptions {
  bool intensity_is_snr_db = false;  // the intensity field holds the SNR in dB (SDK 3.x driver)
};

struct LidarCloudOptions {
  // Velodyne's intensity is its calibrated reflectivity, one byte 0..255 (Velodyne VLP-16 User
  // Manual, "Calibrated Reflectivity"); the Recording's is 0..1.
  double intensity_scale = 1.0 / 255.0;
  bool IsValid(std::string* error) const;
};

// InputError naming `where` (file and message) for a cloud whose sizes disagree (data shorter
// than height * row_step, a field outside point_step, an unknown datatype) or that lacks x, y or
// z.
std::vector<RadarPoint> RadarPointsFromCloud(const RosPointCloud2& cloud,
                                             const RadarCloudOptions& options,
                                             const std::string& where);
std::vector<LidarPoint> LidarPointsFromCloud(const RosPointCloud2& cloud,
                                             const LidarCloudOptions& options,
                                             const std::string& where);

// sensor_msgs/LaserScan as points in its frame (z = 0): ranges outside [range_min, range_max]
// or not finite are dropped; intensity and ring unknown.
std::vector<LidarPoint> LidarPointsFromScan(const RosLaserScan& scan, const std::string& where);

}  // namespace millimap
