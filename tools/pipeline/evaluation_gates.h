#pragma once
// The pass/fail gates that `evaluate`, `stress` and `suite score` share, for a user's CI: a
// failed gate makes the command exit 1. Their flags are in tools/commands/shared_flags.h.

#include <limits>
#include <string>

#include "mapping/map_evaluation.h"

namespace millimap::pipeline {

struct EvaluationGates {
  double min_iou = -1;     // occupied-class IoU over the scored region; < 0: no gate
  double min_fscore = -1;  // F-score at the gate's tolerance; < 0: no gate
  double max_chamfer = std::numeric_limits<double>::infinity();  // m; inf: no gate

  // "" when every gate holds for `e`, else one " what value < --flag limit;" per failure.
  // `tau_m`: the tolerance the F-score gate reads.
  std::string Failures(const mapping::MapEvaluation& e, double tau_m) const;
};

}  // namespace millimap::pipeline
