#include "models/map_prior_loss.h"

#include <gtest/gtest.h>

#include "models/map_prior.h"

namespace millimap::models {
namespace {

TEST(MapPriorLoss, KernelsSumToZero) {
  // Each line detector has three 2s and six -1s: flat regions give no response.
  const torch::Tensor k = LineDetectorKernels();
  ASSERT_EQ(k.sizes(), (torch::IntArrayRef{4, 1, 3, 3}));
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(k[i].sum().item<float>(), 0.f);
}

TEST(MapPriorLoss, HorizontalLineResponse) {
  // A one-pixel horizontal line in row 3 of a 7x7 image. At an interior pixel of the line the
  // horizontal detector gives 2*3 = 6; one row above or below gives -1*3 = -3. The vertical
  // detector on the line gives (-1 + 2 - 1) = 0.
  torch::Tensor image = torch::zeros({1, 1, 7, 7});
  image.index_put_({0, 0, 3}, 1.0);
  const torch::Tensor r = LineResponses(image);
  EXPECT_FLOAT_EQ(r[0][0][3][3].item<float>(), 6.f);
  EXPECT_FLOAT_EQ(r[0][0][2][3].item<float>(), -3.f);
  EXPECT_FLOAT_EQ(r[0][1][3][3].item<float>(), 0.f);
}

TEST(MapPriorLoss, LossOfLineAgainstBlank) {
  // Horizontal detector on a full-width line in a 7x7 map, zero padding: rows 2, 3, 4 respond
  // -3, 6, -3 inside and -2, 4, -2 at the two edge columns. Sum |.| = 5*12 + 2*8 = 76.
  // Vertical: the line row gives 0 inside; at edge columns (-1*0 + 2 - 1) => 1 on row 3 ... the
  // total over all four detectors is checked against a direct convolution instead.
  torch::Tensor line = torch::zeros({1, 1, 7, 7});
  line.index_put_({0, 0, 3}, 1.0);
  const torch::Tensor blank = torch::zeros({1, 1, 7, 7});
  const torch::Tensor responses = LineResponses(line);
  EXPECT_FLOAT_EQ(responses[0][0].abs().sum().item<float>(), 76.f);
  const float expected = responses.abs().sum().item<float>() / (4 * 49);
  EXPECT_FLOAT_EQ(MapPriorLoss(line, blank).item<float>(), expected);
  EXPECT_FLOAT_EQ(MapPriorLoss(line, line).item<float>(), 0.f);
}

TEST(MapPriorLoss, GradientFlowsToGenerated) {
  torch::Tensor generated = torch::rand({2, 1, 8, 8}).requires_grad_(true);
  const torch::Tensor target = torch::zeros({2, 1, 8, 8});
  MapPriorLoss(generated, target).backward();
  EXPECT_GT(generated.grad().abs().sum().item<float>(), 0.f);
}

TEST(MapPriorDistance, MatchesTensorLossOnMats) {
  cv::Mat a(7, 7, CV_8UC1, cv::Scalar(0));
  a.row(3).setTo(255);
  const cv::Mat b(7, 7, CV_8UC1, cv::Scalar(0));
  torch::Tensor line = torch::zeros({1, 1, 7, 7});
  line.index_put_({0, 0, 3}, 1.0);
  EXPECT_NEAR(MapPriorDistance(a, b),
              MapPriorLoss(line, torch::zeros({1, 1, 7, 7})).item<double>(), 1e-6);
  EXPECT_THROW(MapPriorDistance(a, cv::Mat(5, 5, CV_8UC1)), std::invalid_argument);
}

}  // namespace
}  // namespace millimap::models
