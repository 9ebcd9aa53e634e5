// Soot at a sensor's wavelength: extinction as 1 / lambda from the visible (Widmann et al. 2003)
// and the lidar ratio of smoke measured at 355, 532 and 1064 nm (Haarig et al. 2018).

#include "sim/smoke/soot_optics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace millimap {
namespace {

TEST(SootOpticsTest, ExtinctionScalesAsOneOverWavelength) {
  EXPECT_DOUBLE_EQ(SootOpticsAt(550).extinction_per_visible, 1.0);
  EXPECT_NEAR(SootOpticsAt(905).extinction_per_visible, 0.6077, 1e-4);
  EXPECT_NEAR(SootOpticsAt(1550).extinction_per_visible, 550.0 / 1550.0, 1e-12);
}

TEST(SootOpticsTest, LidarRatioPassesThroughTheMeasuredMidValues) {
  EXPECT_NEAR(SootOpticsAt(355).lidar_ratio_sr, 42.5, 1e-9);
  EXPECT_NEAR(SootOpticsAt(532).lidar_ratio_sr, 72.5, 1e-9);
  EXPECT_NEAR(SootOpticsAt(1064).lidar_ratio_sr, 87.5, 1e-9);
  // 905 nm: 72.5 (905 / 532)^(log2(87.5 / 72.5)) = 83.74 sr, inside the measured 65-95 sr.
  EXPECT_NEAR(SootOpticsAt(905).lidar_ratio_sr, 83.74, 0.01);
  // Beyond the measured wavelengths it keeps the nearest measured value.
  EXPECT_NEAR(SootOpticsAt(1550).lidar_ratio_sr, 87.5, 1e-9);
  EXPECT_NEAR(SootOpticsAt(266).lidar_ratio_sr, 42.5, 1e-9);
  // Monotonic between the samples.
  double last = 0;
  for (double nm = 355; nm <= 1064; nm += 7) {
    EXPECT_GE(SootOpticsAt(nm).lidar_ratio_sr, last);
    last = SootOpticsAt(nm).lidar_ratio_sr;
  }
}

TEST(SootOpticsTest, BackscatterPerVisibleExtinctionAt905nm) {
  // beta / alpha_550 = (550 / 905) / 83.74 = 7.257e-3 / sr; fog (Hahner et al.): 0.046 / ln 20
  // = 1.536e-2 / sr, twice as much.
  EXPECT_NEAR(SootOpticsAt(905).BackscatterPerVisibleExtinction(), 7.257e-3, 1e-6);
}

}  // namespace
}  // namespace millimap
