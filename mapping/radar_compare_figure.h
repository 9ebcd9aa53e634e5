#pragma once
// The figure of `radar compare --plot`: one panel per quantity, the simulated and the real
// histogram overlaid (each normalised to fractions of its samples, 30 bins over the range both
// share between their 0.5th and 99.5th percentiles), titled with the quantity and its KS
// distance. Drawn with OpenCV's imgproc; write it with sim/core/image_io.h.

#include <opencv2/core.hpp>

#include "mapping/radar_compare.h"

namespace millimap::mapping {

// A BGR image: panels of 420 x 260 pixels, two a row. Quantities not compared get a panel that
// says why.
cv::Mat DrawRadarComparison(const RadarComparison& comparison);

}  // namespace millimap::mapping
