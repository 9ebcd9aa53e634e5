#pragma once
// The generators of the reconstruction network (torch API: include only from models/).
//
// - Global (pix2pixHD's global generator, Wang et al. CVPR 2018, as milliMap's released code
//   uses it): reflection pad, 7 x 7 conv to ngf filters, instance norm, ReLU; `downsamplings`
//   stride-2 3 x 3 convs doubling the filters; `blocks` residual blocks (two reflection-padded
//   3 x 3 convs with instance norm); as many stride-2 transposed convs halving them (computed as
//   sub-pixel convs, subpixel_conv_transpose.h); reflection pad, 7 x 7 conv to the output, tanh.
// - U-Net (pix2pix, Isola et al. CVPR 2017): `downsamplings` levels of stride-2 4 x 4 convs
//   (filters ngf * min(2^i, 8), LeakyReLU 0.2, instance norm except at the ends) and mirrored
//   transposed convs whose inputs are concatenated with the encoder's output of the same size.
//
// Convs followed by instance norm carry no bias: the norm removes it, so it would only be
// noise for the optimiser.

#include <torch/torch.h>

#include <memory>

#include "models/options/reconstruction_options.h"

namespace millimap::models {

class Generator : public torch::nn::Module {
 public:
  // [N, input_channels, P, P] in [-1, 1] -> [N, output_channels, P, P] in [-1, 1].
  virtual torch::Tensor forward(const torch::Tensor& input) = 0;
};

// A generator of `options.kind`, its weights drawn from the current torch seed as pix2pixHD
// initialises them (conv weights N(0, 0.02), biases 0). Throws InputError for invalid options.
std::shared_ptr<Generator> MakeGenerator(const GeneratorOptions& options);

// pix2pixHD's weights_init on every conv and transposed conv of `module`.
void InitialiseWeights(torch::nn::Module& module);

// The number of trainable scalars of `module`.
int64_t ParameterCount(const torch::nn::Module& module);

}  // namespace millimap::models
