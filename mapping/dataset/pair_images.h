#pragma once
// The images of one training pair, encoded as PNG bytes for the pix2pixHD aligned layout
// (<split>_A/NAME.png, <split>_B/NAME.png, <split>_truth/NAME.png):
//
// - A (input): 8-bit RGB. R = the radar occupancy patch in map_saver pixels (0 occupied, 254
//   free, 205 unknown), G = the trajectory channel (255 where the sensor passed, 0 elsewhere),
//   B = the radar's hit counts (mapping/occupancy_grid.h HitPixel; sets written before it hold 0
//   there). pix2pixHD (label_nc 0, input_nc 3) reads A as RGB, so the input layers reach the
//   network with no custom loader.
// - B (target): 8-bit grey, the lidar occupancy patch in map_saver pixels.
// - truth: 8-bit grey, the true map patch in map_saver pixels.
// PNG compression level is fixed, so the bytes depend on the pixels only.

#include <opencv2/core.hpp>

#include <string>

namespace millimap::mapping {

// The A image as OpenCV holds it (CV_8UC3 in B, G, R channel order): channel 2 = radar,
// channel 1 = trajectory, channel 0 = radar hits. All inputs CV_8UC1 of one size.
cv::Mat InputImage(const cv::Mat& radar, const cv::Mat& trajectory, const cv::Mat& radar_hits);

}  // namespace millimap::mapping
