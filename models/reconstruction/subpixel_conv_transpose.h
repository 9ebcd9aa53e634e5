#pragma once
// A stride-2 transposed convolution computed as one ordinary convolution and a pixel shuffle
// (torch API: include only from models/).
//
// Output pixel (2i + a, 2j + b) of a stride-2 transposed conv takes, along each axis, the kernel
// taps k with k = a + p (mod 2), each from input pixel i + (a + p - k) / 2 (p the padding). So
// the four phases (a, b) are four ordinary convolutions of the input, which one convolution
// computes with the phases as 4 x out channels; a pixel shuffle interleaves them (the sub-pixel
// convolution of Shi et al., CVPR 2016). The parameters (weight [in, out, Ky, Kx], bias), their
// names, initial draws and serialisation are those of torch::nn::ConvTranspose2d, so weights
// saved from one load into the other; the output equals its output to float rounding.
// libtorch 1.13's CPU runs transposed convs through im2col (8 times slower at our sizes: 24 against
// 3 ms for 128 to 64 filters on 8 x 8 px, a batch of 16, one core), ordinary ones through oneDNN.

#include <torch/torch.h>

#include <cstdint>

namespace millimap::models {

class SubpixelConvTranspose2dImpl : public torch::nn::Module {
 public:
  // Stride 2 (each axis), no dilation or groups, and an output twice the input's size:
  // kernel - 2 padding + output_padding = 2. Throws std::invalid_argument otherwise. Draws the
  // initial weights as ConvTranspose2d(options) does, from the current torch seed.
  explicit SubpixelConvTranspose2dImpl(const torch::nn::ConvTranspose2dOptions& options);
  // [N, in, H, W] -> [N, out, 2H, 2W], as ConvTranspose2d's forward without output_size.
  torch::Tensor forward(const torch::Tensor& input);

  torch::Tensor weight, bias;  // bias undefined without options.bias()

 private:
  int64_t pad_before_[2] = {0, 0}, pad_after_[2] = {0, 0};  // the ordinary conv's, per axis
  int64_t size_[2] = {0, 0};                                // its kernel, per axis
  // int64 [4 size_y size_x]: for each (a, b, jy, jx) the flat tap ky K_x + kx of the
  // transposed kernel, or K_y K_x (a zero appended) where none falls.
  torch::Tensor gather_;
};
TORCH_MODULE(SubpixelConvTranspose2d);

}  // namespace millimap::models
