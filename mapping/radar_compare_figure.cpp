#include "mapping/radar_compare_figure.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "mapping/radar_run_stats.h"
#include "sim/core/number_text.h"

namespace millimap::mapping {
namespace {

constexpr int kPanelW = 420, kPanelH = 260, kColumns = 2, kBins = 30;
constexpr int kLeft = 50, kRight = 15, kTop = 40, kBottom = 40;
const cv::Scalar kSimColour(200, 110, 30);   // blue (BGR)
const cv::Scalar kRealColour(30, 120, 230);  // orange
const cv::Scalar kInk(40, 40, 40);

std::vector<double> Histogram(const std::vector<double>& values, double lo, double hi) {
  std::vector<double> h(kBins, 0);
  for (double v : values) {
    const int b = static_cast<int>(std::floor((v - lo) / (hi - lo) * kBins));
    if (b >= 0 && b < kBins) h[b] += 1;
    else if (v == hi) h[kBins - 1] += 1;
  }
  for (double& x : h) x /= std::max<size_t>(values.size(), 1);
  return h;
}

void Text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, kInk, 1, cv::LINE_AA);
}

void DrawPanel(cv::Mat& img, const RadarQuantityComparison& q, cv::Point origin) {
  const cv::Rect plot(origin.x + kLeft, origin.y + kTop, kPanelW - kLeft - kRight,
                      kPanelH - kTop - kBottom);
  std::string title = q.name + (q.unit == "1" ? "" : " (" + q.unit + ")");
  if (!q.compared) {
    Text(img, title, origin + cv::Point(10, 22), 0.55);
    Text(img, "not compared: " + q.missing, origin + cv::Point(10, kPanelH / 2));
    return;
  }
  Text(img, title + "   KS " + FormatNumber(std::round(q.ks_distance * 1000) / 1000),
       origin + cv::Point(10, 22), 0.55);
  std::vector<double> both = q.sim;
  both.insert(both.end(), q.real.begin(), q.real.end());
  double lo = Percentile(both, 0.5), hi = Percentile(both, 99.5);
  if (!(hi > lo)) hi = lo + 1;
  const std::vector<double> hs = Histogram(q.sim, lo, hi), hr = Histogram(q.real, lo, hi);
  const double top = std::max(*std::max_element(hs.begin(), hs.end()),
                              *std::max_element(hr.begin(), hr.end()));
  cv::rectangle(img, plot, kInk, 1);
  auto draw = [&](const std::vector<double>& h, const cv::Scalar& colour, int inset) {
    for (int b = 0; b < kBins; ++b) {
      const int x0 = plot.x + b * plot.width / kBins + inset;
      const int x1 = plot.x + (b + 1) * plot.width / kBins - inset;
      const int y = plot.y + plot.height - static_cast<int>(h[b] / top * (plot.height - 4));
      cv::rectangle(img, cv::Point(x0, y), cv::Point(x1, plot.y + plot.height - 1), colour, 1);
    }
  };
  draw(hs, kSimColour, 1);
  draw(hr, kRealColour, 3);
  Text(img, FormatNumber(std::round(lo * 100) / 100), {plot.x, plot.y + plot.height + 16});
  const std::string hi_text = FormatNumber(std::round(hi * 100) / 100);
  Text(img, hi_text, {plot.x + plot.width - 8 * static_cast<int>(hi_text.size()),
                      plot.y + plot.height + 16});
  Text(img, FormatNumber(std::round(top * 1000) / 1000), {origin.x + 4, plot.y + 10}, 0.4);
}

}  // namespace

cv::Mat DrawRadarComparison(const RadarComparison& c) {
  const int panels = static_cast<int>(c.quantities.size());
  const int rows = (panels + kColumns - 1) / kColumns;
  const int legend = 30;
  cv::Mat img(rows * kPanelH + legend, kColumns * kPanelW, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::rectangle(img, {10, 8}, {24, 22}, kSimColour, cv::FILLED);
  Text(img, "simulated: " + c.sim_run, {30, 20});
  cv::rectangle(img, {img.cols / 2, 8}, {img.cols / 2 + 14, 22}, kRealColour, cv::FILLED);
  Text(img, "real: " + c.real_run, {img.cols / 2 + 20, 20});
  for (int i = 0; i < panels; ++i) {
    DrawPanel(img, c.quantities[i], {(i % kColumns) * kPanelW, legend + (i / kColumns) * kPanelH});
  }
  return img;
}

}  // namespace millimap::mapping
