#include "mapping/occupancy_model.h"

#include <gtest/gtest.h>

namespace millimap::mapping {
namespace {

TEST(OccupancyModel, OctomapDefaultsInLogOdds) {
  // ln(0.7/0.3) = 0.8473, ln(0.4/0.6) = -0.4055, ln(0.1192/0.8808) = -2.0001, ln(0.971/0.029)
  // = 3.511.
  const OccupancyModel m;
  EXPECT_NEAR(LogOdds(m.prob_hit), 0.8473, 1e-4);
  EXPECT_NEAR(LogOdds(m.prob_miss), -0.4055, 1e-4);
  EXPECT_NEAR(LogOdds(m.clamp_min), -2.0, 1e-3);
  EXPECT_NEAR(LogOdds(m.clamp_max), 3.511, 1e-3);
  EXPECT_NEAR(Probability(LogOdds(0.3)), 0.3, 1e-12);
  std::string error;
  EXPECT_TRUE(m.IsValid(&error)) << error;
}

TEST(OccupancyModel, InvalidNamesTheKey) {
  OccupancyModel m;
  m.prob_hit = 0.4;
  std::string error;
  EXPECT_FALSE(m.IsValid(&error));
  EXPECT_EQ(error.rfind("prob_hit", 0), 0u) << error;
}

}  // namespace
}  // namespace millimap::mapping
