#include "sim/radar/synthesis/layered_range_spectra.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sim/materials/construction_response.h"
#include "sim/radar/detection/range_doppler.h"
#include "sim/radar/synthesis/if_synthesis.h"
#include "sim/radar/synthesis/range_doppler_synthesis.h"
#include "tests/sim/radar/radar_test_paths.h"

namespace millimap {
namespace {

ConstructionLibrary Library() {
  ConstructionLibrary library;
  library.Add({"stud_wall",
               SemanticClass::kWall,
               {{"plasterboard", 0.0125}, {"air", 0.075}, {"plasterboard", 0.0125}},
               {},
               0.0});
  library.Add({"wide_stud_wall",
               SemanticClass::kWall,
               {{"plasterboard", 0.0125}, {"air", 0.2}, {"plasterboard", 0.0125}},
               {},
               0.0});
  library.Add({"metal", SemanticClass::kOther, {{"metal", 0.002}}, {}, 0.0});
  return library;
}

// A flat-plate echo at `range` whose last reflection is `name` at `incidence` with TE share `te`,
// its gain holding that reflection at the carrier, as the tracer makes it.
RadarPath LayeredEcho(const RadarConfig& config, const ConstructionLibrary& library,
                      const std::string& name, int32_t index, double range, double incidence,
                      double te) {
  const Construction& c = *library.Find(name);
  const double f_c = config.CenterFrequencyHz();
  const std::complex<double> r =
      te * ConstructionCoefficients(c, f_c, incidence, Polarization::kTE).reflection +
      (1 - te) * ConstructionCoefficients(c, f_c, incidence, Polarization::kTM).reflection;
  RadarPath p = testing::FlatPlate(config, range, 1.0);
  p.gain *= r;
  p.departure = p.arrival = testing::Direction(0.2, 0.05);
  p.last_reflection = {index, incidence, te, r};
  return p;
}

RangeDopplerCube BothFfts(const RadarConfig& config, const AdcCube& adc) {
  const RangeDopplerProcessor processor(config);
  RangeDopplerCube cube = processor.RangeFft(adc);
  processor.DopplerFft(&cube);
  return cube;
}

// The time-domain reference of paths at their carrier gain: every ADC sample, both FFTs.
RangeDopplerCube DirectCube(const RadarConfig& config, const std::vector<RadarPath>& paths) {
  return BothFfts(config, SynthesizeDirect(config, paths));
}

// The time-domain reference: every ADC sample of the path times H_n = conj(R(f_n) / r(f_c)),
// through the range and Doppler FFTs.
RangeDopplerCube DirectCube(const RadarConfig& config, const ConstructionLibrary& library,
                            const std::string& name, const RadarPath& path) {
  const int samples = config.profile.adc_samples;
  std::vector<double> f(samples);
  for (int n = 0; n < samples; ++n) {
    f[n] = config.profile.start_frequency_ghz * 1e9 +
           config.SlopeHzPerS() *
               (config.profile.adc_start_time_us * 1e-6 + n / config.SampleRateHz());
  }
  const ConstructionResponse response(*library.Find(name), f);
  std::vector<std::complex<double>> te, tm;
  response.Reflection(path.last_reflection.incidence_rad, Polarization::kTE, &te);
  response.Reflection(path.last_reflection.incidence_rad, Polarization::kTM, &tm);
  AdcCube adc = SynthesizeDirect(config, {path});
  const double s = path.last_reflection.te_share;
  for (int v = 0; v < adc.channels; ++v) {
    for (int l = 0; l < adc.chirps; ++l) {
      for (int n = 0; n < samples; ++n) {
        const std::complex<double> h =
            std::conj((s * te[n] + (1 - s) * tm[n]) / path.last_reflection.coefficient);
        adc.at(v, l, n) = std::complex<float>(std::complex<double>(adc.at(v, l, n)) * h);
      }
    }
  }
  return BothFfts(config, adc);
}

TEST(LayeredRangeSpectra, OnlyLayeredConstructionsGetTables) {
  const RadarConfig config;
  const ConstructionLibrary library = Library();
  const LayeredRangeSpectra spectra({"stud_wall", "metal"}, library, config);
  EXPECT_EQ(spectra.layered_constructions(), 1u);  // metal reflects -1 across the band
  EXPECT_TRUE(spectra.Applies({0, 0.1, 1, {0.2, 0.1}}));
  EXPECT_FALSE(spectra.Applies({1, 0.1, 1, {-1, 0}}));
  EXPECT_FALSE(spectra.Applies({-1, 0.1, 1, {0.2, 0.1}}));
}

// The tables are built angle by angle on several threads: the same values as on one.
TEST(LayeredRangeSpectra, TablesBuiltOnThreeThreadsEqualThoseBuiltOnOne) {
  const RadarConfig config;
  const ConstructionLibrary library = Library();
  const LayeredRangeSpectra one({"stud_wall", "wide_stud_wall"}, library, config, 1);
  const LayeredRangeSpectra three({"stud_wall", "wide_stud_wall"}, library, config, 3);
  std::vector<std::complex<float>> a(33), b(33);
  for (int32_t construction : {0, 1}) {
    for (double incidence_deg : {0.0, 17.3, 44.95, 71.2, 89.9}) {
      const PathReflection reflection{construction, incidence_deg * M_PI / 180, 0.4, {0.3, -0.2}};
      one.Taps(reflection, 0.1237, 20, 33, a.data());
      three.Taps(reflection, 0.1237, 20, 33, b.data());
      for (size_t j = 0; j < a.size(); ++j) {
        EXPECT_EQ(a[j], b[j]) << construction << " " << incidence_deg << " bin " << j;
      }
      EXPECT_GT(std::abs(a[12]), 0);  // bins around the peak (bin 31.7) are tabulated
    }
  }
}

// The tabulated spectrum, interpolated in angle and frequency, against the time-domain product of
// every sample with H_n, through both FFTs, for stud-wall echoes at a few incidences.
TEST(LayeredRangeSpectra, FastSynthesisEqualsTheSampleBySampleSpectrum) {
  const RadarConfig config;
  const ConstructionLibrary library = Library();
  const LayeredRangeSpectra spectra({"stud_wall"}, library, config);
  for (const double incidence_deg : {0.0, 23.37, 51.04}) {
    const RadarPath path =
        LayeredEcho(config, library, "stud_wall", 0, 3.02, incidence_deg * M_PI / 180, 0.7);
    const RangeDopplerCube direct = DirectCube(config, library, "stud_wall", path);
    RangeDopplerCube fast = direct;
    std::fill(fast.data.begin(), fast.data.end(), std::complex<float>(0, 0));
    AddPathRangeDopplerSpectra(config, {path}, &fast, 0.0, LayeredSynthesis{&spectra, 0.0});
    double peak = 0, diff = 0;
    for (size_t i = 0; i < direct.data.size(); ++i) {
      peak = std::max(peak, double(std::abs(direct.data[i])));
      diff = std::max(diff, double(std::abs(direct.data[i] - fast.data[i])));
    }
    EXPECT_LT(diff, 5e-3 * peak) << incidence_deg << " deg";
  }
}

// Known answer: a partition of two 12.5 mm plasterboard sheets on a 200 mm cavity, at normal
// incidence. The back sheet's echo lies (n_pb 12.5 mm + 200 mm) behind the front one in range,
// n_pb = sqrt(2.73) (ITU-R P.2040): 5.3 bins of 40.9 mm, resolved by the Blackman window (main
// lobe +-3.2 bins), about |T_sheet|^2 (-13.6 dB, two passes at -6.8 dB) times the ratio of the
// sheets' reflections below the front echo. At the carrier alone there is no second echo.
TEST(LayeredRangeSpectra, ABackSheetEchoAppearsBehindTheFrontOne) {
  const RadarConfig config;
  const ConstructionLibrary library = Library();
  const LayeredRangeSpectra spectra({"wide_stud_wall"}, library, config);
  const double range = 60 * config.RangeBinSize();
  const RadarPath path = LayeredEcho(config, library, "wide_stud_wall", 0, range, 0.0, 1.0);
  auto profile = [&](const LayeredRangeSpectra* s) {
    RangeDopplerCube cube;
    cube.channels = config.NumVirtual();
    cube.doppler_bins = config.DopplerFftSize();
    cube.range_bins = config.RangeFftSize();
    cube.data.assign(size_t(cube.channels) * cube.doppler_bins * cube.range_bins, {0, 0});
    AddPathRangeDopplerSpectra(config, {path}, &cube, 0.0, LayeredSynthesis{s, 0.0});
    std::vector<double> p(cube.range_bins);
    for (int k = 0; k < cube.range_bins; ++k) p[k] = std::abs(cube.at(0, 0, k));
    return p;
  };
  const std::vector<double> layered = profile(&spectra), carrier = profile(nullptr);
  const double echo_offset = (std::sqrt(2.73) * 0.0125 + 0.2) / config.RangeBinSize();
  EXPECT_NEAR(echo_offset, 5.4, 0.1);
  // The strongest bin beyond the main lobe, within 2 bins of the expected echo.
  int best = 64;
  for (int k = 64; k < 72; ++k)
    if (layered[k] > layered[best]) best = k;
  EXPECT_NEAR(best, 60 + echo_offset, 1.5);
  const double front = *std::max_element(layered.begin() + 57, layered.begin() + 63);
  const double back_db = 20 * std::log10(layered[best] / front);
  EXPECT_GT(back_db, -20);
  EXPECT_LT(back_db, -8);
  // Carrier only: the Blackman sidelobes, 58 dB down, and nothing more.
  const double carrier_front = *std::max_element(carrier.begin() + 57, carrier.begin() + 63);
  EXPECT_LT(20 * std::log10(carrier[best] / carrier_front), -55);
}

// The envelope's bound leaves out only bins below the amplitude asked for, and it narrows: on
// random reflections of both walls (incidence, TE share, carrier coefficient, beat, amplitude),
// every bin of the 33 tabulated whose |Y| reaches the amplitude lies inside the narrowed span.
TEST(LayeredRangeSpectra, NarrowingKeepsEveryBinThatReachesTheAmplitude) {
  const RadarConfig config;
  const ConstructionLibrary library = Library();
  const LayeredRangeSpectra spectra({"stud_wall", "wide_stud_wall"}, library, config);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const int width = LayeredRangeSpectra::kBinsBelow + LayeredRangeSpectra::kBinsAbove + 1;
  std::vector<std::complex<float>> y(width);  // |Y|: the taps without their phase
  double narrowed_bins = 0;
  const int trials = 2000;
  for (int t = 0; t < trials; ++t) {
    const PathReflection reflection{static_cast<int32_t>(t % 2), u(rng) * M_PI / 2, u(rng),
                                    std::polar(0.05 + 0.9 * u(rng), 2 * M_PI * u(rng))};
    const double cycles = 0.05 + 0.4 * u(rng);
    const int center = static_cast<int>(std::lround(cycles * config.RangeFftSize()));
    const int first = center - LayeredRangeSpectra::kBinsBelow;
    spectra.Taps(reflection, cycles, first, width, y.data());
    double peak = 0;
    for (const auto& v : y) peak = std::max(peak, double(std::abs(v)));
    const double amplitude = peak * std::pow(10.0, -4 * u(rng));  // 0 to 80 dB under the peak
    int narrowed_first = first, count = width;
    spectra.NarrowToBinsAbove(reflection, cycles, amplitude, &narrowed_first, &count);
    ASSERT_GE(count, 1) << "trial " << t << ": the peak itself reaches the amplitude";
    for (int j = 0; j < width; ++j) {
      const bool inside = first + j >= narrowed_first && first + j < narrowed_first + count;
      if (std::abs(y[j]) >= amplitude) {
        EXPECT_TRUE(inside) << "trial " << t << " bin " << j;
      }
    }
    narrowed_bins += count;
  }
  EXPECT_LT(narrowed_bins / trials, 0.8 * width);  // it does leave bins out
  int first = 10, count = width;
  spectra.NarrowToBinsAbove({0, 0.3, 0.5, {0.4, 0}}, 0.1, 0.0, &first, &count);
  EXPECT_EQ(first, 10);  // nothing asked: nothing narrowed
  EXPECT_EQ(count, width);
}

// The whole pass on random paths, layered and not, with the signal chain's kind of tolerance:
// the sum of the paths' exact spectra (every ADC sample, both FFTs) to within what the tables'
// interpolation and the truncation at the tolerance allow.
TEST(LayeredRangeSpectra, RandomPathsWithAToleranceEqualTheDirectSynthesis) {
  const RadarConfig config;
  const ConstructionLibrary library = Library();
  const std::vector<std::string> names = {"stud_wall", "wide_stud_wall"};
  const LayeredRangeSpectra spectra(names, library, config);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<RadarPath> paths;
  RangeDopplerCube direct;
  for (int i = 0; i < 24; ++i) {
    const int32_t index = i % 3 == 2 ? -1 : i % 3;  // every third path has no layered reflection
    const std::string& name = names[std::max(index, 0)];
    RadarPath path = LayeredEcho(config, library, name, std::max(index, 0), 1 + 7 * u(rng),
                                 u(rng) * 1.4, u(rng));
    path.gain *= std::pow(10.0, -2 * u(rng));  // 0 to 40 dB weaker
    path.departure = path.arrival = testing::Direction(u(rng) - 0.5, 0.1 * (u(rng) - 0.5));
    path.doppler_hz = 400 * (u(rng) - 0.5);
    if (index < 0) path.last_reflection.construction = -1;
    const RangeDopplerCube one =
        index < 0 ? DirectCube(config, {path}) : DirectCube(config, library, name, path);
    if (direct.data.empty()) {
      direct = one;
    } else {
      for (size_t c = 0; c < one.data.size(); ++c) direct.data[c] += one.data[c];
    }
    paths.push_back(path);
  }
  double peak = 0;
  for (const auto& v : direct.data) peak = std::max(peak, double(std::abs(v)));
  const double tolerance = 1e-5 * peak;
  RangeDopplerCube fast = direct;
  std::fill(fast.data.begin(), fast.data.end(), std::complex<float>(0, 0));
  AddPathRangeDopplerSpectra(config, paths, &fast, tolerance, LayeredSynthesis{&spectra, 0.0});
  double diff = 0;
  for (size_t c = 0; c < direct.data.size(); ++c) {
    diff = std::max(diff, double(std::abs(direct.data[c] - fast.data[c])));
  }
  EXPECT_LT(diff, 5e-3 * peak);
  EXPECT_GT(diff, 0);  // the comparison has something to compare
}

}  // namespace
}  // namespace millimap
