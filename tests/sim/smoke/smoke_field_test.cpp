#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/error.h"
#include "sim/smoke/smoke_fields.h"

namespace millimap {
namespace {

SmokeDensity Visibility(double v) {
  SmokeDensity d;
  d.visibility_m = v;
  return d;
}

TEST(SmokeDensityTest, VisibilityAndSootGiveTheExtinction) {
  // V = ln(20) / alpha: 3 m visibility is alpha = 2.9957 / 3 = 0.99858 /m.
  EXPECT_NEAR(Visibility(3.0).Extinction(), 0.998577, 1e-6);
  // alpha = K_m rho: 8.7 m^2/g x 0.1 g/m^3 = 0.87 /m.
  SmokeDensity soot;
  soot.soot_density_g_m3 = 0.1;
  EXPECT_NEAR(soot.Extinction(), 0.87, 1e-12);
  EXPECT_NEAR(VisibilityFromExtinction(ExtinctionFromVisibility(7.5)), 7.5, 1e-12);
}

TEST(SmokeDensityTest, InvalidDensitiesNameTheKey) {
  std::string error;
  EXPECT_FALSE(Visibility(0.0).IsValid(&error, "density"));
  EXPECT_NE(error.find("density.visibility_m"), std::string::npos) << error;
  SmokeDensity none;
  EXPECT_FALSE(none.IsValid(&error, "density"));
  SmokeOptions options;
  options.kind = SmokeOptions::Kind::kBoxes;
  SmokeBoxOptions box;
  box.size = {1, -2, 1};
  box.density = Visibility(5);
  options.boxes = {box, box};
  options.boxes[0].size = {1, 1, 1};
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("boxes[1].size"), std::string::npos) << error;
  EXPECT_THROW(CreateSmokeField(options), InputError);
}

TEST(UniformSmokeTest, OpticalDepthIsAlphaTimesLength) {
  UniformSmoke field(0.4);
  EXPECT_NEAR(field.OpticalDepth({0, 0, 0}, {3, 4, 0}, 0), 2.0, 1e-12);
  double segments[3];
  field.SegmentOpticalDepths({0, 0, 0}, {1, 0, 0}, 1.0, 0.5, 3, 0, segments);
  for (double s : segments) EXPECT_NEAR(s, 0.2, 1e-12);
}

TEST(BoxSmokeTest, OpticalDepthIsAlphaTimesChord) {
  // Box [0, 2] x [0, 2] x [0, 2], alpha 1.5 /m.
  BoxSmoke field({{{0, 0, 0}, {2, 2, 2}, 1.5}});
  // Straight through along x at y = z = 1: chord 2 m.
  EXPECT_NEAR(field.OpticalDepth({-1, 1, 1}, {5, 1, 1}, 0), 3.0, 1e-12);
  // Diagonal from corner to corner through the whole box: chord 2 sqrt(3).
  EXPECT_NEAR(field.OpticalDepth({-1, -1, -1}, {3, 3, 3}, 0), 1.5 * 2 * std::sqrt(3.0), 1e-12);
  // Starting inside at x = 0.5, ending outside: chord 1.5 m.
  EXPECT_NEAR(field.OpticalDepth({0.5, 1, 1}, {4, 1, 1}, 0), 2.25, 1e-12);
  // Passing beside the box: nothing.
  EXPECT_EQ(field.OpticalDepth({-1, 3, 1}, {5, 3, 1}, 0), 0.0);
  // Per-segment depths agree with OpticalDepth per segment and sum to the whole.
  double seg[13];
  const Eigen::Vector3d o(-1, 1, 1), d = Eigen::Vector3d(1, 0.1, 0.05).normalized();
  field.SegmentOpticalDepths(o, d, 0.2, 0.37, 13, 0, seg);
  double sum = 0;
  for (int i = 0; i < 13; ++i) {
    EXPECT_NEAR(seg[i],
                field.OpticalDepth(o + (0.2 + 0.37 * i) * d, o + (0.2 + 0.37 * (i + 1)) * d, 0),
                1e-12);
    sum += seg[i];
  }
  EXPECT_NEAR(sum, field.OpticalDepth(o + 0.2 * d, o + (0.2 + 0.37 * 13) * d, 0), 1e-12);
  EXPECT_GT(sum, 2.0);
  EXPECT_EQ(field.Extinction({1, 1, 1}, 0), 1.5);
  EXPECT_EQ(field.Extinction({3, 1, 1}, 0), 0.0);
}

TEST(BoxSmokeTest, OverlappingBoxesAdd) {
  BoxSmoke field({{{0, 0, 0}, {2, 2, 2}, 1.0}, {{1, 0, 0}, {3, 2, 2}, 0.5}});
  // Along x at y = z = 1 from -1 to 4: 2 m of alpha 1 plus 2 m of alpha 0.5.
  EXPECT_NEAR(field.OpticalDepth({-1, 1, 1}, {4, 1, 1}, 0), 3.0, 1e-12);
  EXPECT_EQ(field.MaxExtinction(0), 1.5);
  // Along a ray that meets only the second box beyond x = 2.5.
  EXPECT_EQ(field.MaxExtinctionAlong({0, 1, 1}, {1, 0, 0}, 2.5, 10, 0), 0.5);
  EXPECT_EQ(field.MaxExtinctionAlong({0, 5, 1}, {1, 0, 0}, 0, 10, 0), 0.0);
}

HotLayerOptions Layer() {
  HotLayerOptions o;
  o.density = Visibility(2.0);
  o.initial_height_m = 2.5;
  o.descent_rate_m_per_s = 0.01;
  o.min_height_m = 1.0;
  o.transition_m = 0.3;
  return o;
}

TEST(HotLayerSmokeTest, InterfaceDescendsAndStopsAtMinimum) {
  HotLayerSmoke field(Layer());
  EXPECT_NEAR(field.InterfaceHeight(0), 2.5, 1e-12);
  EXPECT_NEAR(field.InterfaceHeight(100), 1.5, 1e-12);
  EXPECT_NEAR(field.InterfaceHeight(1000), 1.0, 1e-12);
  const double alpha0 = ExtinctionFromVisibility(2.0);
  // At the interface the logistic is 1/2; at z = 2.0 m it is clear at t = 0 and full at 100 s.
  EXPECT_NEAR(field.Extinction({0, 0, 2.5}, 0), 0.5 * alpha0, 1e-12);
  EXPECT_LT(field.Extinction({0, 0, 2.0}, 0), 1e-3 * alpha0);
  EXPECT_GT(field.Extinction({0, 0, 2.0}, 100), 0.999 * alpha0);
  // The 10-90 % transition is 0.3 m thick: S = 0.9 at z_i + 0.15.
  EXPECT_NEAR(field.Extinction({0, 0, 2.65}, 0), 0.9 * alpha0, 1e-9);
}

TEST(HotLayerSmokeTest, ClosedFormOpticalDepthMatchesQuadrature) {
  HotLayerSmoke field(Layer());
  const Eigen::Vector3d a(0, 0, 0.5), b(4, 1, 2.9);
  // Midpoint rule with 200000 steps.
  const int n = 200000;
  double tau = 0;
  for (int i = 0; i < n; ++i) tau += field.Extinction(a + (i + 0.5) / n * (b - a), 30.0);
  tau *= (b - a).norm() / n;
  EXPECT_NEAR(field.OpticalDepth(a, b, 30.0), tau, 1e-8);
  // Vertical column from the floor far above the layer: about alpha0 (top - z_i).
  const double alpha0 = ExtinctionFromVisibility(2.0);
  EXPECT_NEAR(field.OpticalDepth({0, 0, 0}, {0, 0, 6}, 0), alpha0 * (6 - 2.5), 1e-6);
  // A level segment inside the layer: alpha0 * length.
  EXPECT_NEAR(field.OpticalDepth({0, 0, 2.9}, {3, 0, 2.9}, 100), 3 * alpha0 * 0.99999, 1e-4);
  // Segment depths agree with OpticalDepth per segment, for a rising and a level ray.
  for (const Eigen::Vector3d& dir : {Eigen::Vector3d(0.8, 0, 0.6), Eigen::Vector3d(1, 0, 0)}) {
    const Eigen::Vector3d o(0, 0, 2.4);
    double seg[40];
    field.SegmentOpticalDepths(o, dir, 0.3, 0.05, 40, 10.0, seg);
    for (int i = 0; i < 40; ++i) {
      EXPECT_NEAR(
          seg[i],
          field.OpticalDepth(o + (0.3 + i * 0.05) * dir, o + (0.3 + (i + 1) * 0.05) * dir, 10.0),
          1e-12);
    }
  }
  // Bound along a ray: the highest point decides, and it bounds every sample.
  const Eigen::Vector3d o(0, 0, 1.0), up = Eigen::Vector3d(0.6, 0, 0.8);
  const double bound = field.MaxExtinctionAlong(o, up, 0.0, 2.0, 30.0);
  for (double s = 0; s <= 2.0; s += 0.1) EXPECT_LE(field.Extinction(o + s * up, 30.0), bound);
  EXPECT_NEAR(bound, field.Extinction(o + 2.0 * up, 30.0), 1e-15);
  // Descending layer: more smoke on a level path at 2 m later.
  EXPECT_GT(field.OpticalDepth({0, 0, 2}, {5, 0, 2}, 100),
            10 * field.OpticalDepth({0, 0, 2}, {5, 0, 2}, 0));
}

}  // namespace
}  // namespace millimap
