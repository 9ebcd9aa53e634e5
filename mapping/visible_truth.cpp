#include "mapping/visible_truth.h"

#include <opencv2/imgproc.hpp>

#include "mapping/map_alignment.h"
#include "sim/core/error.h"

namespace millimap::mapping {

cv::Mat VisibleSurfaceStates(const cv::Mat& truth_states) {
  RequireInput(!truth_states.empty() && truth_states.type() == CV_8UC1, "truth map",
               "expected a non-empty 8-bit raster of cell states");
  const cv::Mat free = truth_states == static_cast<uint8_t>(CellState::kFree);
  // A cell is next to free space when the 3 x 3 maximum of the free mask is set; off the
  // raster counts as not free (a constant border of 0).
  cv::Mat near_free;
  cv::dilate(free, near_free, cv::Mat::ones(3, 3, CV_8U), cv::Point(-1, -1), 1,
             cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat visible = truth_states.clone();
  const cv::Mat inside = (truth_states == static_cast<uint8_t>(CellState::kOccupied)) & ~near_free;
  visible.setTo(static_cast<uint8_t>(CellState::kUnknown), inside);
  return visible;
}

RosMap VisibleSurfaceTruth(const RosMap& truth) {
  RosMap visible = truth;
  visible.image = PixelsOf(VisibleSurfaceStates(StatesOf(truth, "truth map")));
  visible.thresholds = MapThresholds{};  // the pixels are now map_saver's
  visible.mode = "trinary";
  return visible;
}

}  // namespace millimap::mapping
