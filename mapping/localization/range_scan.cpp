#include "mapping/localization/range_scan.h"

#include <sstream>

namespace millimap::mapping {

size_t RangeScan::Returns() const {
  size_t n = 0;
  for (const double r : ranges) n += r < range_max ? 1 : 0;
  return n;
}

std::string RangeScan::ToString() const {
  std::ostringstream s;
  s << "RangeScan{" << ranges.size() << " beams from " << angle_min << " rad by "
    << angle_increment << " rad, " << Returns() << " returns, max " << range_max << " m}";
  return s.str();
}

}  // namespace millimap::mapping
