#include "sim/radar/detection/fft.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace millimap {

Fft::Fft(int size) : size_(size) {
  if (size < 1 || (size & (size - 1)) != 0) {
    throw std::invalid_argument("Fft: size " + std::to_string(size) + " is not a power of two");
  }
  int bits = 0;
  while ((1 << bits) < size) ++bits;
  bit_reverse_.resize(size);
  for (int i = 0; i < size; ++i) {
    int r = 0;
    for (int b = 0; b < bits; ++b) r |= ((i >> b) & 1) << (bits - 1 - b);
    bit_reverse_[i] = r;
  }
  // The stage of `half` reads exp(-j 2 pi m / N) at m = k step, step = N / (2 half).
  twiddles_.reserve(size > 1 ? size - 1 : 0);
  for (int half = 1; half < size; half <<= 1) {
    const int step = size / (2 * half);
    for (int k = 0; k < half; ++k) {
      const double angle = -2.0 * M_PI * (k * step) / size;
      twiddles_.push_back(
          {static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle))});
    }
  }
}

void Fft::Forward(std::complex<float>* data) const {
  for (int i = 0; i < size_; ++i) {
    const int j = bit_reverse_[i];
    if (j > i) std::swap(data[i], data[j]);
  }
  // Butterflies on real and imaginary parts, written out so the compiler keeps them in registers.
  float* d = reinterpret_cast<float*>(data);
  for (int half = 1; half < size_; half <<= 1) {
    const float* w = reinterpret_cast<const float*>(&twiddles_[half - 1]);
    for (int start = 0; start < size_; start += 2 * half) {
      float* a = d + 2 * start;
      float* b = d + 2 * (start + half);
      for (int k = 0; k < half; ++k) {
        const float wr = w[2 * k], wi = w[2 * k + 1];
        const float tr = b[2 * k] * wr - b[2 * k + 1] * wi;
        const float ti = b[2 * k] * wi + b[2 * k + 1] * wr;
        b[2 * k] = a[2 * k] - tr;
        b[2 * k + 1] = a[2 * k + 1] - ti;
        a[2 * k] += tr;
        a[2 * k + 1] += ti;
      }
    }
  }
}

void Fft::ForwardColumns(std::complex<float>* data, int columns) const {
  const size_t row = static_cast<size_t>(columns);
  for (int i = 0; i < size_; ++i) {
    const int j = bit_reverse_[i];
    if (j > i) std::swap_ranges(data + i * row, data + (i + 1) * row, data + j * row);
  }
  // Forward's butterfly, one twiddle for a pair of rows.
  float* d = reinterpret_cast<float*>(data);
  for (int half = 1; half < size_; half <<= 1) {
    for (int start = 0; start < size_; start += 2 * half) {
      for (int k = 0; k < half; ++k) {
        const float wr = twiddles_[half - 1 + k].real(), wi = twiddles_[half - 1 + k].imag();
        float* a = d + 2 * (start + k) * row;
        float* b = d + 2 * (start + k + half) * row;
        for (size_t c = 0; c < 2 * row; c += 2) {
          const float tr = b[c] * wr - b[c + 1] * wi;
          const float ti = b[c] * wi + b[c + 1] * wr;
          b[c] = a[c] - tr;
          b[c + 1] = a[c + 1] - ti;
          a[c] += tr;
          a[c + 1] += ti;
        }
      }
    }
  }
}

}  // namespace millimap
