#include "models/reconstruction/generator.h"

#include <algorithm>
#include <string>
#include <vector>

#include "models/reconstruction/subpixel_conv_transpose.h"
#include "sim/core/error.h"

namespace millimap::models {
namespace {
namespace nn = torch::nn;

nn::Conv2d Conv(int in, int out, int kernel, int stride, int padding, bool bias) {
  return nn::Conv2d(
      nn::Conv2dOptions(in, out, kernel).stride(stride).padding(padding).bias(bias));
}

SubpixelConvTranspose2d ConvUp(int in, int out, int kernel, int padding, int output_padding,
                               bool bias) {
  return SubpixelConvTranspose2d(nn::ConvTranspose2dOptions(in, out, kernel)
                                     .stride(2)
                                     .padding(padding)
                                     .output_padding(output_padding)
                                     .bias(bias));
}

nn::InstanceNorm2d Norm(int channels) {
  return nn::InstanceNorm2d(nn::InstanceNorm2dOptions(channels));  // affine off, as pix2pixHD
}

// pix2pixHD's ResnetBlock: x + (pad, conv, norm, ReLU, pad, conv, norm)(x).
class ResidualBlockImpl : public nn::Module {
 public:
  explicit ResidualBlockImpl(int channels) {
    body_ = register_module(
        "body", nn::Sequential(nn::ReflectionPad2d(1), Conv(channels, channels, 3, 1, 0, false),
                               Norm(channels), nn::ReLU(), nn::ReflectionPad2d(1),
                               Conv(channels, channels, 3, 1, 0, false), Norm(channels)));
  }
  torch::Tensor forward(const torch::Tensor& x) { return x + body_->forward(x); }

 private:
  nn::Sequential body_{nullptr};
};
TORCH_MODULE(ResidualBlock);

class GlobalGenerator : public Generator {
 public:
  explicit GlobalGenerator(const GeneratorOptions& o) {
    nn::Sequential net;
    net->push_back(nn::ReflectionPad2d(3));
    net->push_back(Conv(o.input_channels, o.ngf, 7, 1, 0, false));
    net->push_back(Norm(o.ngf));
    net->push_back(nn::ReLU());
    int channels = o.ngf;
    for (int i = 0; i < o.downsamplings; ++i, channels *= 2) {
      net->push_back(Conv(channels, 2 * channels, 3, 2, 1, false));
      net->push_back(Norm(2 * channels));
      net->push_back(nn::ReLU());
    }
    for (int i = 0; i < o.blocks; ++i) net->push_back(ResidualBlock(channels));
    for (int i = 0; i < o.downsamplings; ++i, channels /= 2) {
      net->push_back(ConvUp(channels, channels / 2, 3, 1, 1, false));
      net->push_back(Norm(channels / 2));
      net->push_back(nn::ReLU());
    }
    // With the input skip, the output layer is a module of its own that also takes the input.
    nn::Sequential head = o.input_skip ? nn::Sequential() : net;
    head->push_back(nn::ReflectionPad2d(3));
    head->push_back(
        Conv(channels + (o.input_skip ? o.input_channels : 0), o.output_channels, 7, 1, 0, true));
    head->push_back(nn::Tanh());
    net_ = register_module("net", net);
    if (o.input_skip) head_ = register_module("head", head);
  }
  torch::Tensor forward(const torch::Tensor& input) override {
    if (!head_) return net_->forward(input);
    return head_->forward(torch::cat({net_->forward(input), input}, 1));
  }

 private:
  nn::Sequential net_{nullptr}, head_{nullptr};
};

// pix2pix's U-Net, level by level instead of recursively: down[i] halves the size; up[i]
// doubles it and takes the concatenation of up[i + 1]'s output and down[i]'s.
class UNetGenerator : public Generator {
 public:
  explicit UNetGenerator(const GeneratorOptions& o) {
    const int levels = o.downsamplings;
    std::vector<int> filters;
    for (int i = 0; i < levels; ++i) filters.push_back(o.ngf * std::min(1 << i, 8));
    for (int i = 0; i < levels; ++i) {
      nn::Sequential down;
      const bool outermost = i == 0, innermost = i == levels - 1;
      if (!outermost) down->push_back(nn::LeakyReLU(nn::LeakyReLUOptions().negative_slope(0.2)));
      const int in = outermost ? o.input_channels : filters[i - 1];
      const bool norm = !outermost && !innermost;
      down->push_back(Conv(in, filters[i], 4, 2, 1, !norm));
      if (norm) down->push_back(Norm(filters[i]));
      down_.push_back(register_module("down" + std::to_string(i), down));
    }
    for (int i = 0; i < levels; ++i) {
      nn::Sequential up;
      const bool outermost = i == 0, innermost = i == levels - 1;
      up->push_back(nn::ReLU());
      const int in = innermost ? filters[i] : 2 * filters[i];
      const int out = outermost ? o.output_channels : filters[i - 1];
      up->push_back(ConvUp(in, out, 4, 1, 0, outermost));
      if (outermost) {
        up->push_back(nn::Tanh());
      } else {
        up->push_back(Norm(out));
      }
      up_.push_back(register_module("up" + std::to_string(i), up));
    }
  }

  torch::Tensor forward(const torch::Tensor& input) override {
    std::vector<torch::Tensor> skips;
    torch::Tensor x = input;
    for (auto& down : down_) {
      x = down->forward(x);
      skips.push_back(x);
    }
    for (int i = static_cast<int>(up_.size()) - 1; i >= 0; --i) {
      if (i != static_cast<int>(up_.size()) - 1) x = torch::cat({x, skips[i]}, 1);
      x = up_[i]->forward(x);
    }
    return x;
  }

 private:
  std::vector<nn::Sequential> down_, up_;
};

}  // namespace

std::shared_ptr<Generator> MakeGenerator(const GeneratorOptions& options) {
  std::string error;
  RequireInput(options.IsValid(&error), "generator options", error);
  std::shared_ptr<Generator> generator;
  if (options.kind == GeneratorKind::kUNet) {
    generator = std::make_shared<UNetGenerator>(options);
  } else {
    generator = std::make_shared<GlobalGenerator>(options);
  }
  InitialiseWeights(*generator);
  return generator;
}

void InitialiseWeights(torch::nn::Module& module) {
  torch::NoGradGuard no_grad;
  for (const auto& child : module.modules(/*include_self=*/false)) {
    const bool conv = child->as<nn::Conv2d>() != nullptr ||
                      child->as<nn::ConvTranspose2d>() != nullptr ||
                      child->as<SubpixelConvTranspose2d>() != nullptr;
    if (!conv) continue;
    for (auto& p : child->named_parameters(/*recurse=*/false)) {
      // init::normal_ is compiled in libtorch: Tensor::normal_ inlined here trips GCC 12's
      // -Wmaybe-uninitialized on its defaulted optional generator under the sanitizers.
      if (p.key() == "weight") nn::init::normal_(p.value(), 0.0, 0.02);
      if (p.key() == "bias") p.value().zero_();
    }
  }
}

int64_t ParameterCount(const torch::nn::Module& module) {
  int64_t count = 0;
  for (const auto& p : module.parameters()) count += p.numel();
  return count;
}

}  // namespace millimap::models
