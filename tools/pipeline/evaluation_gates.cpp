#include "tools/pipeline/evaluation_gates.h"

#include "sim/core/number_text.h"

namespace millimap::pipeline {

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

}  // namespace millimap::pipeline
