#pragma once
// The exact K-point DFT of one complex tone under the symmetric Hann window of N samples, as the
// range FFT (N ADC samples) and the Doppler FFT (N loops) see a propagation path:
//   X[k] = sum_{n<N} w_n z^n W^{kn},  z = exp(j 2 pi c) (c cycles per sample),  W = exp(-j 2 pi / K).
// With w_n = 1/2 - 1/4 e^{j b n} - 1/4 e^{-j b n}, b = 2 pi / (N - 1), it is
//   X[k] = 1/2 G(z W^k) - 1/4 G(z W^k e^{jb}) - 1/4 G(z W^k e^{-jb}),
//   G(x) = sum_{n<N} x^n = (1 - x^N) / (1 - x)   (G(1) = N),
// evaluated bin after bin by phase recurrence. The sidelobes fall as 1 / k^3: beyond h bins from
// the peak they are below (sum w) 2 / (pi h^3) of the tone's amplitude (checked against the
// direct sum for N = 16 and 240, h >= 2), which sets how many bins a weak tone needs.

#include <complex>

namespace millimap {

class HannToneSpectrum {
 public:
  HannToneSpectrum(int samples, int bins);

  // X[first + j] for j < count, for a unit tone of `cycles` per sample (bins not wrapped: the
  // caller takes them modulo bins()).
  void Evaluate(double cycles, int first, int count, std::complex<double>* out) const;
  // The smallest half width h in [2, max_half_width] whose left-out sidelobes, for a tone whose
  // spectral peak is `peak` (amplitude times window_sum()), lie below `tolerance`; max_half_width
  // when tolerance <= 0.
  static int HalfWidth(double peak, double tolerance, int max_half_width);

  int samples() const { return samples_; }
  int bins() const { return bins_; }
  double window_sum() const { return window_sum_; }  // sum of the Hann weights, (N - 1) / 2

 private:
  int samples_;
  int bins_;
  double window_sum_ = 0;
  std::complex<double> shift_[3], shift_pow_n_[3];  // e^{0, +jb, -jb} and their N-th powers
  std::complex<double> step_, step_pow_n_;          // W and W^N
};

}  // namespace millimap
