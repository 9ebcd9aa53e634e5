#pragma once
// The inverse sensor model learnt from a reference map (Thrun, Burgard & Fox, Probabilistic
// Robotics, 2005, sec. 9.2: with a uniform prior, an event z adds log[p(z | occ) / p(z | free)]
// to a cell's log-odds). A scan touches a cell once, by a hit or by a pass (a miss update,
// mapping/occupancy_grid.h); over the cells that a reference map (a lidar map of the same run,
// or the floor-plan truth, on the grid's cell lattice) calls occupied and those it calls free,
//   p(hit | c) = hits / (hits + passes) in class c,  p(pass | c) = 1 - p(hit | c),
//   prob_hit  = p(hit | occ) / (p(hit | occ) + p(hit | free)),
//   prob_miss = p(pass | occ) / (p(pass | occ) + p(pass | free)).
// A radar's detections are sparse, so a hit is far likelier in a wall cell than in free space,
// while its rays reach behind walls (penetration, multipath, azimuth error), so a pass is common
// in both; the fit weighs each event by how much it tells the classes apart.

#include <cstdint>
#include <string>

#include "mapping/occupancy_grid.h"
#include "mapping/occupancy_model.h"
#include "mapping/recording_mapper.h"
#include "sim/core/ros_map.h"
#include "sim/recording/recording_reader.h"

namespace millimap::mapping {

struct InverseModelCounts {
  int64_t occupied_cells = 0;  // reference-occupied cells the grid observed
  int64_t free_cells = 0;
  int64_t occupied_hits = 0;  // events in them, one per scan that touched a cell
  int64_t occupied_passes = 0;
  int64_t free_hits = 0;
  int64_t free_passes = 0;

  void Add(const InverseModelCounts& other);
  double HitShareOccupied() const;  // p(hit | occ); NaN without events
  double HitShareFree() const;      // p(hit | free)
  std::string ToString() const;
};

// The events of `grid`'s cells under `reference`'s occupied and free pixels (unknown ones are
// skipped). Each reference pixel is read at its centre's grid cell; InputError unless the
// reference has the grid's resolution and an unrotated origin.
InverseModelCounts CountSensorEvents(const OccupancyGrid& grid, const RosMap& reference);

// The radar events of `run` under its lidar map: both streams mapped with `options` (its sensor
// is ignored; the same poses for both), then CountSensorEvents. MapRecording's errors, naming the
// run, when either stream is missing.
InverseModelCounts CountRadarEventsAgainstLidar(const RecordingReader& run,
                                                RecordingMapOptions options);

// `base` with prob_hit and prob_miss fitted to `counts` (the formulas above). InputError when a
// class has no events, or when the fit is no model that maps (a hit no likelier in occupied
// cells than in free ones, or the fitted probabilities outside base's clamps).
OccupancyModel FitInverseModel(const InverseModelCounts& counts, const OccupancyModel& base);

}  // namespace millimap::mapping
