#include "models/reconstruction/subpixel_conv_transpose.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace millimap::models {
namespace {

// Along one axis of kernel `k` and padding `p`: the tap offsets d = (a + p - t) / 2 of every
// tap t of phase a (t = a + p mod 2) span [lo, hi].
void OffsetRange(int64_t k, int64_t p, int64_t* lo, int64_t* hi) {
  *lo = INT64_MAX;
  *hi = INT64_MIN;
  for (int64_t a = 0; a < 2; ++a) {
    for (int64_t t = 0; t < k; ++t) {
      if ((a + p - t) % 2 != 0) continue;
      *lo = std::min(*lo, (a + p - t) / 2);
      *hi = std::max(*hi, (a + p - t) / 2);
    }
  }
}

// The transposed kernel's tap for phase a and ordinary tap j (offset lo + j), or -1.
int64_t TapOf(int64_t a, int64_t j, int64_t lo, int64_t k, int64_t p) {
  const int64_t t = a + p - 2 * (lo + j);
  return t >= 0 && t < k ? t : -1;
}

}  // namespace

SubpixelConvTranspose2dImpl::SubpixelConvTranspose2dImpl(
    const torch::nn::ConvTranspose2dOptions& o) {
  const int64_t k[2] = {(*o.kernel_size())[0], (*o.kernel_size())[1]};
  const int64_t p[2] = {(*o.padding())[0], (*o.padding())[1]};
  for (int axis = 0; axis < 2; ++axis) {
    const bool doubles = k[axis] - 2 * p[axis] + (*o.output_padding())[axis] == 2;
    if ((*o.stride())[axis] != 2 || (*o.dilation())[axis] != 1 || !doubles || o.groups() != 1 ||
        !c10::get_if<torch::enumtype::kZeros>(&o.padding_mode())) {
      throw std::invalid_argument(
          "SubpixelConvTranspose2d: expected stride 2, no dilation or groups, zero padding and "
          "kernel - 2 padding + output_padding = 2");
    }
    int64_t lo = 0, hi = 0;
    OffsetRange(k[axis], p[axis], &lo, &hi);
    pad_before_[axis] = -lo;
    pad_after_[axis] = hi;
    size_[axis] = hi - lo + 1;
  }
  const torch::nn::ConvTranspose2d reference(o);
  weight = register_parameter("weight", reference->weight);
  if (o.bias()) bias = register_parameter("bias", reference->bias);
  std::vector<int64_t> gather;
  for (int64_t a = 0; a < 2; ++a) {
    for (int64_t b = 0; b < 2; ++b) {
      for (int64_t jy = 0; jy < size_[0]; ++jy) {
        for (int64_t jx = 0; jx < size_[1]; ++jx) {
          const int64_t ty = TapOf(a, jy, -pad_before_[0], k[0], p[0]);
          const int64_t tx = TapOf(b, jx, -pad_before_[1], k[1], p[1]);
          gather.push_back(ty < 0 || tx < 0 ? k[0] * k[1] : ty * k[1] + tx);
        }
      }
    }
  }
  gather_ = torch::tensor(gather, torch::kInt64);  // not a buffer: not serialised
}

torch::Tensor SubpixelConvTranspose2dImpl::forward(const torch::Tensor& input) {
  const int64_t in = weight.size(0), out = weight.size(1);
  // [in, out, Ky, Kx] -> [out, in, Ky Kx + 1] (a zero tap last) -> the phases' ordinary kernels
  // [out, 2, 2, in, size_y, size_x] -> [4 out, in, size_y, size_x], channel 4 o + 2 a + b.
  const torch::Tensor taps =
      torch::constant_pad_nd(weight.permute({1, 0, 2, 3}).reshape({out, in, -1}), {0, 1});
  const torch::Tensor kernel = taps.index_select(2, gather_)
                                   .reshape({out, in, 2, 2, size_[0], size_[1]})
                                   .permute({0, 2, 3, 1, 4, 5})
                                   .reshape({4 * out, in, size_[0], size_[1]});
  const torch::Tensor padded =
      torch::constant_pad_nd(input, {pad_before_[1], pad_after_[1], pad_before_[0], pad_after_[0]});
  const torch::Tensor phases =
      torch::conv2d(padded, kernel, bias.defined() ? bias.repeat_interleave(4) : torch::Tensor());
  return torch::pixel_shuffle(phases, 2);
}

}  // namespace millimap::models
