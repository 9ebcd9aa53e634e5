#include "sim/radar/detection/radar_signal_chain.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/radar/synthesis/range_domain_synthesis.h"
#include "tests/sim/radar/radar_test_paths.h"

namespace millimap {
namespace {

constexpr double kDeg = M_PI / 180.0;

double AzimuthOf(const RadarPoint& p) { return std::atan2(p.y, p.x); }
double RangeOf(const RadarPoint& p) { return std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z); }

// TI's peak grouping along range and Doppler (peakGrouping 1 1 1): one reflector, one point.
// The bundled profile groups along Doppler only, as its TI cfg does (see the test below it).
RadarConfig FullyGrouped() {
  RadarConfig config;
  config.processing.peak_grouping_range = true;
  return config;
}

TEST(RadarSignalChain, OnePointTargetGivesOneDetectionAtItsRangeAndAzimuth) {
  const RadarConfig config = FullyGrouped();
  const RadarSignalChain chain(config);
  const double range = 3.1, azimuth = 20 * kDeg;
  RadarPath target = testing::PointTarget(config, range, azimuth);
  target.bounces = 1;
  target.last_element = 42;
  target.last_class = SemanticClass::kDoor;
  const RadarDetections frame = chain.ProcessFrame({target}, 5);
  ASSERT_EQ(frame.points.size(), 1u) << frame.ToString();
  const RadarPoint& p = frame.points[0];
  EXPECT_NEAR(RangeOf(p), range, config.RangeResolution()) << p.ToString();
  EXPECT_NEAR(AzimuthOf(p), azimuth, 2 * kDeg) << p.ToString();
  EXPECT_NEAR(p.velocity, 0.0, 1e-6);
  EXPECT_FALSE(p.is_ghost);
  EXPECT_EQ(p.bounces, 1);
  EXPECT_EQ(p.element, 42u);
  EXPECT_EQ(p.semantic_class, SemanticClass::kDoor);
  EXPECT_TRUE(frame.range_profile.empty());  // ProcessFrame leaves it to RangeProfile()
  EXPECT_EQ(chain.RangeProfile({target}, 5).size(), 256u);
}

// Without range grouping (the bundled profile's peakGrouping 1 0 1, as in TI's cfg for it), every
// range cell that clears CFAR is a point. The Blackman window of 240 samples in a 256-point FFT
// has nulls at k x 256 / 240 bins from the peak beyond its main lobe (to 3.2 bins); its first
// sidelobes (to 4.27 bins) are 58 dB down: a strong reflector fills its main lobe and no more.
// Doppler grouping still keeps one Doppler bin, and the strongest point sits at the true range.
TEST(RadarSignalChain, WithoutRangeGroupingAReflectorSpreadsOverItsRangeLobesOnly) {
  const RadarConfig config;
  ASSERT_FALSE(config.processing.peak_grouping_range);
  const RadarSignalChain chain(config);
  const double range = 3.1, azimuth = 20 * kDeg;
  const RadarDetections frame =
      chain.ProcessFrame({testing::PointTarget(config, range, azimuth)}, 5);
  ASSERT_GE(frame.points.size(), 2u) << frame.ToString();
  ASSERT_LE(frame.points.size(), 7u) << frame.ToString();
  const double true_bin = range / config.RangeBinSize();
  size_t strongest = 0;
  for (size_t i = 0; i < frame.points.size(); ++i) {
    EXPECT_LE(std::abs(frame.cells[i].range_bin - true_bin), 3.2) << frame.points[i].ToString();
    EXPECT_EQ(frame.cells[i].doppler_bin, frame.cells[0].doppler_bin);
    EXPECT_NEAR(AzimuthOf(frame.points[i]), azimuth, 2 * kDeg) << frame.points[i].ToString();
    if (frame.points[i].snr_db > frame.points[strongest].snr_db) strongest = i;
  }
  EXPECT_LE(std::abs(frame.cells[strongest].range_bin - true_bin), 0.5);
}

TEST(RadarSignalChain, MovingTargetHasItsRadialVelocityAndMultipathIsAGhost) {
  const RadarConfig config = FullyGrouped();
  const RadarSignalChain chain(config);
  RadarPath target = testing::PointTarget(config, 2.5, -10 * kDeg);
  // Receding at 2 m/s: f_D = -2 v / lambda (positive f_D approaches, radar_path.h).
  const double v = 2.0;
  target.doppler_hz = -2 * v / (kSpeedOfLight / config.CenterFrequencyHz());
  target.bounces = 2;
  const RadarDetections frame = chain.ProcessFrame({target}, 9);
  ASSERT_EQ(frame.points.size(), 1u) << frame.ToString();
  EXPECT_NEAR(frame.points[0].velocity, v, config.VelocityResolution() / 2);
  EXPECT_TRUE(frame.points[0].is_ghost);
  // TDM-MIMO Doppler compensation keeps the azimuth right for a moving target.
  EXPECT_NEAR(AzimuthOf(frame.points[0]), -10 * kDeg, 2 * kDeg);
}

TEST(RadarSignalChain, TwoTargetsMergeWithinTheAngularResolutionAndSeparateBeyondIt) {
  // 8 virtual elements at lambda/2: the beam is about 2 / 8 rad in sin(azimuth) (~15 deg).
  const RadarConfig config = FullyGrouped();
  const RadarSignalChain chain(config);
  const double range = 3.0;
  const RadarDetections apart =
      chain.ProcessFrame({testing::PointTarget(config, range, 20 * kDeg),
                          testing::PointTarget(config, range, -20 * kDeg)},
                         1);
  ASSERT_EQ(apart.points.size(), 2u) << apart.ToString();
  EXPECT_NEAR(std::abs(AzimuthOf(apart.points[0])), 20 * kDeg, 2 * kDeg);
  EXPECT_NEAR(AzimuthOf(apart.points[0]) + AzimuthOf(apart.points[1]), 0.0, 3 * kDeg);
  const RadarDetections close = chain.ProcessFrame({testing::PointTarget(config, range, 3 * kDeg),
                                                    testing::PointTarget(config, range, -3 * kDeg)},
                                                   1);
  ASSERT_EQ(close.points.size(), 1u) << close.ToString();
  EXPECT_NEAR(AzimuthOf(close.points[0]), 0.0, 3 * kDeg);
}

// Radar equation for a flat plate at normal incidence, R on a range-bin centre, boresight:
//   P_rx = P_tx G0^2 |Gamma lambda / (4 pi 2R)|^2 |H|^2   (radar_path.h, image method; H the IF
//                                                           filters at the beat, if_filter.h)
//   SNR per ADC sample = P_rx / (k T fs F)                          (the RX gain scales both)
//   SNR in the range-Doppler cell = SNR_sample * N_adc * g_r * L * g_d,
// with the coherent gains N_adc = 240 samples and L = 16 loops, less the window losses
// g = (sum w)^2 / (N sum w^2) (Blackman 0.58, Hann 0.667). The detection matrix averages log2
// |X| over the 8 channels: on the plate's cell that is log2 |A| (its SNR is high), on a noise cell
// the mean of log2 of Rayleigh magnitudes, log2 sigma - gamma / (2 ln 2) (gamma = 0.5772, Euler's
// constant), so the CFAR noise estimate lies gamma 10 log10(e) = 2.51 dB under the mean noise
// power and the reported SNR is that much higher.
TEST(RadarSignalChain, FlatPlateSnrFollowsTheRadarEquationWithProcessingGain) {
  const RadarConfig config = FullyGrouped();
  const RadarSignalChain chain(config);
  const int bin = 70;
  const double range = bin * config.RangeBinSize();  // 2.86 m
  const double gamma = 0.01;
  const RadarPath plate = testing::FlatPlate(config, range, gamma);
  const double beat = config.SlopeHzPerS() * plate.length_m / kSpeedOfLight;
  const double snr_sample =
      ReceivedPower(config, plate) * IfFilterChain(config).PowerGain(beat) / config.NoisePowerW();
  const double gain = config.profile.adc_samples *
                      WindowSnrGain(WindowSamples(kBlackmanWindow, 240)) * config.frame.loops *
                      WindowSnrGain(HannWindow(16));
  const double log_bias_db = 0.5772157 * 10 * std::log10(std::exp(1.0));
  const double expected_db = 10 * std::log10(snr_sample * gain) + log_bias_db;
  double mean_db = 0;
  const int seeds = 6;
  for (int seed = 0; seed < seeds; ++seed) {
    const RadarDetections frame = chain.ProcessFrame({plate}, seed);
    ASSERT_EQ(frame.points.size(), 1u) << frame.ToString();
    EXPECT_EQ(frame.cells[0].range_bin, bin);
    mean_db += frame.points[0].snr_db / seeds;
  }
  EXPECT_GT(expected_db, 15);  // a plate that is clear of the noise, below any sidelobe trouble
  EXPECT_NEAR(mean_db, expected_db, 1.0) << "expected " << expected_db << " dB";
}

// TI's xWR14xx detection matrix: log2 |X| of every channel, summed by an FFT of 2^ceil(log2 V)
// points that halves at every stage: the mean for 8 channels, the sum / 16 for 12.
TEST(RadarSignalChain, DetectionMatrixIsTheHwaSumOfLog2MagnitudesAndTheWindowsTheDemos) {
  for (const int tx : {2, 3}) {
    RadarConfig config;
    if (tx == 3) {
      config.frame.tx_order = {0, 2, 1};
      config.channels.tx_mask = 7;
    }
    const RangeDopplerProcessor processor(config);
    RangeDopplerCube cube;
    cube.channels = config.NumVirtual();
    cube.doppler_bins = 16;
    cube.range_bins = 256;
    cube.data.assign(size_t(cube.channels) * 16 * 256, {1.0f, 0.0f});
    double sum_log2 = 0;
    for (int v = 0; v < cube.channels; ++v) {
      const double magnitude = std::pow(2.0, v % 4);  // 1, 2, 4, 8, ...
      cube.at(v, 3, 100) = std::polar(float(magnitude), 0.3f * v);
      sum_log2 += v % 4;
    }
    const DetectionMatrix m = processor.DetectionMatrixOf(cube);
    const double divisor = tx == 2 ? 8 : 16;
    EXPECT_NEAR(m.at(3, 100), sum_log2 / divisor, 1e-5) << tx << " TX";
    EXPECT_NEAR(m.at(3, 101), 0.0, 1e-6);  // |X| = 1 everywhere else
  }
  // The windows: Blackman 0.42 - 0.5 cos(2 pi n / 239) + 0.08 cos(4 pi n / 239) on the 240 ADC
  // samples, Hann 0.5 - 0.5 cos(2 pi n / 15) on the 16 loops.
  const RangeDopplerProcessor processor{RadarConfig{}};
  for (int n : {0, 17, 120, 239}) {
    const double phi = 2 * M_PI * n / 239;
    EXPECT_NEAR(processor.range_window()[n], 0.42 - 0.5 * std::cos(phi) + 0.08 * std::cos(2 * phi),
                1e-7);
  }
  for (int n : {0, 4, 15}) {
    EXPECT_NEAR(processor.doppler_window()[n], 0.5 - 0.5 * std::cos(2 * M_PI * n / 15), 1e-7);
  }
}

// The bundled profile's cfg asks for no Doppler-direction CFAR; where a cfg does, cells must clear
// it too, so a strict Doppler threshold removes detections.
TEST(RadarSignalChain, DopplerCfarRunsOnlyWhereTheCfgAsksForIt) {
  EXPECT_FALSE(RadarConfig().cfar_doppler.enabled);
  RadarConfig config = FullyGrouped();
  const std::vector<RadarPath> paths = {testing::PointTarget(config, 2.0, 0.1),
                                        testing::PointTarget(config, 4.5, -0.3)};
  const size_t range_only = RadarSignalChain(config).ProcessFrame(paths, 6).points.size();
  config.cfar_doppler.enabled = true;
  config.cfar_doppler.threshold_ti = 512 * 100;  // 100 log2 units over the Doppler neighbours
  EXPECT_EQ(range_only, 2u);
  EXPECT_EQ(RadarSignalChain(config).ProcessFrame(paths, 6).points.size(), 0u);
}

// The primary ghost label: a point is a ghost when most of its cell's power came over paths of two
// or more bounces; its other labels come from the path that brings most.
TEST(RadarSignalChain, GhostLabelIsTheMultipathShareOfTheCellPower) {
  const RadarConfig config = FullyGrouped();
  const RadarSignalChain chain(config);
  for (const bool multipath_stronger : {false, true}) {
    RadarPath direct = testing::PointTarget(config, 3.0, 0.2, 0, multipath_stronger ? 1.0 : 3.0);
    RadarPath ghost = testing::PointTarget(config, 3.0, 0.2, 0, multipath_stronger ? 3.0 : 1.0);
    direct.bounces = 1;
    direct.last_element = 5;
    ghost.bounces = 3;
    ghost.last_element = 9;
    ghost.length_m += 0.3 * config.RangeBinSize();  // within the cell's main lobe
    const RadarDetections frame = chain.ProcessFrame({direct, ghost}, 2);
    ASSERT_EQ(frame.points.size(), 1u) << frame.ToString();
    EXPECT_EQ(frame.points[0].is_ghost, multipath_stronger);
    EXPECT_EQ(frame.points[0].bounces, multipath_stronger ? 3 : 1);
    EXPECT_EQ(frame.points[0].element, multipath_stronger ? 9u : 5u);
  }
}

TEST(RadarSignalChain, PointsBeyondTheSensingRadiusAreDropped) {
  const RadarConfig config = FullyGrouped();
  const RadarSignalChain chain(config);
  const RadarDetections frame = chain.ProcessFrame(
      {testing::PointTarget(config, 7.0, 0, 0, 20.0), testing::PointTarget(config, 4.0, 0.3)}, 2);
  ASSERT_EQ(frame.points.size(), 1u) << frame.ToString();
  EXPECT_NEAR(RangeOf(frame.points[0]), 4.0, 0.05);
}

TEST(RadarSignalChain, NoiseAloneGivesFewFalseAlarmsAndTheSameSeedTheSameFrame) {
  const RadarConfig config;
  const RadarSignalChain chain(config);
  const RadarDetections a = chain.ProcessFrame({}, 77);
  EXPECT_LE(a.points.size(), 2u) << a.ToString();
  const RadarDetections b = chain.ProcessFrame({}, 77);
  EXPECT_EQ(a.range_profile, b.range_profile);
}

TEST(RadarSignalChain, FastFrameEqualsTheTimeDomainFrame) {
  const RadarConfig config = FullyGrouped();
  const RadarSignalChain chain(config);
  const std::vector<RadarPath> paths = {testing::PointTarget(config, 1.7, 0.4),
                                        testing::PointTarget(config, 3.3, -0.2, 0, 0.1)};
  const RadarDetections fast = chain.ProcessFrame(paths, 21);
  const RadarDetections slow = chain.Process(SynthesizeFrame(config, paths, 21), paths);
  ASSERT_EQ(fast.points.size(), slow.points.size());
  ASSERT_EQ(fast.points.size(), 2u);
  for (size_t i = 0; i < fast.points.size(); ++i) {
    EXPECT_NEAR(fast.points[i].x, slow.points[i].x, 1e-4);
    EXPECT_NEAR(fast.points[i].y, slow.points[i].y, 1e-4);
    EXPECT_NEAR(fast.points[i].snr_db, slow.points[i].snr_db, 0.01);
  }
  // The range profile from the range-domain synthesis.
  const std::vector<float> profile = chain.RangeProfile(paths, 21);
  ASSERT_EQ(profile.size(), slow.range_profile.size());
  for (size_t k = 0; k < profile.size(); ++k) {
    EXPECT_NEAR(profile[k], slow.range_profile[k], 1e-3 * slow.range_profile[k]);
  }
}

TEST(RadarSignalChain, ElevatedTxGivesElevation) {
  RadarConfig config = FullyGrouped();
  config.frame.tx_order = {0, 2, 1};
  config.channels.tx_mask = 7;
  const RadarSignalChain chain(config);
  const RadarDetections frame =
      chain.ProcessFrame({testing::PointTarget(config, 3.0, 10 * kDeg, 15 * kDeg)}, 4);
  ASSERT_EQ(frame.points.size(), 1u) << frame.ToString();
  EXPECT_NEAR(std::asin(frame.points[0].z / RangeOf(frame.points[0])), 15 * kDeg, 3 * kDeg);
}

}  // namespace
}  // namespace millimap
