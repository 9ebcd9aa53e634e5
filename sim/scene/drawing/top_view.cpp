#include "sim/scene/drawing/top_view.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "sim/core/legend_strip.h"

namespace millimap {

cv::Mat RenderTopView(const GroundTruth& truth, int pixels_per_cell) {
  const int scale = std::max(1, pixels_per_cell);
  const RosMap& map = truth.occupancy;
  cv::Mat cells(map.height(), map.width(), CV_8UC3);
  for (int r = 0; r < map.height(); ++r) {
    for (int c = 0; c < map.width(); ++c) {
      const uint8_t label = truth.labels.at<uint8_t>(r, c);
      cv::Vec3b colour;
      if (label != kNoLabel) {
        colour = ClassColour(static_cast<SemanticClass>(label));
      } else {
        colour = map.Cell(c, r) == CellState::kFree ? cv::Vec3b(255, 255, 255)
                                                    : cv::Vec3b(200, 200, 200);
      }
      cells.at<cv::Vec3b>(r, c) = colour;
    }
  }
  cv::Mat body;
  cv::resize(cells, body, cv::Size(), scale, scale, cv::INTER_NEAREST);
  std::vector<LegendEntry> legend;
  for (int k = 0; k < kNumSemanticClasses; ++k) {
    const SemanticClass c = static_cast<SemanticClass>(k);
    const cv::Vec3b colour = ClassColour(c);
    legend.push_back({cv::Scalar(colour[0], colour[1], colour[2]), ToString(c)});
  }
  return WithLegendStrip(body, legend, map.resolution / scale);
}

}  // namespace millimap
