#pragma once
// Line plots as PNG images for the reports of `localize` (error CDFs) and `stress` (scores
// against visibility), drawn with OpenCV's imgproc primitives and written with
// sim/core/image_io.h: axes with ticks and labels, one coloured polyline per series, a legend
// in the corner of the plot that hides the fewest of the series' points.

#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

namespace millimap::figures {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;  // same length; non-finite points are skipped
  bool markers = true;       // a dot at every point
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  // Axis ranges; when lo >= hi the range is the data's.
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
  // With the data's y range: down to 0 (or up to it), so that magnitudes compare by height.
  bool y_from_zero = false;
  // Tick positions with their labels on x (e.g. categories); empty: NiceTicks of the range.
  std::vector<std::pair<double, std::string>> x_ticks;
};

// A BGR image of `plot`, width x height pixels. The legend, on a white box, goes to the first
// corner (top right, top left, bottom right, bottom left) over the fewest drawn points.
cv::Mat DrawLinePlot(const LinePlot& plot, int width = 640, int height = 420);

// Tick values for [lo, hi]: the multiples of a step of 1, 2 or 5 times a power of ten that fall
// inside it, the step the smallest giving at most `max_ticks` of them (Heckbert, "Nice numbers
// for graph labels", Graphics Gems, 1990). Labels print them with %g: 3150, not 3.15e+03.
std::vector<double> NiceTicks(double lo, double hi, int max_ticks = 6);

// The empirical CDF of `values` as a step series: (v_(i), i / n) before and after each step.
PlotSeries CdfSeries(const std::string& label, std::vector<double> values);

}  // namespace millimap::figures
