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
  // re/im[offset + i] += (a_re[i] + j a_im[i]) * s for i < count. Inline: the calls are many
  // and short.
  void MultiplyAdd(const float* __restrict a_re, const float* __restrict a_im,
                   std::complex<float> s, int count, size_t offset) {
    float* __restrict out_re = &re[offset];
    float* __restrict out_im = &im[offset];
    const float s_re = s.real(), s_im = s.imag();
    for (int i = 0; i < count; ++i) {
      out_re[i] += a_re[i] * s_re - a_im[i] * s_im;
      out_im[i] += a_re[i] * s_im + a_im[i] * s_re;
    }
  }
  // re/im[offset + i] += (a_re[i] + j a_im[i]) * s for i < count, s real.
  void ScaleAdd(const float* __restrict a_re, const float* __restrict a_im, float s, int count,
                size_t offset) {
    float* __restrict out_re = &re[offset];
    float* __restrict out_im = &im[offset];
    for (int i = 0; i < count; ++i) {
      out_re[i] += a_re[i] * s;
      out_im[i] += a_im[i] * s;
    }
  }
};

}  // namespace millimap
