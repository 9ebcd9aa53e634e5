#include "mapping/map_picture.h"

#include <gtest/gtest.h>

namespace millimap::mapping {
namespace {

TEST(MapPicture, CellsKeepTheirGreyUnderALegendStrip) {
  RosMap map;
  map.resolution = 0.1;
  map.image = cv::Mat(2, 3, CV_8UC1, cv::Scalar(kFreePixel));
  map.image.at<uint8_t>(0, 0) = kOccupiedPixel;
  map.image.at<uint8_t>(1, 2) = kUnknownPixel;
  const cv::Mat picture = RenderOccupancyMap(map, 4);
  ASSERT_EQ(picture.type(), CV_8UC3);
  EXPECT_EQ(picture.rows, 28 + 2 * 4);
  EXPECT_GT(picture.cols, 3 * 4);  // the legend is wider than the map
  const auto grey_at = [&](int row, int col) {
    const cv::Vec3b p = picture.at<cv::Vec3b>(28 + row * 4 + 2, col * 4 + 2);
    EXPECT_EQ(p[0], p[1]);
    EXPECT_EQ(p[1], p[2]);
    return p[0];
  };
  EXPECT_EQ(grey_at(0, 0), kOccupiedPixel);
  EXPECT_EQ(grey_at(0, 1), kFreePixel);
  EXPECT_EQ(grey_at(1, 2), kUnknownPixel);
}

TEST(MapPicture, PixelsPerCellFitTheWidthBetweenOneAndEight) {
  RosMap map;
  map.resolution = 0.1;
  map.image = cv::Mat(10, 100, CV_8UC1, cv::Scalar(kFreePixel));
  EXPECT_EQ(PixelsPerCellFor(map, 560), 5);
  EXPECT_EQ(PixelsPerCellFor(map, 50), 1);
  EXPECT_EQ(PixelsPerCellFor(map, 5000), 8);
}

}  // namespace
}  // namespace millimap::mapping
