#include "sim/radar/synthesis/window_tone_spectrum.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>

namespace millimap {
namespace {

using Complexd = std::complex<double>;

// G(x) = sum_{n<N} x^n for |x| = 1, given x^N.
Complexd GeometricSum(Complexd x, Complexd x_pow_n, int n) {
  const Complexd denominator = 1.0 - x;
  const double norm = std::norm(denominator);
  if (norm < 1e-18) return Complexd(n, 0);
  return (1.0 - x_pow_n) * std::conj(denominator) / norm;
}

}  // namespace

WindowToneSpectrum::WindowToneSpectrum(const CosineWindow& window, int samples, int bins,
                                       int max_half_width)
    : samples_(samples), bins_(bins) {
  for (float w : WindowSamples(window, samples)) window_sum_ += w;
  const double b = samples > 1 ? 2.0 * M_PI / (samples - 1) : 0.0;
  const int steps_of_b[kTerms] = {0, 1, -1, 2, -2};
  const double c[kTerms] = {window.a0, -0.5 * window.a1, -0.5 * window.a1, 0.5 * window.a2,
                            0.5 * window.a2};
  for (int t = 0; t < kTerms; ++t) {
    coefficient_[t] = c[t];
    shift_[t] = std::polar(1.0, steps_of_b[t] * b);
    shift_pow_n_[t] = std::polar(1.0, std::fmod(steps_of_b[t] * b * samples, 2.0 * M_PI));
  }
  auto amplitude_at = [&](double offset_bins) {
    const double f = offset_bins / bins_;
    return (ClosedForm(f) * std::polar(1.0, -M_PI * (samples_ - 1) * f)).real();
  };
  reach_ = max_half_width + 1.0;
  const int steps = static_cast<int>(std::lround(2 * reach_ * kStepsPerBin));
  amplitude_.resize(steps + 1);
  for (int i = 0; i <= steps; ++i) amplitude_[i] = amplitude_at(-reach_ + double(i) / kStepsPerBin);
  // The envelope from the far end of the period inward (A is even, so offsets >= 0 suffice).
  const int half_period = bins_ / 2;
  envelope_.assign(half_period + 2, 0.0);
  double running = 0;
  for (int i = half_period * kStepsPerBin; i >= 0; --i) {
    running = std::max(running, std::abs(amplitude_at(double(i) / kStepsPerBin)) / window_sum_);
    if (i % kStepsPerBin == 0) envelope_[i / kStepsPerBin] = running;
  }
}

const WindowToneSpectrum& WindowToneSpectrum::Shared(const CosineWindow& window, int samples,
                                                     int bins, int max_half_width) {
  static std::mutex mutex;
  static std::map<std::tuple<double, double, double, int, int, int>,
                  std::unique_ptr<WindowToneSpectrum>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& entry = cache[{window.a0, window.a1, window.a2, samples, bins, max_half_width}];
  if (entry == nullptr) {
    entry = std::make_unique<WindowToneSpectrum>(window, samples, bins, max_half_width);
  }
  return *entry;
}

Complexd WindowToneSpectrum::ClosedForm(double f) const {
  const Complexd x = std::polar(1.0, 2.0 * M_PI * f);
  const Complexd x_pow_n = std::polar(1.0, std::fmod(2.0 * M_PI * f * samples_, 2.0 * M_PI));
  Complexd sum(0, 0);
  for (int t = 0; t < kTerms; ++t) {
    if (coefficient_[t] == 0) continue;
    sum += coefficient_[t] * GeometricSum(x * shift_[t], x_pow_n * shift_pow_n_[t], samples_);
  }
  return sum;
}

void WindowToneSpectrum::Evaluate(double cycles, int first, int count, Complexd* out) const {
  // H(c - k / K) = e^{j pi (N - 1) (c - k / K)} A(c K - k).
  Complexd phase = std::polar(
      1.0, M_PI * (samples_ - 1) * std::remainder(cycles - double(first) / bins_, 2.0));
  const Complexd step = std::polar(1.0, -M_PI * (samples_ - 1) / bins_);
  const double peak_bin = cycles * bins_;
  for (int j = 0; j < count; ++j, phase *= step) {
    const double offset = peak_bin - (first + j);  // bins from the peak
    const double at = (offset + reach_) * kStepsPerBin;
    if (at >= 0 && at < amplitude_.size() - 1) {
      const size_t i = static_cast<size_t>(at);
      const double w = at - i;
      out[j] = phase * ((1 - w) * amplitude_[i] + w * amplitude_[i + 1]);
    } else {
      out[j] = ClosedForm(cycles - double(first + j) / bins_);
    }
  }
}

double WindowToneSpectrum::Amplitude(double offset_bins) const {
  const double at = (offset_bins + reach_) * kStepsPerBin;
  if (at >= 0 && at < amplitude_.size() - 1) {
    const size_t i = static_cast<size_t>(at);
    const double w = at - i;
    return std::abs((1 - w) * amplitude_[i] + w * amplitude_[i + 1]);
  }
  return std::abs(ClosedForm(offset_bins / bins_));
}

double WindowToneSpectrum::RelativeEnvelope(int h) const {
  if (h < 0) return 1.0;
  return h < static_cast<int>(envelope_.size()) ? envelope_[h] : 0.0;
}

int WindowToneSpectrum::HalfWidth(double peak, double tolerance, int max_half_width) const {
  if (!(tolerance > 0)) return max_half_width;
  int h = 2;
  while (h < max_half_width && peak * RelativeEnvelope(h) > tolerance) ++h;
  return h;
}

}  // namespace millimap
