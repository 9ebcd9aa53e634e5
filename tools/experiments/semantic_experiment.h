#pragma once
// `millimap experiment semantic`: milliMap's surface-classification table (Lu et al., MobiSys
// 2020, section 7) in our setting, end to end and deterministic for a seed.
//
//  1. Buildings: an office building (the training building, "building A") and a rooms building
//     (the unseen building, "building B"); the two styles share no construction of the four
//     classes (configs/constructions.yaml).
//  2. Surveys (simulate --mode survey): the training floors of A at the walls, doors, glass and
//     lift doors; A's held-out floor and B's floors also at the out-of-set objects (class
//     other: tables, chairs, sofas, basins, fridges, cabinets, pillars). Existing complete runs
//     are reused, so an interrupted experiment resumes.
//  3. Every classifier (CNN, RSA, KNN, SVM, RF, MLP) trained on A's training floors with its
//     hyperparameters chosen by 5-fold cross-validation grouped by stop; evaluated on A's
//     held-out floor (cross-floor) and on B (cross-building): accuracy and macro-F1 on the
//     known classes, the CNN's confusion matrices, and the out-of-set figures at the 0.92
//     threshold (out-of-set samples called unknown; known samples called unknown).
//  4. The SOI-width sweep: the CNN with the chosen hyperparameters at widths 1 to 9.
//  5. Outputs in the folder: table.md (all tables, beside the paper's figures), table.csv,
//     width_sweep.csv, confusion_<split>.csv, datasets.csv, summary.json, and the trained
//     models under models/<classifier>.
// Full: office floors 0-2 train, floor 3 cross-floor, two rooms floors cross-building; 1 s
// dwells (11 profiles a stop), at most 50 stops a class on training floors and 30 on test floors.
// --quick: office floor 0 trains, floor 1 tests, one rooms floor; 0.5 s dwells, at most 12 and 8
// stops a class, 2 folds and the quick grids: for CI, a few minutes.

#include <cstdint>
#include <string>

#include "sim/core/json.h"

namespace millimap::experiments {

struct SemanticExperimentOptions {
  std::string out;
  bool quick = false;
  uint64_t seed = 1;  // buildings, surveys, folds and training
  int threads = 2;    // profiles simulated at once (the output does not depend on it)
  bool IsValid(std::string* error) const;
};

// Runs the experiment and returns summary.json's content. InputError for bad options.
Json RunSemanticExperiment(const SemanticExperimentOptions& options);

}  // namespace millimap::experiments
