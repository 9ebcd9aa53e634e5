#pragma once
// A top view of a scene for people: the ground truth's cells coloured by semantic class (wall,
// door, glass, lift, other), free space white, outside grey, with a legend and a scale bar.

#include <opencv2/core.hpp>

#include "sim/core/class_colour.h"
#include "sim/scene/truth/ground_truth.h"

namespace millimap {

// The picture (CV_8UC3): one pixel per cell, scaled up by `pixels_per_cell` (>= 1), with the
// legend drawn along the top. Row 0 is the top (largest y), as in the ROS map.
cv::Mat RenderTopView(const GroundTruth& truth, int pixels_per_cell = 1);

}  // namespace millimap
