#pragma once
// A small Recording with the streams RadarHD's layout needs, for the tests of its writer
// (mapping/radarhd) and of the dataset job (tools/pipeline).

#include <string>
#include <vector>

#include "sim/recording/record_codec.h"
#include "sim/recording/recording_writer.h"

namespace millimap::testing {

// A run of 5 radar images at 20 Hz (image j lit at row 10 + j, column 30) and 3 lidar scans at
// t = 0.01, 0.11 and 0.19 s (nearest images 0, 2 and 4), each a point 1 m ahead; without the
// radar images when `images` is false.
inline std::string WriteRadarhdRun(const std::string& dir, bool images = true) {
  RecordingHeader header;
  header.scene = "hand-made";
  header.seed = 5;
  header.radar.present = true;
  header.radar.rate_hz = 20;
  header.radar_images.present = images;
  header.radar_images.rows = 256;
  header.radar_images.columns = 64;
  header.lidar.present = true;
  header.lidar.rate_hz = 10;
  RecordingWriter writer(dir, header);
  for (int k = 0; k <= 20; ++k) {
    writer.AddTruthPose(PoseStamped{0.01 * k, 0.1 * k, 0, 0, 0, 0, 0, 1});
  }
  for (int j = 0; j < 5; ++j) {
    writer.WriteRadar(RadarFrame{0.05 * j, {}});
    if (images) {
      RadarImage image{0.05 * j, 256, 64, std::vector<uint8_t>(256 * 64, 0)};
      image.pixels[(10 + j) * 64 + 30] = 200;
      writer.WriteRadarImage(image);
    }
  }
  for (double t : {0.01, 0.11, 0.19}) {
    writer.WriteLidar(LidarScan{t, {{1.0f, 0.0f, 0.0f, 0.5f, 3}}});
  }
  writer.Finish();
  return dir;
}

}  // namespace millimap::testing
