#pragma once
// How a trained surface classifier does on a dataset (SoiDataset): on the known classes, the
// closed-set report (the most probable class, the paper's accuracy) and the report with the
// out-of-set threshold applied; on out-of-set samples ("other": tables, chairs, sofas, basins,
// fridges, cabinets, pillars), the share called "unknown". milliMap reports over 96 % of
// unknown samples detected with under 2.2 % false negatives on known ones (Lu et al. 2020):
// here detection_rate and known_rejected_rate.
//
// The same per stop (stop_probabilities.h: a stop's class is the mean of its profiles'
// probabilities, unknown when that mean's top value is under the threshold), and for samples
// and stops the AUROC of the out-of-set score 1 - top probability, and the share of out-of-set
// stops detected at the threshold that rejects 5 % of the known stops. Torch-free header.

#include <string>

#include "models/features/classification_report.h"
#include "models/features/soi_dataset.h"
#include "models/semantic/surface_model.h"
#include "sim/core/json.h"

namespace millimap::models {

struct SurfaceEvaluation {
  ClassificationReport closed_set;  // known samples, argmax
  ClassificationReport open_set;    // known samples, "unknown" under the threshold
  long known_rejected = 0;          // known samples called unknown (false negatives)
  double known_rejected_rate = 0;
  long out_of_set = 0;           // samples labelled other
  long out_of_set_detected = 0;  // of them, called unknown
  double detection_rate = 0;     // NaN-free: 0 when there are none
  double unknown_threshold = 0;
  double auroc = 0.5;  // out-of-set against known samples, score 1 - top probability

  struct Stops {
    ClassificationReport closed_set;  // known stops, argmax of the mean probabilities
    long known_rejected = 0;          // known stops called unknown at the threshold
    double known_rejected_rate = 0;
    long out_of_set = 0, out_of_set_detected = 0;
    double detection_rate = 0;
    double auroc = 0.5;
    double detection_at_5pct = 0;  // out-of-set stops detected where 5 % of known ones are
  } stops;

  Json ToJson() const;
  std::string ToText() const;
};

// InputError when the dataset does not fit the model (SurfaceModel::CheckCompatible) or holds
// no sample of a known class.
SurfaceEvaluation EvaluateSurfaceModel(const SurfaceModel& model, const SoiDataset& data);

}  // namespace millimap::models
