#pragma once
// The strip along the top of a picture for people: a swatch and a name for each colour, then a
// scale bar (1 m, or 10 m when 1 m would be under 6 pixels), so that a map image says what its
// colours are and how large it is.

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace millimap {

struct LegendEntry {
  cv::Scalar colour;  // BGR
  std::string name;
  bool round = false;  // a dot (for markers) instead of a square (for cells)
};

// `body` (CV_8UC3) with a 28-pixel strip above it; the result is at least as wide as the legend.
// `metres_per_pixel` of the body; <= 0 draws no scale bar.
cv::Mat WithLegendStrip(const cv::Mat& body, const std::vector<LegendEntry>& entries,
                        double metres_per_pixel);

}  // namespace millimap
