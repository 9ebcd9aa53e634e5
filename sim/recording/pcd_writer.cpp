#include "sim/recording/pcd_writer.h"

#include <sstream>

#include "sim/core/atomic_file.h"
#include "sim/core/number_text.h"

namespace millimap {

std::string RadarPointsToPcd(const std::vector<RadarPoint>& points) {
  std::ostringstream s;
  s << "# .PCD v0.7 - Point Cloud Data file format (millimap radar frame)\n"
    << "VERSION 0.7\n"
    << "FIELDS x y z velocity snr_db is_ghost bounces element class ghost_geometric\n"
    << "SIZE 4 4 4 4 4 1 4 4 1 1\n"
    << "TYPE F F F F F U I U U U\n"
    << "COUNT 1 1 1 1 1 1 1 1 1 1\n"
    << "WIDTH " << points.size() << "\n"
    << "HEIGHT 1\n"
    << "VIEWPOINT 0 0 0 1 0 0 0\n"
    << "POINTS " << points.size() << "\n"
    << "DATA ascii\n";
  for (const RadarPoint& p : points) {
    s << FormatNumber(p.x) << ' ' << FormatNumber(p.y) << ' ' << FormatNumber(p.z) << ' '
      << FormatNumber(p.velocity) << ' ' << FormatNumber(p.snr_db) << ' ' << (p.is_ghost ? 1 : 0)
      << ' ' << p.bounces << ' ' << p.element << ' '
      << static_cast<unsigned>(p.semantic_class) << ' ' << (p.is_geometric_ghost ? 1 : 0) << '\n';
  }
  return s.str();
}

void WriteRadarPcd(const std::string& path, const std::vector<RadarPoint>& points) {
  WriteFileAtomic(path, RadarPointsToPcd(points));
}

}  // namespace millimap
