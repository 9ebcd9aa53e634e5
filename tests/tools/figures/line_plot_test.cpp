// The line plots of the reports (tools/figures/line_plot.h): the CDF's steps and the image drawn.

#include "tools/figures/line_plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace millimap::figures {
namespace {

TEST(CdfSeries, StepsUpByOneNthAtEachSortedValue) {
  const PlotSeries s = CdfSeries("error", {3, 1, 2, 2});
  EXPECT_EQ(s.label, "error");
  EXPECT_FALSE(s.markers);
  // Before and after each step: (1, 0) (1, 1/4) (2, 1/4) (2, 2/4) (2, 2/4) (2, 3/4) (3, 3/4) (3,
  // 1).
  const std::vector<double> x{1, 1, 2, 2, 2, 2, 3, 3};
  const std::vector<double> y{0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1};
  EXPECT_EQ(s.x, x);
  EXPECT_EQ(s.y, y);
  EXPECT_TRUE(CdfSeries("none", {}).x.empty());
}

// The image has the asked size and draws each series in its own colour: the first two of the
// Okabe-Ito palette (BGR 178,114,0 and 0,94,213), exact in the legend's keys; no third series, no
// third colour.
TEST(DrawLinePlot, DrawsEachSeriesInItsOwnColour) {
  LinePlot plot;
  plot.title = "t";
  PlotSeries rising{"rising", {0, 1, 2}, {0, 1, 2}};
  PlotSeries falling{"falling", {0, 1, 2}, {2, std::numeric_limits<double>::quiet_NaN(), 0}};
  plot.series = {rising, falling};
  const cv::Mat image = DrawLinePlot(plot, 300, 200);
  ASSERT_EQ(image.cols, 300);
  ASSERT_EQ(image.rows, 200);
  ASSERT_EQ(image.type(), CV_8UC3);
  const auto count = [&image](const cv::Vec3b& colour) {
    int n = 0;
    for (int r = 0; r < image.rows; ++r) {
      for (int c = 0; c < image.cols; ++c) n += image.at<cv::Vec3b>(r, c) == colour;
    }
    return n;
  };
  EXPECT_GT(count({178, 114, 0}), 20);
  EXPECT_GT(count({0, 94, 213}), 20);
  EXPECT_EQ(count({115, 158, 0}), 0) << "the third colour is for a third series";
}

// The legend goes to the corner that hides the fewest points: a line rising to the top right
// leaves the top left free, and the legend's key (a 24 x 3 px line in the series' colour) is
// drawn there. The plot area of a 600 x 300 image spans x 70 to 580, y 56 to 240.
TEST(DrawLinePlot, LegendAvoidsTheData) {
  LinePlot plot;
  plot.series = {PlotSeries{"rising", {0, 1, 2}, {0, 1, 2}, false}};
  const cv::Mat image = DrawLinePlot(plot, 600, 300);
  const auto count_in = [&image](const cv::Rect& r) {
    int n = 0;
    for (int y = r.y; y < r.y + r.height; ++y) {
      for (int x = r.x; x < r.x + r.width; ++x) {
        n += image.at<cv::Vec3b>(y, x) == cv::Vec3b(178, 114, 0);
      }
    }
    return n;
  };
  // The top left third of the plot area, which the line does not reach.
  EXPECT_GE(count_in(cv::Rect(70, 56, 170, 61)), 60);
  // Nothing of the series' colour in the bottom right third: no legend there, no line.
  EXPECT_EQ(count_in(cv::Rect(410, 178, 170, 62)), 0);
}

}  // namespace
}  // namespace millimap::figures

namespace millimap::figures {
namespace {

TEST(NiceTicks, StepsOfOneTwoOrFiveTimesAPowerOfTen) {
  using V = std::vector<double>;
  EXPECT_EQ(NiceTicks(0, 3150), (V{0, 1000, 2000, 3000}));  // training steps, not 3.15e+03
  const V unit = NiceTicks(0, 1);
  ASSERT_EQ(unit.size(), 6u);
  EXPECT_NEAR(unit[3], 0.6, 1e-12);
  EXPECT_EQ(NiceTicks(-2.5, 7.1), (V{-2, 0, 2, 4, 6}));
  EXPECT_EQ(NiceTicks(0.2, 0.2), (V{0.2}));
  for (const double hi : {0.37, 12.0, 977.0, 5e6}) {
    const V t = NiceTicks(0, hi);
    EXPECT_GE(t.size(), 3u) << hi;
    EXPECT_LE(t.size(), 6u) << hi;
    EXPECT_LE(t.back(), hi) << hi;
  }
}

}  // namespace
}  // namespace millimap::figures
