// The pass/fail gates (tools/pipeline/evaluation_gates.h): each gate names its figure, the value
// and the limit when it fails, and an unset gate never fails.

#include "tools/pipeline/evaluation_gates.h"

#include <gtest/gtest.h>

#include <limits>

namespace millimap::pipeline {
namespace {

mapping::MapEvaluation Scores(double iou, double fscore_01, double fscore_02, double chamfer_m) {
  mapping::MapEvaluation e;
  e.region.iou_occupied = iou;
  e.surfaces.fscores = {{0.1, 0, 0, fscore_01}, {0.2, 0, 0, fscore_02}};
  e.surfaces.chamfer_m = chamfer_m;
  return e;
}

TEST(EvaluationGates, UnsetGatesPassAnything) {
  const EvaluationGates none;
  EXPECT_EQ(none.Failures(Scores(0, 0, 0, 5), 0.1), "");
  EXPECT_EQ(none.Failures(Scores(0, 0, 0, std::numeric_limits<double>::infinity()), 0.1), "");
}

TEST(EvaluationGates, EachFailedGateNamesItsFigureValueAndLimit) {
  EvaluationGates gates;
  gates.min_iou = 0.4;
  gates.min_fscore = 0.6;
  gates.max_chamfer = 0.15;
  EXPECT_EQ(gates.Failures(Scores(0.5, 0.7, 0.9, 0.1), 0.1), "");
  EXPECT_EQ(gates.Failures(Scores(0.3, 0.7, 0.9, 0.1), 0.1), " iou_occupied 0.3 < --min-iou 0.4;");
  EXPECT_EQ(gates.Failures(Scores(0.5, 0.5, 0.9, 0.2), 0.1),
            " fscore@0.1m 0.5 < --min-fscore 0.6; chamfer_m 0.2 > --max-chamfer 0.15;");
  // The F-score gate reads the tolerance it is given.
  EXPECT_EQ(gates.Failures(Scores(0.5, 0.5, 0.9, 0.1), 0.2), "");
  // A NaN figure fails a gate on it.
  EXPECT_NE(gates.Failures(Scores(std::numeric_limits<double>::quiet_NaN(), 0.7, 0.9, 0.1), 0.1),
            "");
}

}  // namespace
}  // namespace millimap::pipeline
