// The losses against values worked out by hand: the map prior (line and edge kernels) of a
// one-pixel line, least squares GAN, feature matching, the perceptual loss, the corruption and
// the feature network's occupancy-weighted restoration loss.

#include <gtest/gtest.h>

#include "models/map_prior_loss.h"
#include "models/reconstruction/feature_network.h"
#include "models/reconstruction/gan_losses.h"
#include "models/reconstruction/map_encoding.h"
#include "models/reconstruction/patch_dataset.h"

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

TEST(RestorationLoss, WeighsOccupiedCellsByTheBalanceWeight) {
  // Four cells: one occupied (restored free: error 1.992), three free (one restored with error
  // 0.5). Weight 3 on the occupied cell: (3 * 1.992 + 0.5) / (3 + 1 + 1 + 1).
  const torch::Tensor clean = torch::tensor({kOccupiedLevel, kFreeLevel, kFreeLevel, kFreeLevel});
  const torch::Tensor restored =
      torch::tensor({kFreeLevel, kFreeLevel - 0.5f, kFreeLevel, kFreeLevel});
  const double error = kFreeLevel - kOccupiedLevel;
  EXPECT_NEAR(RestorationLoss(restored, clean, 3.0).item<double>(), (3 * error + 0.5) / 6, 1e-6);
  // Weight 1 is the plain L1.
  EXPECT_NEAR(RestorationLoss(restored, clean, 1.0).item<double>(),
              torch::l1_loss(restored, clean).item<double>(), 1e-6);
  // An 8 x 8 map: a wall row (8 cells), 4 unknown cells, 52 free; the balance weight is 56 / 8.
  torch::Tensor pixels = torch::full({1, 1, 8, 8}, kFreePixel, torch::kUInt8);
  pixels.index_put_({0, 0, 3}, kOccupiedPixel);
  pixels.index_put_({0, 0, 5, torch::indexing::Slice(0, 4)}, kUnknownPixel);
  const double w = OccupiedBalanceWeight(pixels);
  EXPECT_DOUBLE_EQ(w, 56.0 / 8.0);
  // Painted all free, it costs the walls' weighted error and the unknown cells' plain one.
  const torch::Tensor all_free = torch::full({1, 1, 8, 8}, kFreeLevel);
  EXPECT_NEAR(RestorationLoss(all_free, EncodeMaps(pixels), w).item<double>(),
              (8 * w * error + 4 * (kFreeLevel - kUnknownLevel)) / (8 * w + 56), 1e-6);
  EXPECT_DOUBLE_EQ(OccupiedBalanceWeight(torch::full({2, 2}, kFreePixel, torch::kUInt8)), 1.0);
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
