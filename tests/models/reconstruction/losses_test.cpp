// The losses against values worked out by hand: the map prior (line and edge kernels) of a
// one-pixel line, least squares GAN, feature matching, the perceptual loss, the corruption.

#include <gtest/gtest.h>

#include "models/map_prior_loss.h"
#include "models/reconstruction/feature_network.h"
#include "models/reconstruction/gan_losses.h"
#include "models/reconstruction/map_encoding.h"

namespace millimap::models {
namespace {

// A 5 x 5 map with a vertical line of ones in column 2, against a blank one.
torch::Tensor VerticalLine() {
  torch::Tensor image = torch::zeros({1, 1, 5, 5});
  image.index_put_({0, 0, torch::indexing::Slice(), 2}, 1.0);
  return image;
}

TEST(MapPrior, LineKernelsOnAHandMadeLine) {
  // Zero padding, the line in column 2, rows 0..4. Horizontal detector: inside rows the
  // -1, 2, -1 column sums to 0; at rows 0 and 4 one -1 is off the image, so 1 at columns 1..3:
  // sum |.| = 6. Vertical detector: column 2 gets 2 per covered row (3 inside, 2 at the ends:
  // 2 * 13 = 26), columns 1 and 3 get -1 per covered row (13 each): 52. Each diagonal detector:
  // 0 inside, at the end rows 1 (column 2), -2 and 1 (columns 1, 3): 2 + 3 + 3 = 8.
  // Total 6 + 52 + 8 + 8 = 74 over 4 x 25 responses: 0.74.
  const torch::Tensor blank = torch::zeros({1, 1, 5, 5});
  const torch::Tensor r = LineResponses(VerticalLine());
  EXPECT_FLOAT_EQ(r[0][0].abs().sum().item<float>(), 6.f);
  EXPECT_FLOAT_EQ(r[0][1].abs().sum().item<float>(), 52.f);
  EXPECT_FLOAT_EQ(r[0][2].abs().sum().item<float>(), 8.f);
  EXPECT_FLOAT_EQ(r[0][3].abs().sum().item<float>(), 8.f);
  EXPECT_FLOAT_EQ(MapPriorLoss(VerticalLine(), blank).item<float>(), 0.74f);
  EXPECT_FLOAT_EQ(MapPriorLoss(blank, VerticalLine()).item<float>(), 0.74f);
}

TEST(MapPrior, EdgeKernelsOnAHandMadeLine) {
  // Sobel x: columns 1 and 3 see the line at weights 1, 2, 1 (4 inside, 3 at the ends): 18 each,
  // 36. Sobel y: 0 inside; the end rows lose one side: 2 at column 2, 1 at columns 1, 3, twice:
  // 8. Laplacian: column 2 gets -4 + 1 + 1 = -2 inside, -3 at the ends (12); columns 1 and 3
  // get 1 per row (5 each): 22. Total 66 over 3 x 25: 0.88.
  const torch::Tensor r = KernelResponses(VerticalLine(), EdgeDetectorKernels());
  EXPECT_FLOAT_EQ(r[0][0].abs().sum().item<float>(), 36.f);
  EXPECT_FLOAT_EQ(r[0][1].abs().sum().item<float>(), 8.f);
  EXPECT_FLOAT_EQ(r[0][2].abs().sum().item<float>(), 22.f);
  EXPECT_FLOAT_EQ(
      KernelPriorLoss(VerticalLine(), torch::zeros({1, 1, 5, 5}), EdgeDetectorKernels())
          .item<float>(),
      0.88f);
}

TEST(GanLosses, LeastSquaresAgainstOneAndZero) {
  // Two scales with constant score maps 0.5 and 0.25: real -> 0.25 + 0.5625, fake -> 0.25 +
  // 0.0625.
  const MultiscaleFeatures scores = {{torch::full({2, 1, 3, 3}, 0.5)},
                                     {torch::full({2, 1, 2, 2}, 0.25)}};
  EXPECT_FLOAT_EQ(LeastSquaresGanLoss(scores, true).item<float>(), 0.8125f);
  EXPECT_FLOAT_EQ(LeastSquaresGanLoss(scores, false).item<float>(), 0.3125f);
}

TEST(GanLosses, FeatureMatchingWeightsAndSkipsTheScores) {
  // K = 2, layers 3: weight (1 / 2) (4 / 4) = 0.5 per intermediate layer; the last output of
  // each scale (the score) is not matched. Differences 1 and 3 at scale 0, 2 at scale 1:
  // 0.5 (1 + 3 + 2) = 3.
  const MultiscaleFeatures fake = {
      {torch::full({1, 2, 2, 2}, 1.0), torch::full({1, 1, 2, 2}, 3.0), torch::full({1}, 9.0)},
      {torch::full({1, 2, 2, 2}, 2.0), torch::full({1}, 9.0)}};
  const MultiscaleFeatures real = {
      {torch::zeros({1, 2, 2, 2}), torch::zeros({1, 1, 2, 2}), torch::zeros({1})},
      {torch::zeros({1, 2, 2, 2}), torch::zeros({1})}};
  EXPECT_FLOAT_EQ(FeatureMatchingLoss(fake, real, 3).item<float>(), 3.f);
}

TEST(PerceptualLoss, ZeroForEqualMapsAndDifferentiable) {
  FeatureNetwork net;
  const torch::Tensor target = torch::rand({2, 1, 64, 64}) * 2 - 1;
  EXPECT_FLOAT_EQ(PerceptualLoss(net, target, target).item<float>(), 0.f);
  torch::Tensor generated = torch::zeros({2, 1, 64, 64}).requires_grad_(true);
  const torch::Tensor loss = PerceptualLoss(net, generated, target);
  EXPECT_GT(loss.item<float>(), 0.f);
  loss.backward();
  EXPECT_GT(generated.grad().abs().sum().item<float>(), 0.f);
}

TEST(CorruptMaps, TurnsOnlyOccupiedCellsFreeAtTheGivenRate) {
  torch::Tensor maps = torch::full({4, 1, 64, 64}, kUnknownLevel);
  maps.index_put_({torch::indexing::Slice(), 0, torch::indexing::Slice(0, 32)}, kOccupiedLevel);
  const torch::Tensor out = CorruptMaps(maps, 0.5, 1, 2);
  const int64_t occupied = (maps < kOccupiedBelow).sum().item<int64_t>();  // 8192
  const int64_t dropped = (out == kFreeLevel).sum().item<int64_t>();
  EXPECT_NEAR(static_cast<double>(dropped) / occupied, 0.5, 0.03);
  EXPECT_EQ((out == kUnknownLevel).sum().item<int64_t>(), maps.numel() - occupied);
  EXPECT_TRUE(torch::equal(out, CorruptMaps(maps, 0.5, 1, 2)));  // seeded
  EXPECT_FALSE(torch::equal(out, CorruptMaps(maps, 0.5, 1, 3)));
}

TEST(MapEncoding, LevelsAndNearestStateDecoding) {
  EXPECT_FLOAT_EQ(kOccupiedLevel, -1.f);
  EXPECT_NEAR(kUnknownLevel, 205 / 127.5 - 1, 1e-6);
  EXPECT_EQ(DecodeState(-0.9f), CellState::kOccupied);
  EXPECT_EQ(DecodeState(0.0f), CellState::kUnknown);   // nearer 0.608 than -1
  EXPECT_EQ(DecodeState(0.61f), CellState::kUnknown);
  EXPECT_EQ(DecodeState(0.95f), CellState::kFree);
}

}  // namespace
}  // namespace millimap::models
