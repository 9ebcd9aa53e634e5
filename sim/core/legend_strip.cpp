#include "sim/core/legend_strip.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace millimap {

cv::Mat WithLegendStrip(const cv::Mat& body, const std::vector<LegendEntry>& entries,
                        double metres_per_pixel) {
  constexpr int kStrip = 28, kBarSpace = 130;
  constexpr double kFontScale = 0.45;
  const cv::Scalar black(0, 0, 0);
  // Each entry: a 14-pixel swatch, 4 pixels, its name, 14 pixels before the next.
  std::vector<int> widths;
  int legend_width = 6 + kBarSpace;
  for (const LegendEntry& e : entries) {
    int baseline = 0;
    widths.push_back(
        18 + cv::getTextSize(e.name, cv::FONT_HERSHEY_SIMPLEX, kFontScale, 1, &baseline).width +
        14);
    legend_width += widths.back();
  }
  cv::Mat out(body.rows + kStrip, std::max(body.cols, legend_width), CV_8UC3,
              cv::Scalar(255, 255, 255));
  body.copyTo(out(cv::Rect(0, kStrip, body.cols, body.rows)));
  int x = 6;
  for (size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    if (e.round) {
      cv::circle(out, {x + 7, 14}, 7, e.colour, cv::FILLED, cv::LINE_AA);
      cv::circle(out, {x + 7, 14}, 7, black, 1, cv::LINE_AA);
    } else {
      cv::rectangle(out, cv::Rect(x, 7, 14, 14), e.colour, cv::FILLED);
      cv::rectangle(out, cv::Rect(x, 7, 14, 14), black, 1);
    }
    cv::putText(out, e.name, {x + 18, 19}, cv::FONT_HERSHEY_SIMPLEX, kFontScale, black, 1,
                cv::LINE_AA);
    x += widths[i];
  }
  if (metres_per_pixel > 0) {
    const double bar_m = 1.0 / metres_per_pixel < 6 ? 10.0 : 1.0;
    const int bar_px = static_cast<int>(std::lround(bar_m / metres_per_pixel));
    if (bar_px < out.cols - x - 50) {
      cv::line(out, {x, 14}, {x + bar_px, 14}, black, 2);
      cv::line(out, {x, 9}, {x, 19}, black, 1);
      cv::line(out, {x + bar_px, 9}, {x + bar_px, 19}, black, 1);
      cv::putText(out, bar_m > 1 ? "10 m" : "1 m", {x + bar_px + 5, 19},
                  cv::FONT_HERSHEY_SIMPLEX, kFontScale, black, 1, cv::LINE_AA);
    }
  }
  return out;
}

}  // namespace millimap
