#pragma once
// Accumulation planes of the fast syntheses (range_domain_synthesis.h, range_doppler_synthesis.h):
// complex sums held as split real and imaginary float arrays, so the per-bin update of a path is
// one contiguous multiply-add that the compiler vectorises (no std::complex products, which call
// the NaN-checking __mulsc3). Kept per thread, so their pages are reused frame after frame.

#include <complex>
#include <vector>

namespace millimap {

struct SynthesisPlanes {
  std::vector<float> re, im;

  // Zeroes `size` values, reusing the thread's buffers.
  static SynthesisPlanes& ThreadLocal(size_t size);
  // re/im[offset + i] += (a_re[i] + j a_im[i]) * s for i < count.
  void MultiplyAdd(const float* a_re, const float* a_im, std::complex<float> s, int count,
                   size_t offset);
};

}  // namespace millimap
