#pragma once
// The two training-set layouts `millimap dataset` writes, told apart by their folders, and where
// the images of a manifest row are (for readers outside the trainers, such as the Python module):
//   pix2pixHD (mapping/dataset/README.md)  DS/<split>_A/FILE   input: RGB, R radar, G trajectory,
//                                                              B radar hits
//                                          DS/<split>_B/FILE   target: the lidar map
//                                          DS/<split>_truth/FILE  the true map
//   RadarHD (mapping/radarhd/radarhd_dataset.h)
//                                          DS/<split>/radar/R_<traj>_<i>.png  input
//                                          DS/<split>/lidar/L_<traj>_<i>.png  target
// Both keep one manifest.csv row per pair (manifest.h), FILE being the row's `file`.

#include <string>

#include "mapping/dataset/manifest.h"

namespace millimap::mapping {

enum class DatasetLayout { kPix2pixHD, kRadarHD };

// "pix2pixHD", "RadarHD".
const char* ToString(DatasetLayout layout);

// The layout of the dataset at `dir`: pix2pixHD when it has train_A/ or test_A/, RadarHD when
// it has train/radar/ or test/radar/. InputError naming `dir` when it has neither.
DatasetLayout DetectDatasetLayout(const std::string& dir);

// The images of one pair; `truth` is empty in the RadarHD layout, which has none.
struct PairImagePaths {
  std::string input, target, truth;
};

// Where the images of `row` are in the dataset at `dir`. InputError naming the row's file when
// it is not a radar image name (R_<traj>_<i>.png) in the RadarHD layout.
PairImagePaths PairImages(const std::string& dir, DatasetLayout layout, const ManifestRow& row);

}  // namespace millimap::mapping
