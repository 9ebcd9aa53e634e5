#include "mapping/patch_stitching.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "sim/core/error.h"

namespace millimap::mapping {

double BlendWeight(int i, int size) {
  const double s = std::sin(M_PI * (i + 0.5) / size);
  return s * s;
}

cv::Mat BlendPatches(const cv::Size& image_size, const std::vector<PatchWindow>& windows,
                     const std::vector<cv::Mat>& patches) {
  RequireInput(windows.size() == patches.size(), "StitchPatches", "expected one window per patch");
  cv::Mat sum(image_size, CV_64FC1, cv::Scalar(0));
  cv::Mat weight(image_size, CV_64FC1, cv::Scalar(0));
  for (size_t k = 0; k < patches.size(); ++k) {
    const PatchWindow& w = windows[k];
    const cv::Mat& patch = patches[k];
    RequireInput(w.yaw == 0, "StitchPatches",
                 "patch " + std::to_string(k) + " is rotated; only yaw-0 windows stitch back");
    RequireInput(patch.type() == CV_32FC1 && patch.rows == w.size && patch.cols == w.size,
                 "StitchPatches",
                 "patch " + std::to_string(k) + ": expected a CV_32FC1 image of " +
                     std::to_string(w.size) + " x " + std::to_string(w.size));
    std::vector<double> side(w.size);
    for (int i = 0; i < w.size; ++i) side[i] = BlendWeight(i, w.size);
    for (int i = 0; i < w.size; ++i) {
      const int y = w.row + i;
      if (y < 0 || y >= image_size.height) continue;
      const float* in = patch.ptr<float>(i);
      double* s = sum.ptr<double>(y);
      double* wt = weight.ptr<double>(y);
      for (int j = 0; j < w.size; ++j) {
        const int x = w.col + j;
        if (x < 0 || x >= image_size.width) continue;
        const double wij = side[i] * side[j];
        s[x] += wij * in[j];
        wt[x] += wij;
      }
    }
  }
  cv::Mat blended(image_size, CV_32FC1);
  for (int y = 0; y < image_size.height; ++y) {
    const double* s = sum.ptr<double>(y);
    const double* wt = weight.ptr<double>(y);
    float* out = blended.ptr<float>(y);
    for (int x = 0; x < image_size.width; ++x) {
      out[x] =
          wt[x] > 0 ? static_cast<float>(s[x] / wt[x]) : std::numeric_limits<float>::quiet_NaN();
    }
  }
  return blended;
}

cv::Mat StitchPatches(const cv::Size& image_size, const std::vector<PatchWindow>& windows,
                      const std::vector<cv::Mat>& patches, const MapThresholds& thresholds) {
  CellState state_of[256];
  for (int p = 0; p < 256; ++p) state_of[p] = ClassifyPixel(static_cast<uint8_t>(p), thresholds);
  // Each patch's occupied and free indicators (a wrong-sized patch keeps its size, so that
  // BlendPatches names it).
  std::vector<cv::Mat> occupied, free;
  for (size_t k = 0; k < patches.size(); ++k) {
    const cv::Mat& patch = patches[k];
    RequireInput(patch.type() == CV_8UC1, "StitchPatches",
                 "patch " + std::to_string(k) + ": expected a CV_8UC1 image");
    cv::Mat o(patch.size(), CV_32FC1), f(patch.size(), CV_32FC1);
    for (int r = 0; r < patch.rows; ++r) {
      const uint8_t* in = patch.ptr<uint8_t>(r);
      for (int c = 0; c < patch.cols; ++c) {
        o.at<float>(r, c) = state_of[in[c]] == CellState::kOccupied;
        f.at<float>(r, c) = state_of[in[c]] == CellState::kFree;
      }
    }
    occupied.push_back(o);
    free.push_back(f);
  }
  const cv::Mat occupied_share = BlendPatches(image_size, windows, occupied);
  const cv::Mat free_share = BlendPatches(image_size, windows, free);
  cv::Mat stitched(image_size, CV_8UC1);
  for (int y = 0; y < image_size.height; ++y) {
    const float* occ = occupied_share.ptr<float>(y);
    const float* fr = free_share.ptr<float>(y);
    uint8_t* out = stitched.ptr<uint8_t>(y);
    for (int x = 0; x < image_size.width; ++x) {
      // NaN (no patch) compares false: unknown.
      const CellState s = occ[x] > 0 && occ[x] >= fr[x] ? CellState::kOccupied
                          : fr[x] > 0                   ? CellState::kFree
                                                        : CellState::kUnknown;
      out[x] = PixelFor(s);
    }
  }
  return stitched;
}

}  // namespace millimap::mapping
