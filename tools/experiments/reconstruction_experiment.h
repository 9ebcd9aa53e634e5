#pragma once
// `millimap experiment reconstruction`: milliMap's reconstruction tables (Lu et al., MobiSys
// 2020, section 6.2) in our setting.
//
// Protocol:
//   1. Building A (office style, `office_floors` floors) and building B (rooms style) are
//      generated; every floor is simulated (robot coverage route, clear air), and so are the
//      two real floor plans of scenes/maps (willow-full, small_house), for a set time each,
//      as `scene generate` and `simulate` do it.
//   2. The training set: every floor of A but its top one, as `dataset --target-pairs` writes
//      it.
//   3. The perceptual loss's feature network is trained on it; then every network row is
//      trained on it for the same budget of `minutes` (the schedule decays over the budget's
//      second half), from the same seed.
//   4. Every row reconstructs the test maps: cross-floor (A's top floor), cross-building
//      (B's floors), and the real floor plans. Scores against the lidar map and against the
//      floor-plan truth's visible surface (mapping/visible_truth.h): occupied IoU over the
//      whole map and the mean over the trajectory's patches (those with a wall in the
//      reference), milliMap's L1 (mapping/metrics.h) and the Chamfer distance.
// Finished steps are kept in the work folder and skipped when the command runs again.

#include <cstdint>
#include <string>
#include <vector>

#include "models/options/reconstruction_options.h"

namespace millimap::experiments {

struct ExperimentPlan {
  int office_floors = 4;   // building A; its top floor is the cross-floor test
  int rooms_floors = 2;    // building B, the cross-building test
  bool real_plans = true;  // also test on scenes/maps' two real buildings
  uint64_t seed = 1;
  double floor_duration_s = 0;   // simulated s per generated floor (0: the whole route)
  double real_duration_s = 240;  // simulated s per real floor plan
  size_t target_pairs = 12000;   // training pairs (milliMap: 12,000 from 3 floors)
  double minutes = 10;           // training budget of every network row
  int max_steps = 0;             // cap per row (0: none; the quick variant)
  int feature_steps = 0;         // cap of the feature network (0: its config's epochs)
  int threads = 2;
  std::string work;  // folder of buildings, runs, datasets and models
  std::string out;   // tables
  bool IsValid(std::string* error) const;
};

// The quick variant for CI: one training floor, one test floor per building, a few seconds of
// simulation, a few hundred pairs, a few steps per row, no real plans.
ExperimentPlan QuickPlan(const std::string& work, const std::string& out);

// One network row: its name and how it is trained.
struct ExperimentRow {
  std::string name;
  bool network = true;  // false: the raw radar grid or line fitting
  models::TrainOptions options;
};

// The rows of the table, the networks' options derived from `base` (configs/train/default.yaml).
std::vector<ExperimentRow> ExperimentRows(const models::TrainOptions& base);

// Runs the whole protocol and writes out/reconstruction.csv and out/reconstruction.md.
void RunReconstructionExperiment(const ExperimentPlan& plan);

}  // namespace millimap::experiments
