#pragma once
// Torch-free entry points of millimap_models for the rest of the project.

#include <opencv2/core.hpp>

#include <string>

namespace millimap::models {

// The map-prior distance (see map_prior_loss.h) between two single-channel maps of equal size,
// given as CV_32F in [0, 1] or CV_8U (divided by 255). Throws std::invalid_argument on a
// size or type mismatch.
double MapPriorDistance(const cv::Mat& a, const cv::Mat& b);

// The libtorch version this build links, e.g. "1.13.1".
std::string TorchVersion();

}  // namespace millimap::models
