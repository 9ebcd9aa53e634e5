#include "mapping/line_fit_baseline.h"

#include <gtest/gtest.h>

#include "mapping/metrics.h"
#include "sim/core/error.h"

namespace millimap::mapping {
namespace {

constexpr uint8_t kF = static_cast<uint8_t>(CellState::kFree);
constexpr uint8_t kO = static_cast<uint8_t>(CellState::kOccupied);
constexpr uint8_t kU = static_cast<uint8_t>(CellState::kUnknown);

TEST(LineFitBaseline, JoinsADottedWall) {
  // A radar grid that saw every other cell of a wall on row 20, columns 10..50, and the room
  // below it as free; above the wall is unknown.
  cv::Mat radar(64, 64, CV_8UC1, cv::Scalar(kU));
  radar.rowRange(21, 64).setTo(kF);
  for (int c = 10; c <= 50; c += 2) radar.at<uint8_t>(20, c) = kO;
  cv::Mat truth = radar.clone();
  truth.row(20).colRange(10, 51).setTo(kO);
  std::vector<cv::Vec4i> lines;
  const cv::Mat fitted = FitLineStates(radar, 0.1, LineFitOptions{}, &lines);
  ASSERT_FALSE(lines.empty());
  // Gaps of 1 cell (0.1 m) are below max_gap 0.4 m: the 41-cell wall is rebuilt as one line.
  EXPECT_EQ(cv::countNonZero(fitted.row(20).colRange(10, 51) == kO), 41);
  EXPECT_EQ(cv::countNonZero(fitted == kO), 41);
  EXPECT_EQ(fitted.at<uint8_t>(30, 30), kF);  // observed -> free
  EXPECT_EQ(fitted.at<uint8_t>(5, 30), kU);   // never observed -> unknown
  // The raw dotted radar has occupied IoU 21/41; the fitted line matches the wall exactly.
  EXPECT_NEAR(CompareStates(radar, truth, 0.1).iou_occupied, 21.0 / 41.0, 1e-12);
  EXPECT_DOUBLE_EQ(CompareStates(fitted, truth, 0.1).iou_occupied, 1.0);
}

TEST(LineFitBaseline, IsolatedPointsMakeNoWall) {
  cv::Mat radar(32, 32, CV_8UC1, cv::Scalar(kF));
  radar.at<uint8_t>(5, 5) = kO;
  radar.at<uint8_t>(20, 27) = kO;
  const cv::Mat fitted = FitLineStates(radar, 0.1, LineFitOptions{});
  EXPECT_EQ(cv::countNonZero(fitted == kO), 0);
  LineFitOptions bad;
  bad.votes = 0;
  EXPECT_THROW(FitLineStates(radar, 0.1, bad), InputError);
}

}  // namespace
}  // namespace millimap::mapping
