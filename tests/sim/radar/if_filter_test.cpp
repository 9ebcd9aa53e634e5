#include "sim/radar/synthesis/if_filter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/radar/detection/radar_signal_chain.h"
#include "sim/radar/tracer/path_tracer.h"
#include "sim/scene/mesh/extrude.h"
#include "tests/sim/radar/radar_test_paths.h"

namespace millimap {
namespace {

TEST(IfFilterChain, HighPassCornersAndTheDecimationStopBand) {
  const RadarConfig config;  // HPF1 175 kHz, HPF2 350 kHz; fs 4.884 Msps, pass band 0.9 fs
  const IfFilterChain filter(config);
  // A first-order high-pass is 3 dB down at its corner; the other one adds its own response.
  auto hp = [](double f, double c) { return (f / c) * (f / c) / (1 + (f / c) * (f / c)); };
  for (double f : {175e3, 350e3, 1e6, 3e6}) {
    EXPECT_NEAR(filter.PowerGain(f), hp(f, 175e3) * hp(f, 350e3), 1e-12) << f;
  }
  EXPECT_NEAR(hp(175e3, 175e3), 0.5, 1e-12);
  EXPECT_NEAR(std::arg(filter.Response(175e3) / filter.Response(1e12)), M_PI / 4 + std::atan(2.0),
              1e-6);  // phase lead of j x / (1 + j x): pi/2 - atan(x) per stage, x = 1 and 1/2
  EXPECT_NEAR(filter.passband_edge_hz(), 0.9 * 4.884e6, 1e-6);
  EXPECT_EQ(filter.DecimationGain(0.9 * 4.884e6), 1.0);
  // Beyond the pass band, 60 dB down (the data sheet's anti-aliasing bound), and below 0 Hz too.
  EXPECT_NEAR(20 * std::log10(filter.DecimationGain(0.91 * 4.884e6)), -60, 1e-9);
  EXPECT_NEAR(20 * std::log10(filter.DecimationGain(5.3e6)), -60, 1e-9);
  EXPECT_NEAR(20 * std::log10(filter.DecimationGain(-1e3)), -60, 1e-9);
}

// Issue 13's case: the far wall of an empty corridor 11.35 m ahead, the radar 3 m up (floor and
// ceiling out of the way; here only the end wall, 2 m wide). Its beat frequency, 2 R S / c = 5.30
// MHz, lies beyond the complex sample rate and folds onto 0.42 MHz, 0.87 m; it used to give strong
// points there.
TEST(IfFilterChain, AReflectorBeyondTheIfBandIsAttenuatedAndGivesNoStrongNearPoint) {
  const RadarConfig config;
  ConstructionLibrary library;
  library.Add({"concrete_wall", SemanticClass::kWall, {{"concrete", 0.2}}, {}, 0.001});
  TriangleMesh mesh;
  AddBox({11.35f, -1, -1}, {11.55f, 1, 7}, "concrete_wall", "end", SemanticClass::kWall, &mesh);
  const auto scene = EmbreeScene::Create(mesh);
  PathTracerOptions options;
  options.max_bounces = 1;
  options.transmission = false;
  const RadarPathTracer tracer(*scene, library, config.CenterFrequencyHz(), options);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation().z() = 3.0;
  const std::vector<RadarPath> paths = tracer.Trace(pose, Eigen::Vector3d::Zero());
  // The end wall's specular echo: 60 dB down after the decimation filter, as documented.
  const RadarSignalChain chain(config);
  const RadarPath* echo = nullptr;
  for (const RadarPath& p : paths) {
    if (std::abs(p.length_m - 2 * 11.35) < 0.01 &&
        (echo == nullptr || std::abs(p.gain) > std::abs(echo->gain))) {
      echo = &p;
    }
  }
  ASSERT_NE(echo, nullptr);
  const PathPhasorModel model(config);
  EXPECT_NEAR(model.BeatHz(*echo), 5.30e6, 5e3);  // beyond fs = 4.884 MHz
  EXPECT_NEAR(10 * std::log10(model.FilteredPowerW(*echo) / model.ReceivedPowerW(*echo)), -60, 0.1);
  // Folded, it would have been strong: the same paths without the filter give points near
  // 0.87 m; with it, none there.
  RadarConfig unfiltered = config;
  unfiltered.if_chain.alias_rejection_db = 0;
  auto near_points = [&](const RadarConfig& c) {
    int n = 0;
    for (const RadarPoint& p : RadarSignalChain(c).ProcessFrame(paths, 3).points) {
      const double range = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
      n += range > 0.6 && range < 1.4 && p.snr_db > 15;
    }
    return n;
  };
  EXPECT_GT(near_points(unfiltered), 0);
  EXPECT_EQ(near_points(config), 0);
}

}  // namespace
}  // namespace millimap
