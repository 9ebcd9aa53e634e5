#pragma once
// In-place radix-2 decimation-in-time FFT (Cooley & Tukey, 1965) on complex<float>, with the
// twiddle factors (stage by stage, in the order the butterflies read them) and the bit-reversal
// permutation precomputed once per size. Forward transform:
//   X[k] = sum_n x[n] exp(-j 2 pi k n / N).
// ForwardColumns runs the same butterflies on many sequences stored side by side (a row of the
// array holds element n of each), so each result equals Forward's bit for bit while the inner
// loop runs along contiguous memory: the Doppler FFT across a cube's range bins, the azimuth FFT
// across an image's.
// Measured against cv::dft (OpenCV 4.6, one core, thread CPU time), at -O2 and before the twiddles
// were stored stage by stage: 16 points 0.08 us vs 0.17 us, 64 points 0.42 vs 0.39 us, 256
// points 2.2 vs 1.5 us. A frame's 128 range FFTs differ by about 0.1 ms, so the radar keeps this
// one FFT for every dimension.

#include <complex>
#include <vector>

namespace millimap {

class Fft {
 public:
  // `size` must be a power of two (>= 1).
  explicit Fft(int size);

  int size() const { return size_; }
  // Transforms `data[0..size)` in place.
  void Forward(std::complex<float>* data) const;
  // Transforms the `columns` sequences of data[0 .. size * columns) in place: element n of
  // sequence c is data[n * columns + c].
  void ForwardColumns(std::complex<float>* data, int columns) const;

 private:
  int size_;
  std::vector<int> bit_reverse_;
  // The stage that joins halves of `half` points reads exp(-j pi k / half), k < half, at
  // twiddles_[half - 1 + k].
  std::vector<std::complex<float>> twiddles_;
};

}  // namespace millimap
