#pragma once
// `millimap experiment semantic`: milliMap's surface-classification table (Lu et al., MobiSys
// 2020, section 7) in our setting, end to end and deterministic for a seed.
//
//  1. Buildings: office buildings (the training buildings, "building A") and a rooms building
//     (the unseen building, "building B"), each drawing its own variants of its constructions
//     from their spreads (`scene generate --draw-constructions`), so the training floors see a
//     spread of build-ups and building B's draws are never seen. The styles build with different
//     constructions (configs/constructions.yaml); where the standards give one range for both
//     (a door leaf, a pane, blockwork), their spreads are the same and only the draws differ.
//  2. Surveys (simulate --mode survey) of every floor at the walls, doors, glass, lift doors and
//     the out-of-set objects (class other: tables, chairs, sofas, basins, fridges, cabinets,
//     pillars), whose kinds survey_stops.csv records. Existing complete runs are reused, so an
//     interrupted experiment resumes.
//  3. The out-of-set kinds split in two (ExperimentOutOfSetKinds): the training set keeps the
//     kinds outlier exposure may train on, the test splits only the others.
//  4. Every classifier (CNN, RSA, KNN, SVM, RF, MLP) trained on A's training floors as the paper
//     trains them, with hyperparameters chosen by 5-fold cross-validation grouped by stop, and
//     the CNN once more with outlier exposure (cnn_oe; Hendrycks et al., ICLR 2019), at
//     milliMap's 6-bin SOI; evaluated on A's held-out floors (cross-floor) and on B
//     (cross-building): accuracy and macro-F1 per
//     sample and per stop, the CNN's confusion matrices, and the out-of-set figures on the
//     held-out kinds (at the 0.92 threshold, AUROC, detection where 5 % of known stops are
//     rejected), and for the CNNs on new objects of the trained kinds too.
//  5. The SOI window: the CNN with outlier exposure at several widths, by cross-validation
//     grouped by stop and by building (which chooses the width), and on both tests.
//  6. Outputs in the folder: table.md (all tables, beside the paper's figures), table.csv,
//     width_sweep.csv, confusion_<split>.csv, datasets.csv, summary.json (with the kinds each
//     split holds), and the trained models under models/<classifier>.
// Full: three office buildings (seeds seed, seed + 20, seed + 40), floors 0-2 train, each one's
// floor 3 cross-floor, four rooms floors cross-building; four variants a construction; 1 s dwells
// (11 profiles a stop) on training floors, 3 s (30) on test floors; at most 50 stops a class on
// training floors and 30 on test floors; widths 3 to 16.
// --quick: office floor 0 trains, floor 1 tests, one rooms floor; 0.5 s dwells, at most 12 and 8
// stops a class, 2 folds, the quick grids and widths 6 and 12: for CI, under a minute.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/core/json.h"

namespace millimap::experiments {

struct SemanticExperimentOptions {
  std::string out;
  bool quick = false;
  uint64_t seed = 1;  // buildings, surveys, folds and training
  int threads = 2;    // profiles simulated at once (the output does not depend on it)
  int construction_variants = -1;  // per construction and building; -1: the plan's (4, quick 3)
  int training_buildings = 0;      // office buildings whose floors 0-2 train; 0: the plan's (3,
                                   // quick 1)
  bool IsValid(std::string* error) const;
};

// The out-of-set kinds (constructions of class other) that outlier exposure trains on, and those
// it never sees, on which every out-of-set figure is measured.
struct OutOfSetKinds {
  std::vector<std::string> trained, held_out;
};
const OutOfSetKinds& ExperimentOutOfSetKinds();

// Runs the experiment and returns summary.json's content. InputError for bad options.
Json RunSemanticExperiment(const SemanticExperimentOptions& options);

}  // namespace millimap::experiments
