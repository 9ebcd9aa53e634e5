#include "sim/radar/synthesis/layered_range_spectra.h"

#include <algorithm>
#include <cmath>

#include "sim/core/complex_product.h"
#include "sim/core/parallel_for.h"
#include "sim/materials/construction_response.h"
#include "sim/radar/detection/fft.h"
#include "sim/radar/detection/range_doppler.h"
#include "sim/radar/synthesis/window_tone_spectrum.h"

namespace millimap {
namespace {

constexpr double kAngleStepDeg = 0.1;
constexpr double kFlatTolerance = 1e-3;  // max |R(f_n) / r(f_c) - 1| of a construction left flat

}  // namespace

LayeredRangeSpectra::LayeredRangeSpectra(const std::vector<std::string>& construction_names,
                                         const ConstructionLibrary& library,
                                         const RadarConfig& config, int threads)
    : bins_(config.RangeFftSize()),
      samples_(config.profile.adc_samples),
      angle_step_(kAngleStepDeg * M_PI / 180),
      angles_(static_cast<int>(std::floor(90.0 / kAngleStepDeg)) + 1) {
  const int samples = config.profile.adc_samples;
  std::vector<double> frequencies(samples);
  const double f0 = config.profile.start_frequency_ghz * 1e9;
  const double t0 = config.profile.adc_start_time_us * 1e-6;
  for (int n = 0; n < samples; ++n) {
    frequencies[n] = f0 + config.SlopeHzPerS() * (t0 + n / config.SampleRateHz());
  }
  const double f_c = config.CenterFrequencyHz();
  const std::vector<float> window = WindowSamples(kRangeWindow, samples);
  const Fft fft(bins_ * kStepsPerBin);
  std::vector<std::complex<double>> reflection;
  for (const std::string& name : construction_names) {
    const Construction& construction = library.Require(name, "range spectra");
    const ConstructionResponse response(construction, frequencies);
    // Flat across the chirp (to the tolerance) at every tabulated angle and both polarisations?
    bool flat = true;
    for (int i = 0; i < angles_ && flat; i += 10) {
      for (Polarization pol : {Polarization::kTE, Polarization::kTM}) {
        const std::complex<double> carrier =
            ConstructionCoefficients(construction, f_c, i * angle_step_, pol).reflection;
        response.Reflection(i * angle_step_, pol, &reflection);
        for (const std::complex<double>& r : reflection) {
          if (std::abs(r - carrier) > kFlatTolerance * std::max(std::abs(carrier), 1e-12)) {
            flat = false;
            break;
          }
        }
      }
    }
    tables_.emplace_back();
    envelopes_.emplace_back();
    if (flat) continue;
    std::vector<std::complex<float>>& table = tables_.back();
    table.resize(size_t(angles_) * 2 * kSamplesPerAngle);
    // Angles are independent: each writes its own rows.
    ParallelFor(0, size_t(angles_), threads, [&](size_t i) {
      std::vector<std::complex<float>> line(fft.size());
      std::vector<std::complex<double>> angle_reflection;
      for (int pol = 0; pol < 2; ++pol) {
        response.Reflection(i * angle_step_, pol == 0 ? Polarization::kTE : Polarization::kTM,
                            &angle_reflection);
        for (int n = 0; n < samples; ++n) {
          line[n] = std::complex<float>(double(window[n]) * std::conj(angle_reflection[n]));
        }
        std::fill(line.begin() + samples, line.end(), std::complex<float>(0, 0));
        fft.Forward(line.data());  // U at nu = m / kStepsPerBin bins, periodic in K
        // Stored without the window's linear phase e^{-j pi (N - 1) nu / K} (its centre), which
        // turns by 0.37 rad per 1/8 bin: what is left varies slowly enough to interpolate.
        std::complex<float>* out = &table[i * kSamplesPerAngle * 2 + pol];
        for (int s = 0; s < kSamplesPerAngle; ++s) {
          const int m = s - kBinsBelow * kStepsPerBin;
          const double nu = double(m) / kStepsPerBin;
          out[2 * s] =
              std::complex<float>(std::complex<double>(line[(m + fft.size()) % fft.size()]) *
                                  std::polar(1.0, M_PI * (samples - 1) * nu / bins_));
        }
      }
    });
    envelopes_.back() = EnvelopeOf(table);
  }
}

std::vector<float> LayeredRangeSpectra::EnvelopeOf(
    const std::vector<std::complex<float>>& table) const {
  // [angle][nu sample][pol] magnitudes, then each angle row's bound over what Taps mixes.
  std::vector<float> magnitude(table.size());
  for (size_t i = 0; i < table.size(); ++i) magnitude[i] = std::abs(table[i]);
  std::vector<float> envelope(size_t(angles_) * kSamplesPerAngle, 0.0f);
  for (int i = 0; i + 1 < angles_; ++i) {
    for (int s = 0; s < kSamplesPerAngle; ++s) {
      float bound = 0;
      for (int angle = i; angle < i + 2; ++angle) {
        for (int sample : {s, std::min(s + 1, kSamplesPerAngle - 1)}) {
          const float* m = &magnitude[(size_t(angle) * kSamplesPerAngle + sample) * 2];
          bound = std::max({bound, m[0], m[1]});
        }
      }
      envelope[size_t(i) * kSamplesPerAngle + s] = bound;
    }
  }
  return envelope;
}

bool LayeredRangeSpectra::Applies(const PathReflection& reflection) const {
  return reflection.construction >= 0 &&
         static_cast<size_t>(reflection.construction) < tables_.size() &&
         !tables_[reflection.construction].empty() && std::abs(reflection.coefficient) > 1e-12;
}

size_t LayeredRangeSpectra::layered_constructions() const {
  return static_cast<size_t>(
      std::count_if(tables_.begin(), tables_.end(), [](const auto& t) { return !t.empty(); }));
}

void LayeredRangeSpectra::NarrowToBinsAbove(const PathReflection& reflection, double cycles,
                                            double amplitude, int* first, int* count) const {
  if (!(amplitude > 0)) return;
  const std::vector<float>& envelope = envelopes_[reflection.construction];
  const int i = AngleRow(reflection.incidence_rad);
  const float* row = &envelope[size_t(i) * kSamplesPerAngle];
  // |Y| <= envelope / |r(f_c)|: the interpolation's weights are >= 0 and sum to 1, and the
  // phase has modulus 1 / |r(f_c)|. A margin of 1e-5 covers the float rounding of both.
  const double threshold = amplitude * std::abs(reflection.coefficient) / (1 + 1e-5);
  const double peak_bin = cycles * bins_;
  auto may_reach = [&](int bin) {
    const double at = (bin - peak_bin + kBinsBelow) * kStepsPerBin;
    if (!(at >= 0 && at < kSamplesPerAngle - 1)) return false;
    return row[static_cast<int>(at)] >= threshold;
  };
  int lo = *first, hi = *first + *count - 1;
  while (lo <= hi && !may_reach(lo)) ++lo;
  while (hi >= lo && !may_reach(hi)) --hi;
  *first = lo;
  *count = hi - lo + 1;
}

int LayeredRangeSpectra::AngleRow(double incidence_rad) const {
  const double a = std::clamp(incidence_rad / angle_step_, 0.0, angles_ - 1.0);
  return std::min(static_cast<int>(a), angles_ - 2);
}

void LayeredRangeSpectra::Taps(const PathReflection& reflection, double cycles, int first,
                               int count, std::complex<float>* out) const {
  const std::vector<std::complex<float>>& table = tables_[reflection.construction];
  const double a = std::clamp(reflection.incidence_rad / angle_step_, 0.0, angles_ - 1.0);
  const int i = AngleRow(reflection.incidence_rad);
  const float wa = static_cast<float>(a - i);
  const float te = static_cast<float>(reflection.te_share);
  // Weights of TE and TM at the two angles; the rows of angle i and i + 1, [sample][pol].
  const float weight[4] = {(1 - wa) * te, (1 - wa) * (1 - te), wa * te, wa * (1 - te)};
  const std::complex<float>* rows[2] = {&table[size_t(i) * kSamplesPerAngle * 2],
                                        &table[size_t(i + 1) * kSamplesPerAngle * 2]};
  // 1 / conj(r(f_c)), U's quotient.
  const std::complex<float> quotient(1.0 / std::conj(reflection.coefficient));
  const double peak_bin = cycles * bins_;
  WrapSigns sign(samples_, bins_, first);
  for (int j = 0; j < count; ++j) {
    const int bin = first + j;
    const double at = (bin - peak_bin + kBinsBelow) * kStepsPerBin;  // U(k - c K)
    const float bin_sign = sign.Next();
    if (!(at >= 0 && at < kSamplesPerAngle - 1)) {
      out[j] = 0;
      continue;
    }
    const int s = static_cast<int>(at);
    const float ws = static_cast<float>(at - s);
    std::complex<float> sum(0, 0);
    for (int row = 0; row < 2; ++row) {
      const std::complex<float>* p = &rows[row][2 * s];  // TE, TM at s, then at s + 1
      const float w_te = weight[2 * row], w_tm = weight[2 * row + 1];
      sum += (1 - ws) * (w_te * p[0] + w_tm * p[1]) + ws * (w_te * p[2] + w_tm * p[3]);
    }
    // With the linear phase's sign where the bins wrap.
    out[j] = bin_sign * Times(sum, quotient);
  }
}

}  // namespace millimap
