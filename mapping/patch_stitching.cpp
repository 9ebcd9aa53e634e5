#include "mapping/patch_stitching.h"

#include <cstdint>

#include "sim/core/error.h"

namespace millimap::mapping {

cv::Mat StitchPatches(const cv::Size& image_size, const std::vector<PatchWindow>& windows,
                      const std::vector<cv::Mat>& patches, const MapThresholds& thresholds) {
  RequireInput(windows.size() == patches.size(), "StitchPatches",
               "expected one window per patch");
  // Votes per pixel: occupied and free counts.
  cv::Mat occupied(image_size, CV_32SC1, cv::Scalar(0));
  cv::Mat free(image_size, CV_32SC1, cv::Scalar(0));
  CellState state_of[256];
  for (int p = 0; p < 256; ++p) state_of[p] = ClassifyPixel(static_cast<uint8_t>(p), thresholds);
  for (size_t k = 0; k < patches.size(); ++k) {
    const PatchWindow& w = windows[k];
    const cv::Mat& patch = patches[k];
    RequireInput(w.yaw == 0, "StitchPatches", "patch " + std::to_string(k) +
                                                  " is rotated; only yaw-0 windows stitch back");
    RequireInput(patch.type() == CV_8UC1 && patch.rows == w.size && patch.cols == w.size,
                 "StitchPatches", "patch " + std::to_string(k) + ": expected a CV_8UC1 image of " +
                                      std::to_string(w.size) + " x " + std::to_string(w.size));
    for (int i = 0; i < w.size; ++i) {
      const int y = w.row + i;
      if (y < 0 || y >= image_size.height) continue;
      const uint8_t* in = patch.ptr<uint8_t>(i);
      int32_t* occ = occupied.ptr<int32_t>(y);
      int32_t* fr = free.ptr<int32_t>(y);
      for (int j = 0; j < w.size; ++j) {
        const int x = w.col + j;
        if (x < 0 || x >= image_size.width) continue;
        const CellState s = state_of[in[j]];
        occ[x] += s == CellState::kOccupied;
        fr[x] += s == CellState::kFree;
      }
    }
  }
  cv::Mat stitched(image_size, CV_8UC1);
  for (int y = 0; y < image_size.height; ++y) {
    const int32_t* occ = occupied.ptr<int32_t>(y);
    const int32_t* fr = free.ptr<int32_t>(y);
    uint8_t* out = stitched.ptr<uint8_t>(y);
    for (int x = 0; x < image_size.width; ++x) {
      const CellState s = occ[x] > 0 && occ[x] >= fr[x] ? CellState::kOccupied
                          : fr[x] > 0                   ? CellState::kFree
                                                        : CellState::kUnknown;
      out[x] = PixelFor(s);
    }
  }
  return stitched;
}

}  // namespace millimap::mapping
