#pragma once
// The insertion rate of our 2-D occupancy grid against OctoMap's OcTree (Hornung et al. 2013)
// on the same scans (`millimap bench mapping`): synthetic planar lidar scans of the box room
// (tools/fixtures/box_room.h) along a loop, inserted with the same resolution and max range
// (OctoMap: insertPointCloud). Both run on one thread (Debian's liboctomap is built without
// OpenMP) and are timed by the CPU time of that thread: on a machine shared with other jobs,
// wall time measures the neighbours as much as the code. Rounds alternate the two, each from
// an empty map; the best time of each counts (the machine's other load only ever adds time).
// The two maps are also compared at the scan height, as a check that both consumed the same
// rays.

#include "mapping/metrics.h"

namespace millimap::benchmarks {

struct MappingBenchmarkOptions {
  int scans = 50;           // poses along the loop
  int rays = 1800;          // beams per scan, evenly over 360 degrees
  double resolution = 0.1;  // m per cell / voxel
  double max_range = 10.0;  // m; longer beams only clear free space
  int repeats = 5;          // rounds of both maps; the best time of each counts
};

struct MappingBenchmark {
  double rays = 0;                // scans x rays per scan, inserted in each round
  double millimap_s = 0;          // best CPU seconds of one round of our grid
  double octomap_s = 0;           // and of OctoMap's
  double slice_z_m = 0;           // the scans' height, where OctoMap's slice is compared
  mapping::MapMetrics agreement;  // OctoMap's slice against our grid (its observed cells)
  double millimap_rays_per_s() const { return rays / millimap_s; }
  double octomap_rays_per_s() const { return rays / octomap_s; }
};

// InputError naming the flags for a count or a length that is not positive.
MappingBenchmark RunMappingBenchmark(const MappingBenchmarkOptions& options);

}  // namespace millimap::benchmarks
