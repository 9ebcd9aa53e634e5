#include "sim/radar/synthesis_planes.h"

namespace millimap {
namespace {

void MultiplyAddSplit(const float* __restrict a_re, const float* __restrict a_im, float s_re,
                      float s_im, int count, float* __restrict out_re, float* __restrict out_im) {
  for (int i = 0; i < count; ++i) {
    out_re[i] += a_re[i] * s_re - a_im[i] * s_im;
    out_im[i] += a_re[i] * s_im + a_im[i] * s_re;
  }
}

}  // namespace

SynthesisPlanes& SynthesisPlanes::ThreadLocal(size_t size) {
  thread_local SynthesisPlanes planes;
  planes.re.assign(size, 0.0f);
  planes.im.assign(size, 0.0f);
  return planes;
}

void SynthesisPlanes::MultiplyAdd(const float* a_re, const float* a_im, std::complex<float> s,
                                  int count, size_t offset) {
  MultiplyAddSplit(a_re, a_im, s.real(), s.imag(), count, &re[offset], &im[offset]);
}

}  // namespace millimap
