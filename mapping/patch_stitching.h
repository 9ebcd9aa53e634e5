#pragma once
// Stitching patches (e.g. the network's predictions) back into a full map. Each patch's pixels
// are weighted by a window that falls towards the patch's border, so that neighbouring patches
// cross-fade instead of meeting in a seam: along a side of P px, w(i) = sin^2(pi (i + 1/2) / P).
// Two such windows half a side apart sum to 1 (the Hann window's constant overlap-add, Harris,
// Proc. IEEE 1978), so at the 50 % overlap of the training tiles the weights of the four patches
// over a pixel sum to 1.
//
// BlendPatches averages values under these weights. StitchPatches stitches map_saver state
// patches by a weighted vote: a pixel's occupied share and free share are the blends of the
// patches' occupied and free indicators; it is occupied when its occupied share is at least its
// free share (walls are thin: a tie keeps the wall), free when the free share is larger, unknown
// when no covering patch says either. Where two patches disagree, the one whose centre is nearer
// wins, so the map changes half way through their overlap, not at a patch's border. Where all
// covering patches agree the result is their value, so cutting a map into patches and stitching
// them back is exact.

#include <opencv2/core.hpp>
#include <vector>

#include "mapping/patches.h"
#include "sim/core/ros_map.h"

namespace millimap::mapping {

// w(i) above, for pixel i of a side of `size` px.
double BlendWeight(int i, int size);

// A CV_32FC1 map of `image_size`: at each pixel the weighted mean of `patches` (CV_32FC1, the
// size of their windows) over the patches covering it, NaN where none does. Pixels of patches
// off the map are ignored. InputError for a rotated window (yaw 0 only) or a patch of another
// type or size.
cv::Mat BlendPatches(const cv::Size& image_size, const std::vector<PatchWindow>& windows,
                     const std::vector<cv::Mat>& patches);

// A map of `image_size` (map_saver pixels) from `patches` (CV_8UC1, read by `thresholds`) cut
// at `windows`, by the weighted vote above; the same errors as BlendPatches.
cv::Mat StitchPatches(const cv::Size& image_size, const std::vector<PatchWindow>& windows,
                      const std::vector<cv::Mat>& patches, const MapThresholds& thresholds = {});

}  // namespace millimap::mapping
