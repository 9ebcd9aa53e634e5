#pragma once
// Stitching patches (e.g. the network's predictions) back into a full map: each map pixel takes
// a vote over the patches that cover it. Patch pixels are read as map_server reads them
// (occupied / free / unknown by `thresholds`); a pixel becomes occupied when at least as many
// patches say occupied as free (walls are thin: a tie keeps the wall), free when more say free,
// unknown when none says either. Where all covering patches agree, the stitched pixel is their
// state, so cutting a three-state map into patches and stitching them back is exact.

#include <opencv2/core.hpp>

#include <vector>

#include "mapping/patches.h"
#include "sim/core/ros_map.h"

namespace millimap::mapping {

// A map of `image_size` (map_saver pixels) from `patches` cut at `windows` (yaw 0 only; a
// rotated window throws InputError). Pixels of patches off the map are ignored.
cv::Mat StitchPatches(const cv::Size& image_size, const std::vector<PatchWindow>& windows,
                      const std::vector<cv::Mat>& patches, const MapThresholds& thresholds = {});

}  // namespace millimap::mapping
