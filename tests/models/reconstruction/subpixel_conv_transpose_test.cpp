// The sub-pixel transposed convolution against libtorch's ConvTranspose2d: the same initial
// draws, outputs and gradients, for the generators' and the feature network's shapes, and
// weights that load from one into the other.

#include "models/reconstruction/subpixel_conv_transpose.h"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

namespace millimap::models {
namespace {
namespace nn = torch::nn;

struct Shape {
  int kernel, padding, output_padding;
  bool bias;
};

// The generator's (3, 1, 1) and the U-Net's and feature network's (4, 1, 0), with and without
// bias; 5 x 7 px so that rows and columns are not confused.
const Shape kShapes[] = {{3, 1, 1, false}, {3, 1, 1, true}, {4, 1, 0, false}, {4, 1, 0, true}};

nn::ConvTranspose2dOptions OptionsOf(const Shape& s) {
  return nn::ConvTranspose2dOptions(6, 4, s.kernel)
      .stride(2)
      .padding(s.padding)
      .output_padding(s.output_padding)
      .bias(s.bias);
}

TEST(SubpixelConvTranspose, EqualsTheTransposedConvAndItsGradients) {
  for (const Shape& s : kShapes) {
    torch::manual_seed(3);
    nn::ConvTranspose2d reference(OptionsOf(s));
    torch::manual_seed(3);
    SubpixelConvTranspose2d subpixel(OptionsOf(s));
    ASSERT_TRUE(torch::equal(subpixel->weight, reference->weight)) << "kernel " << s.kernel;
    if (s.bias) {
      // A bias that is not zero, so that its place in the phases is checked.
      torch::NoGradGuard no_grad;
      reference->bias.uniform_(-1, 1);
      subpixel->bias.copy_(reference->bias);
    }
    const torch::Tensor x = torch::randn({2, 6, 5, 7}).requires_grad_(true);
    const torch::Tensor x2 = x.detach().clone().requires_grad_(true);
    const torch::Tensor want = reference->forward(x);
    const torch::Tensor got = subpixel->forward(x2);
    ASSERT_EQ(got.sizes(), (torch::IntArrayRef{2, 4, 10, 14}));
    ASSERT_EQ(want.sizes(), got.sizes());
    EXPECT_LT((got - want).abs().max().item<double>(), 1e-5) << "kernel " << s.kernel;
    // The same upstream gradient through both: input and weight gradients agree.
    const torch::Tensor upstream = torch::randn(want.sizes());
    (want * upstream).sum().backward();
    (got * upstream).sum().backward();
    EXPECT_LT((x2.grad() - x.grad()).abs().max().item<double>(), 1e-4);
    EXPECT_LT((subpixel->weight.grad() - reference->weight.grad()).abs().max().item<double>(),
              1e-4);
    if (s.bias) {
      EXPECT_LT((subpixel->bias.grad() - reference->bias.grad()).abs().max().item<double>(), 1e-4);
    }
  }
}

TEST(SubpixelConvTranspose, LoadsTheWeightsATransposedConvSaved) {
  const Shape s = kShapes[1];
  torch::manual_seed(4);
  nn::ConvTranspose2d reference(OptionsOf(s));
  std::stringstream archive;
  torch::save(reference, archive);
  torch::manual_seed(5);
  SubpixelConvTranspose2d subpixel(OptionsOf(s));
  ASSERT_FALSE(torch::equal(subpixel->weight, reference->weight));
  torch::load(subpixel, archive);
  EXPECT_TRUE(torch::equal(subpixel->weight, reference->weight));
  EXPECT_TRUE(torch::equal(subpixel->bias, reference->bias));
}

TEST(SubpixelConvTranspose, RejectsAShapeThatDoesNotDouble) {
  // Kernel 3, padding 1, no output padding: 2H - 1 px, which the phases cannot give.
  EXPECT_THROW(SubpixelConvTranspose2d(nn::ConvTranspose2dOptions(2, 2, 3).stride(2).padding(1)),
               std::invalid_argument);
  EXPECT_THROW(SubpixelConvTranspose2d(nn::ConvTranspose2dOptions(2, 2, 4).stride(1).padding(1)),
               std::invalid_argument);
}

}  // namespace
}  // namespace millimap::models
