#pragma once
// Radar points as a Point Cloud Data file (PCL's PCD format, version 0.7, ASCII body), readable
// by PCL, CloudCompare and Open3D. One point per line with the fields
//   x y z velocity snr_db  (float32: m, m, m, m/s, dB; radar frame)
//   is_ghost (uint8 0/1)  bounces (int32)  element (uint32)  class (uint8, SemanticClass value)
// as an unorganised cloud (HEIGHT 1) with the identity viewpoint.

#include <string>
#include <vector>

#include "sim/recording/recording.h"

namespace millimap {

// The whole file's text.
std::string RadarPointsToPcd(const std::vector<RadarPoint>& points);

// Writes RadarPointsToPcd(points) to `path` atomically (WriteFileAtomic).
void WriteRadarPcd(const std::string& path, const std::vector<RadarPoint>& points);

}  // namespace millimap
