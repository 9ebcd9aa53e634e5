#include "sim/radar/synthesis/ti_range_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "sim/radar/detection/range_doppler.h"
#include "sim/radar/synthesis/range_profile_simulator.h"
#include "sim/scene/mesh/extrude.h"

namespace millimap {
namespace {

TEST(TiRangeProfile, MeanLog2MagnitudeInQ9AsDecibels) {
  // 8 channels, 2 bins. Bin 0: |X| = 2^10 on every channel: log2 10, Q9 5120, 5120 * 20 log10(2)
  // / 512 = 60.206 dB. Bin 1: half the channels at 2^12, half at 2^8: mean log2 10 again; a
  // channel under one code counts 0 (the HWA's unsigned log2), so 4 channels at 2^12 and 4 at
  // 0.5 give mean log2 6: 36.12 dB.
  TiRangeProfileScaling scaling;
  std::vector<std::complex<double>> x(16);
  for (int v = 0; v < 8; ++v) {
    x[v * 2 + 0] = std::polar(1024.0, 0.3 * v);
    x[v * 2 + 1] = v < 4 ? std::complex<double>(4096, 0) : std::complex<double>(256, 0);
  }
  auto p = TiRangeProfileDb(x, 8, 2, scaling);
  EXPECT_NEAR(p[0], 60.206, 1e-3);
  EXPECT_NEAR(p[1], 60.206, 1e-3);
  for (int v = 4; v < 8; ++v) x[v * 2 + 1] = 0.5;
  p = TiRangeProfileDb(x, 8, 2, scaling);
  EXPECT_NEAR(p[1], 6 * 6.0206, 1e-3);
  // Q9 steps: 1/512 of a factor of 2, 0.01176 dB.
  x.assign(16, std::complex<double>(1024 * std::pow(2.0, 0.3 / 512), 0));
  p = TiRangeProfileDb(x, 8, 2, scaling);
  EXPECT_NEAR(p[0], 60.206, 1e-3);  // rounded to the Q9 step below
}

TEST(TiRangeProfile, ScalingFollowsTheDemosFixedPoint) {
  TiRangeProfileScaling s;
  // A full-scale tone (+1 dBm = 1.2589 mW) is 2^15 codes, a quarter of it after the range FFT's
  // two scaled stages (times the window sum, applied by the caller).
  EXPECT_NEAR(s.RangeCodesPerSqrtW() * std::sqrt(1.2589254e-3), 8192, 0.01);
  EXPECT_DOUBLE_EQ(s.DopplerScale(), 1.0 / 8);  // 16 loops: 3 of 4 stages scaled
  EXPECT_EQ(s.SumFftSize(), 8);
  s.virtual_channels = 12;
  EXPECT_EQ(s.SumFftSize(), 16);
  std::string error;
  s.doppler_fft_size = 12;
  EXPECT_FALSE(s.IsValid(&error));
  EXPECT_NE(error.find("doppler_fft_size"), std::string::npos);
}

TEST(TiRangeProfile, ThermalFloorIsTheExpectedLog2OfRayleighNoise) {
  // No path reaches the radar (one small box 30 m behind it): every bin is thermal noise. At the
  // zero-Doppler bin its rms is sigma = sqrt(k T fs F G) * 2^15 / sqrt(P_fs) / 4 * sqrt(sum w^2)
  // * sqrt(sum_l w_l^2) * 2 / 16 codes, and for circular Gaussian noise E[log2 |X|] =
  // log2 sigma - gamma / (2 ln 2) (gamma = 0.5772, Euler's constant), with a spread of
  // pi / (2 sqrt 6) / ln 2 = 0.93 (5.6 dB) per channel. Mean over 4 profiles of 256 bins of 8
  // channels (neighbouring bins correlate through the window): within 0.3 dB of 20 log10(2)
  // times that (about 4 standard errors).
  TriangleMesh mesh;
  AddBox({-31, -0.1f, -0.1f}, {-30, 0.1f, 0.1f}, "slab", "box", SemanticClass::kWall, &mesh);
  const auto scene = EmbreeScene::Create(mesh);
  ConstructionLibrary library;
  library.Add({"slab", SemanticClass::kWall, {{"concrete", 0.2}}, {}, 0.0});
  const RadarConfig config;
  const RangeProfileSimulator simulator(*scene, library, config, RangeProfileOptions{});
  double mean_db = 0;
  for (uint64_t seed = 5; seed < 9; ++seed) {
    const std::vector<float> p = simulator.Profile(Eigen::Isometry3d::Identity(), seed);
    mean_db += std::accumulate(p.begin(), p.end(), 0.0) / p.size() / 4;
  }
  double sum_w2 = 0, loop_w2 = 0;
  for (float w : HannWindow(config.profile.adc_samples)) sum_w2 += double(w) * w;
  for (float w : HannWindow(config.frame.loops)) loop_w2 += double(w) * w;
  const double noise_w = config.NoisePowerW() * std::pow(10.0, config.profile.rx_gain_db / 10);
  const double sigma = std::sqrt(noise_w) * 32768 / std::sqrt(1.2589254e-3) / 4 *
                       std::sqrt(sum_w2) * std::sqrt(loop_w2) * 2.0 / 16;
  const double expected = 6.0206 * (std::log2(sigma) - 0.5772157 / (2 * std::log(2.0)));
  EXPECT_NEAR(mean_db, expected, 0.3) << "sigma " << sigma << " codes";
}

}  // namespace
}  // namespace millimap
