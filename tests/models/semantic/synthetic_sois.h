#pragma once
// Test data for the surface classifiers: SOIs of four classes with known shapes and levels,
// in stops of `per_stop` near-duplicate profiles (seeded noise), as a SoiDataset.
//   wall  [20 50 58 50 44 38]  front echo, a second echo 3 bins on (a stud cavity)
//   door  [20 46 52 49 47 40]  weaker, broad (a hollow leaf)
//   glass [20 55 64 44 30 25]  strong and narrow (a pane)
//   lift  [20 68 76 60 40 30]  strongest (metal)
// plus per-stop offsets (standoff and angle) and per-profile noise.

#include <vector>

#include "models/features/soi_dataset.h"
#include "sim/core/random.h"

namespace millimap::testing {

inline SoiDataset SyntheticSois(int stops_per_class, int per_stop, uint64_t seed,
                                double noise_db = 1.0, bool with_other = false) {
  static const float kShapes[5][6] = {{20, 50, 58, 50, 44, 38},
                                      {20, 46, 52, 49, 47, 40},
                                      {20, 55, 64, 44, 30, 25},
                                      {20, 68, 76, 60, 40, 30},
                                      {20, 35, 40, 40, 40, 40}};  // other: a flat slope
  SoiDataset data;
  data.bin_m = 0.0409;
  data.unit = "dB";
  data.runs = {"synthetic"};
  data.options.width = 6;
  Random random(seed);
  const int classes = with_other ? 5 : 4;
  for (int c = 0; c < classes; ++c) {
    for (int g = 0; g < stops_per_class; ++g) {
      const double offset = random.Normal(0, 2);  // the stop's own level
      for (int i = 0; i < per_stop; ++i) {
        SoiSample s;
        s.label = static_cast<SemanticClass>(c);
        s.group = data.num_groups;
        s.time = 10.0 * data.num_groups + 0.1 * i;
        s.start_bin = 10;
        s.peak_bin = 12;
        for (float v : kShapes[c])
          s.soi.push_back(static_cast<float>(v + offset + random.Normal(0, noise_db)));
        data.samples.push_back(s);
      }
      ++data.num_groups;
    }
  }
  return data;
}

}  // namespace millimap::testing
