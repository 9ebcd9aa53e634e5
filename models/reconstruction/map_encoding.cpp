#include "models/reconstruction/map_encoding.h"

#include "sim/core/error.h"

namespace millimap::models {

cv::Mat DecodeMapPixels(const cv::Mat& output) {
  RequireInput(output.type() == CV_32FC1, "DecodeMapPixels", "expected a CV_32FC1 patch");
  cv::Mat pixels(output.size(), CV_8UC1);
  for (int r = 0; r < output.rows; ++r) {
    const float* in = output.ptr<float>(r);
    uint8_t* out = pixels.ptr<uint8_t>(r);
    for (int c = 0; c < output.cols; ++c) out[c] = PixelFor(DecodeState(in[c]));
  }
  return pixels;
}

}  // namespace millimap::models
