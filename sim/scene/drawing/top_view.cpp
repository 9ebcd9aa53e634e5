#include "sim/scene/drawing/top_view.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>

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
  // Legend strip: a swatch and the name of each class, then a 1 m (or 10 m) scale bar.
  const int strip = 28;
  const int legend_width = kNumSemanticClasses * 80 + 130;
  cv::Mat out(body.rows + strip, std::max(body.cols, legend_width), CV_8UC3, cv::Scalar(255, 255, 255));
  body.copyTo(out(cv::Rect(0, strip, body.cols, body.rows)));
  int x = 6;
  for (int k = 0; k < kNumSemanticClasses; ++k) {
    const SemanticClass c = static_cast<SemanticClass>(k);
    const cv::Vec3b colour = ClassColour(c);
    cv::rectangle(out, cv::Rect(x, 7, 14, 14), cv::Scalar(colour[0], colour[1], colour[2]), cv::FILLED);
    cv::putText(out, ToString(c), {x + 18, 19}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
    x += 80;
  }
  const double metres_per_pixel = map.resolution / scale;
  const double bar_m = 60 * metres_per_pixel > 10 ? 10.0 : 1.0;
  const int bar_px = static_cast<int>(std::lround(bar_m / metres_per_pixel));
  if (bar_px < out.cols - x - 50) {
    cv::line(out, {x, 14}, {x + bar_px, 14}, cv::Scalar(0, 0, 0), 2);
    cv::putText(out, bar_m > 1 ? "10 m" : "1 m", {x + bar_px + 5, 19}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  return out;
}

}  // namespace millimap
