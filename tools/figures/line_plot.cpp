#include "tools/figures/line_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace millimap::figures {
namespace {

// Colour-blind-safe series colours (Okabe and Ito, "Color Universal Design", 2008), BGR.
const cv::Scalar kColours[] = {{178, 114, 0},  {0, 94, 213},   {115, 158, 0}, {167, 121, 204},
                               {233, 180, 86}, {66, 228, 240}, {0, 0, 0}};
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

std::string TickText(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", std::abs(v) < 1e-12 ? 0.0 : v);
  return text;
}

// `text` drawn centred on x (clamped inside the image) with its baseline at y.
void CentredText(cv::Mat& image, const std::string& text, int x, int y, const cv::Scalar& colour) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, 0.45, 1, &baseline);
  const int left = std::clamp(x - size.width / 2, 2, std::max(2, image.cols - size.width - 2));
  cv::putText(image, text, cv::Point(left, y), kFont, 0.45, colour, 1, cv::LINE_AA);
}

void Range(const LinePlot& plot, bool x_axis, double* lo, double* hi) {
  *lo = x_axis ? plot.x_lo : plot.y_lo;
  *hi = x_axis ? plot.x_hi : plot.y_hi;
  if (*lo < *hi) return;
  *lo = 1e300;
  *hi = -1e300;
  for (const PlotSeries& s : plot.series) {
    for (const double v : x_axis ? s.x : s.y) {
      if (!std::isfinite(v)) continue;
      *lo = std::min(*lo, v);
      *hi = std::max(*hi, v);
    }
  }
  if (*lo > *hi) *lo = 0, *hi = 1;
  if (!x_axis && plot.y_from_zero) *lo = std::min(*lo, 0.0), *hi = std::max(*hi, 0.0);
  if (*hi - *lo < 1e-12) *lo -= 0.5, *hi += 0.5;
}

// The legend's box in `area`'s corner `corner` (0 top right, 1 top left, 2 bottom right,
// 3 bottom left).
cv::Rect LegendBox(const cv::Rect& area, cv::Size size, int corner) {
  const int margin = 6;
  const int x = corner % 2 == 0 ? area.x + area.width - margin - size.width : area.x + margin;
  const int y = corner < 2 ? area.y + margin : area.y + area.height - margin - size.height;
  return {x, y, size.width, size.height};
}

// Points of the series' polylines (pixel, image frame) densified along each segment, so that
// a line through a box counts as well as a marker in it.
std::vector<cv::Point> TracePoints(const std::vector<std::vector<cv::Point>>& lines) {
  std::vector<cv::Point> out;
  for (const std::vector<cv::Point>& line : lines) {
    for (size_t i = 0; i < line.size(); ++i) {
      out.push_back(line[i]);
      if (i + 1 == line.size()) break;
      const cv::Point d = line[i + 1] - line[i];
      const int steps = std::max(std::abs(d.x), std::abs(d.y)) / 4;
      for (int k = 1; k < steps; ++k) out.push_back(line[i] + d * (double(k) / steps));
    }
  }
  return out;
}

}  // namespace

cv::Mat DrawLinePlot(const LinePlot& plot, int width, int height) {
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 70, right = 20, top = 56, bottom = 60;
  const cv::Rect area(left, top, width - left - right, height - top - bottom);
  double x_lo, x_hi, y_lo, y_hi;
  Range(plot, true, &x_lo, &x_hi);
  Range(plot, false, &y_lo, &y_hi);
  const auto to_pixel = [&](double x, double y) {
    return cv::Point(
        area.x + static_cast<int>(std::lround((x - x_lo) / (x_hi - x_lo) * area.width)),
        area.y + area.height -
            static_cast<int>(std::lround((y - y_lo) / (y_hi - y_lo) * area.height)));
  };
  const cv::Scalar grey(200, 200, 200), black(0, 0, 0);
  // Ticks and grid lines.
  std::vector<std::pair<double, std::string>> x_ticks = plot.x_ticks;
  if (x_ticks.empty()) {
    for (const double v : NiceTicks(x_lo, x_hi)) x_ticks.emplace_back(v, TickText(v));
  }
  for (const auto& [v, text] : x_ticks) {
    const cv::Point p = to_pixel(v, y_lo);
    cv::line(image, p, cv::Point(p.x, area.y), grey, 1);
    CentredText(image, text, p.x, p.y + 18, black);
  }
  for (const double v : NiceTicks(y_lo, y_hi)) {
    const cv::Point p = to_pixel(x_lo, v);
    cv::line(image, p, cv::Point(area.x + area.width, p.y), grey, 1);
    cv::putText(image, TickText(v), cv::Point(8, p.y + 5), kFont, 0.45, black, 1, cv::LINE_AA);
  }
  cv::rectangle(image, area, black, 1);
  cv::putText(image, plot.title, cv::Point(left, 22), kFont, 0.6, black, 1, cv::LINE_AA);
  cv::putText(image, plot.x_label, cv::Point(area.x + area.width / 2 - 60, height - 15), kFont, 0.5,
              black, 1, cv::LINE_AA);
  cv::putText(image, plot.y_label, cv::Point(8, top - 12), kFont, 0.45, black, 1, cv::LINE_AA);
  // Series, clipped to the plot area.
  cv::Mat canvas = image(area);
  std::vector<std::vector<cv::Point>> lines;
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& s = plot.series[k];
    const cv::Scalar colour = kColours[k % (sizeof(kColours) / sizeof(kColours[0]))];
    std::vector<cv::Point> points;
    for (size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      points.push_back(to_pixel(s.x[i], s.y[i]) - area.tl());
    }
    if (points.size() > 1) cv::polylines(canvas, points, false, colour, 2, cv::LINE_AA);
    if (s.markers) {
      for (const cv::Point& p : points) cv::circle(canvas, p, 4, colour, cv::FILLED, cv::LINE_AA);
    }
    for (cv::Point& p : points) p += area.tl();
    lines.push_back(points);
  }
  // The legend: a key line and the label per series, in the corner over the fewest points.
  if (plot.series.empty()) return image;
  int label_width = 0;
  for (const PlotSeries& s : plot.series) {
    int baseline = 0;
    label_width = std::max(label_width, cv::getTextSize(s.label, kFont, 0.45, 1, &baseline).width);
  }
  const cv::Size size(label_width + 44, 20 * static_cast<int>(plot.series.size()) + 8);
  const std::vector<cv::Point> drawn = TracePoints(lines);
  int best = 0, best_hidden = -1;
  for (int corner = 0; corner < 4; ++corner) {
    const cv::Rect box = LegendBox(area, size, corner);
    const int hidden = static_cast<int>(std::count_if(
        drawn.begin(), drawn.end(), [&box](const cv::Point& p) { return box.contains(p); }));
    if (best_hidden < 0 || hidden < best_hidden) best = corner, best_hidden = hidden;
  }
  const cv::Rect box = LegendBox(area, size, best);
  cv::rectangle(image, box, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(image, box, grey, 1);
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const cv::Scalar colour = kColours[k % (sizeof(kColours) / sizeof(kColours[0]))];
    const cv::Point key(box.x + 8, box.y + 14 + 20 * static_cast<int>(k));
    cv::line(image, key, key + cv::Point(24, 0), colour, 3);
    cv::putText(image, plot.series[k].label, key + cv::Point(30, 5), kFont, 0.45, black, 1,
                cv::LINE_AA);
  }
  return image;
}

std::vector<double> NiceTicks(double lo, double hi, int max_ticks) {
  if (!(hi > lo) || max_ticks < 2) return {lo};
  const auto ticks_of = [&](double step) {
    std::vector<double> ticks;
    for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1) {
      ticks.push_back(k * step);
    }
    return ticks;
  };
  // From a tenth of the power of ten below the range's share of a tick, up: the first step
  // whose multiples inside [lo, hi] number at most max_ticks.
  const double base = std::pow(10.0, std::floor(std::log10((hi - lo) / (max_ticks - 1))) - 1);
  for (double decade = base;; decade *= 10) {
    for (const double factor : {1.0, 2.0, 5.0}) {
      std::vector<double> ticks = ticks_of(factor * decade);
      if (static_cast<int>(ticks.size()) <= max_ticks) return ticks;
    }
  }
}

PlotSeries CdfSeries(const std::string& label, std::vector<double> values) {
  std::sort(values.begin(), values.end());
  PlotSeries s;
  s.label = label;
  s.markers = false;
  const double n = static_cast<double>(values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    s.x.push_back(values[i]);
    s.y.push_back(static_cast<double>(i) / n);
    s.x.push_back(values[i]);
    s.y.push_back(static_cast<double>(i + 1) / n);
  }
  return s;
}

}  // namespace millimap::figures
