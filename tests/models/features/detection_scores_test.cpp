#include "models/features/detection_scores.h"

#include <gtest/gtest.h>

namespace millimap {
namespace {

TEST(DetectionScores, AurocOfKnownOrderings) {
  EXPECT_DOUBLE_EQ(Auroc({0.9, 0.8}, {0.1, 0.2, 0.3}), 1.0);  // fully separated
  EXPECT_DOUBLE_EQ(Auroc({0.1}, {0.5, 0.9}), 0.0);            // fully inverted
  EXPECT_DOUBLE_EQ(Auroc({0.5, 0.5}, {0.5}), 0.5);            // ties count half
  // 0.6 beats 0.2 and 0.4, loses to 0.8: 2 of 3; 0.3 beats 0.2: 1 of 3. (2 + 1) / 6.
  EXPECT_DOUBLE_EQ(Auroc({0.6, 0.3}, {0.2, 0.4, 0.8}), 0.5);
  EXPECT_DOUBLE_EQ(Auroc({}, {0.1}), 0.5);
}

TEST(DetectionScores, DetectionAtAFixedShareOfFalseAlarms) {
  // 20 negatives 0.00 .. 0.19; at 5 % one may be flagged: the threshold is the second largest,
  // 0.18, and positives above it count.
  std::vector<double> negatives;
  for (int i = 0; i < 20; ++i) negatives.push_back(0.01 * i);
  EXPECT_DOUBLE_EQ(DetectionAtFalseRate({0.5, 0.185, 0.18, 0.1}, negatives, 0.05), 0.5);
  // No false alarm allowed: above the largest negative.
  EXPECT_DOUBLE_EQ(DetectionAtFalseRate({0.5, 0.185, 0.18, 0.1}, negatives, 0.0), 0.25);
  EXPECT_DOUBLE_EQ(DetectionAtFalseRate({0.5}, {}, 0.05), 1.0);
  EXPECT_DOUBLE_EQ(DetectionAtFalseRate({}, negatives, 0.05), 0.0);
}

}  // namespace
}  // namespace millimap
