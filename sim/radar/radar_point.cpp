#include "sim/radar/radar_point.h"

#include <sstream>

namespace millimap {

std::string RadarPoint::ToString() const {
  std::ostringstream s;
  s << "RadarPoint{(" << x << ", " << y << ", " << z << ") m, " << velocity << " m/s, SNR "
    << snr_db << " dB, bins (" << range_bin << ", " << doppler_bin << "), bounces " << bounces
    << (is_ghost ? " ghost" : "") << ", element " << element << ", "
    << millimap::ToString(semantic_class) << "}";
  return s.str();
}

std::string RadarFrame::ToString() const {
  std::ostringstream s;
  s << "RadarFrame{t " << time_s << " s, " << points.size() << " points";
  int ghosts = 0;
  for (const RadarPoint& p : points) ghosts += p.is_ghost ? 1 : 0;
  s << " (" << ghosts << " ghosts), " << range_profile.size() << " range bins}";
  return s.str();
}

}  // namespace millimap
