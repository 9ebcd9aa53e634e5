#pragma once
// The colour of each semantic class in pictures for people (top views, semantic maps), one
// palette for every layer that draws them.

#include <opencv2/core.hpp>

#include "sim/core/semantic_class.h"

namespace millimap {

// BGR colour of a class.
cv::Vec3b ClassColour(SemanticClass c);

}  // namespace millimap
