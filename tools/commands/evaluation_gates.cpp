#include "tools/commands/evaluation_gates.h"

#include "sim/core/number_text.h"
#include "tools/cli/number_checks.h"

namespace millimap::tools {

std::string EvaluationGates::Failures(const mapping::MapEvaluation& e, double tau_m) const {
  std::string failures;
  if (min_iou >= 0 && !(e.region.iou_occupied >= min_iou)) {
    failures += " iou_occupied " + FormatNumber(e.region.iou_occupied) + " < --min-iou " +
                FormatNumber(min_iou) + ";";
  }
  const double fscore = e.FScoreAt(tau_m);
  if (min_fscore >= 0 && !(fscore >= min_fscore)) {
    failures += " fscore@" + FormatNumber(tau_m) + "m " + FormatNumber(fscore) +
                " < --min-fscore " + FormatNumber(min_fscore) + ";";
  }
  if (!(e.surfaces.chamfer_m <= max_chamfer)) {
    failures += " chamfer_m " + FormatNumber(e.surfaces.chamfer_m) + " > --max-chamfer " +
                FormatNumber(max_chamfer) + ";";
  }
  return failures;
}

void AddEvaluationGateFlags(CLI::App& cmd, EvaluationGates& gates) {
  cmd.add_option("--min-iou", gates.min_iou,
                 "Fail (exit 1) below this occupied-class IoU over the scored region")
      ->check(Between(0, 1));
  cmd.add_option("--min-fscore", gates.min_fscore,
                 "Fail (exit 1) below this F-score at the first --tau (default 0.1 m)")
      ->check(Between(0, 1));
  cmd.add_option("--max-chamfer", gates.max_chamfer, "Fail (exit 1) above this Chamfer, m")
      ->check(AtLeast(0));
}

}  // namespace millimap::tools
