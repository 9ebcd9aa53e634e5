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

float LinearPhaseWrapSign(int samples, int bins, int unwrapped_bin) {
  // m = floor(unwrapped_bin / K); the sign flips per wrap when N - 1 is odd.
  const int m = unwrapped_bin >= 0 ? unwrapped_bin / bins : -((bins - 1 - unwrapped_bin) / bins);
  return (samples - 1) % 2 != 0 && m % 2 != 0 ? -1.0f : 1.0f;
}

WrapSigns::WrapSigns(int samples, int bins, int first)
    : bins_(bins),
      bin_(first),
      next_wrap_(first - ((first % bins) + bins) % bins + bins),  // the next multiple of K
      flips_((samples - 1) % 2 != 0),
      sign_(LinearPhaseWrapSign(samples, bins, first)) {}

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
  bin_phases_.resize(bins_);
  for (int k = 0; k < bins_; ++k) {
    bin_phases_[k] = std::complex<float>(
        std::polar(1.0, -M_PI * (samples_ - 1) * std::remainder(double(k) / bins_, 2.0)));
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

void WindowToneSpectrum::Amplitudes(double cycles, int first, int count, float* out) const {
  const double peak_bin = cycles * bins_;
  WrapSigns sign(samples_, bins_, first);
  for (int j = 0; j < count; ++j) {
    const int bin = first + j;
    const double at = (peak_bin - bin + reach_) * kStepsPerBin;
    double a;
    if (at >= 0 && at < amplitude_.size() - 1) {
      const size_t i = static_cast<size_t>(at);
      const double w = at - i;
      a = (1 - w) * amplitude_[i] + w * amplitude_[i + 1];
    } else {
      const double f = cycles - double(bin) / bins_;
      a = (ClosedForm(f) * std::polar(1.0, -M_PI * (samples_ - 1) * std::remainder(f, 2.0))).real();
    }
    out[j] = static_cast<float>(a) * sign.Next();
  }
}

std::complex<double> WindowToneSpectrum::TonePhase(double cycles) const {
  return std::polar(1.0, M_PI * (samples_ - 1) * std::remainder(cycles, 2.0));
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
  // The envelope never rises with h (a running maximum from the far end), so the h that the
  // scan h = 2, 3, ... would stop at is found by bisection: the first in [2, max_half_width)
  // whose bound is within the tolerance, else max_half_width.
  int lo = 2, hi = std::max(max_half_width, 2);
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (peak * RelativeEnvelope(mid) > tolerance) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return lo;
}

}  // namespace millimap
