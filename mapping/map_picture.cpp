#include "mapping/map_picture.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

#include "sim/core/legend_strip.h"

namespace millimap::mapping {

cv::Mat RenderOccupancyMap(const RosMap& map, int pixels_per_cell) {
  const int scale = std::max(1, pixels_per_cell);
  cv::Mat grey, body;
  cv::cvtColor(map.image, grey, cv::COLOR_GRAY2BGR);
  cv::resize(grey, body, cv::Size(), scale, scale, cv::INTER_NEAREST);
  const auto pixel = [](uint8_t v) { return cv::Scalar(v, v, v); };
  return WithLegendStrip(body,
                         {{pixel(kOccupiedPixel), "occupied"},
                          {pixel(kFreePixel), "free"},
                          {pixel(kUnknownPixel), "unknown"}},
                         map.resolution / scale);
}

int PixelsPerCellFor(const RosMap& map, int max_width) {
  return std::clamp(max_width / std::max(1, map.width()), 1, 8);
}

}  // namespace millimap::mapping
