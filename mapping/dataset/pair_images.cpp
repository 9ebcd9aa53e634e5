#include "mapping/dataset/pair_images.h"

#include <vector>

#include "sim/core/error.h"

namespace millimap::mapping {

cv::Mat InputImage(const cv::Mat& radar, const cv::Mat& trajectory, const cv::Mat& radar_hits) {
  RequireInput(
      radar.type() == CV_8UC1 && trajectory.type() == CV_8UC1 && radar_hits.type() == CV_8UC1 &&
          radar.size() == trajectory.size() && radar.size() == radar_hits.size(),
      "InputImage", "expected radar, trajectory and radar-hit CV_8UC1 patches of one size");
  cv::Mat image;
  cv::merge(std::vector<cv::Mat>{radar_hits, trajectory, radar}, image);  // OpenCV order: B, G, R
  return image;
}

}  // namespace millimap::mapping
