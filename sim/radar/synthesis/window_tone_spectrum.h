#pragma once
// The exact K-point DFT of one complex tone under a symmetric cosine-sum window of N samples
// (cosine_window.h), as the range FFT (N ADC samples, Blackman) and the Doppler FFT (N loops,
// Hann) see a propagation path:
//   X[k] = sum_{n<N} w_n z^n W^{kn} = H(c - k / K),  z = exp(j 2 pi c),  W = exp(-j 2 pi / K),
//   H(f) = sum_{n<N} w_n e^{j 2 pi f n}.
// With w_n = a0 - a1/2 (e^{jbn} + e^{-jbn}) + a2/2 (e^{2jbn} + e^{-2jbn}), b = 2 pi / (N - 1), in
// closed form
//   H(f) = sum_t c_t G(x e^{j s_t b}),  x = e^{j 2 pi f},  G(x) = (1 - x^N) / (1 - x) (G(1) = N),
// (c_t, s_t) = (a0, 0), (-a1/2, +-1), (a2/2, +-2). The window is symmetric about (N - 1) / 2, so
// H(f) = e^{j pi (N - 1) f} A(f) with A real and even: the spectrum is a linear phase, advanced
// bin by bin by recurrence, times a real amplitude A, tabulated from the closed form at 1/128 bin
// and interpolated linearly (error ~1e-5 of the peak), over the bins a tone may need.
// How many bins a weak tone needs comes from the spectrum itself: envelope(h) = max |A(o)| over
// |o| >= h bins, scanned over the whole period at construction.
// The synthesis passes sum many tones' spectra. The linear phase splits into the tone's factor and
// the bin's, e^{j pi (N - 1) (c - k / K)} = TonePhase(c) BinPhases()[k] (-1)^{(N - 1) m} for the
// unwrapped bin k + m K: each tone then adds real taps (Amplitudes) times one complex coefficient,
// and the bins' factor multiplies each tap (the range-Doppler cube, whose cells outnumber the
// taps) or the sum once per bin (the range-azimuth image's chirp spectra).

#include <complex>
#include <vector>

#include "sim/radar/detection/cosine_window.h"

namespace millimap {

// (-1)^{(N - 1) m} for `unwrapped_bin` = k + m K, k in [0, K): the sign that the linear phase of
// a symmetric N-sample window's K-point spectrum takes on where its bins wrap (above).
float LinearPhaseWrapSign(int samples, int bins, int unwrapped_bin);

// The same signs for the bins first, first + 1, ... in turn, without a division per bin.
class WrapSigns {
 public:
  WrapSigns(int samples, int bins, int first);
  float Next() {  // the sign of the next bin
    if (bin_ == next_wrap_) {
      if (flips_) sign_ = -sign_;
      next_wrap_ += bins_;
    }
    ++bin_;
    return sign_;
  }

 private:
  int bins_, bin_, next_wrap_;
  bool flips_;
  float sign_;
};

class WindowToneSpectrum {
 public:
  // Tabulates A over +-(max_half_width + 1) bins around the peak; bins farther out are
  // evaluated in closed form.
  WindowToneSpectrum(const CosineWindow& window, int samples, int bins, int max_half_width);
  // One instance per (window, samples, bins, max_half_width) for the whole process, built on
  // first use (a few milliseconds). Thread-safe.
  static const WindowToneSpectrum& Shared(const CosineWindow& window, int samples, int bins,
                                          int max_half_width);

  // X[first + j] for j < count, for a unit tone of `cycles` per sample (bins not wrapped: the
  // caller takes them modulo bins()).
  void Evaluate(double cycles, int first, int count, std::complex<double>* out) const;
  // The same split (above): X[(first + j) mod K] = TonePhase(cycles) BinPhases()[(first + j) mod K]
  // out[j], out[j] = A(cycles K - first - j) with the wrap's sign folded in.
  void Amplitudes(double cycles, int first, int count, float* out) const;
  // e^{j pi (N - 1) c}, the tone's factor of the linear phase.
  std::complex<double> TonePhase(double cycles) const;
  // e^{-j pi (N - 1) k / K} for k = 0 .. K - 1, each bin's factor.
  const std::vector<std::complex<float>>& BinPhases() const { return bin_phases_; }

  // H(f) in closed form (f in cycles per sample), for tests and the table.
  std::complex<double> ClosedForm(double f) const;
  // |X| of a unit tone `offset_bins` (K-point bins) from its peak.
  double Amplitude(double offset_bins) const;
  // The smallest half width h in [2, max_half_width] beyond which a tone whose spectral peak is
  // `peak` (amplitude times window_sum()) stays below `tolerance`: the bins more than h from the
  // bin nearest the peak lie at least h + 1/2 bins from the peak, so peak * envelope(h) <=
  // tolerance bounds them; max_half_width when tolerance <= 0.
  int HalfWidth(double peak, double tolerance, int max_half_width) const;
  // envelope(h) / window_sum(): the largest amplitude at h or more bins from the peak, relative.
  double RelativeEnvelope(int h) const;

  int samples() const { return samples_; }
  int bins() const { return bins_; }
  double window_sum() const { return window_sum_; }  // sum of the window's weights (the peak)

 private:
  static constexpr int kStepsPerBin = 128;
  static constexpr int kTerms = 5;

  int samples_;
  int bins_;
  double window_sum_ = 0;
  double coefficient_[kTerms];                                  // c_t
  std::complex<double> shift_[kTerms], shift_pow_n_[kTerms];    // e^{j s_t b} and N-th powers
  double reach_ = 0;                          // bins tabulated either side of the peak
  std::vector<double> amplitude_;             // A at offsets -reach_ + i / kStepsPerBin bins
  std::vector<double> envelope_;              // [h] = max |A(o)| / sum w over |o| >= h
  std::vector<std::complex<float>> bin_phases_;  // BinPhases()
};

}  // namespace millimap
