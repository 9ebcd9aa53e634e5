#include "tools/benchmarks/mapping_benchmark.h"

#include <octomap/octomap.h>
#include <time.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <vector>

#include "mapping/map_alignment.h"
#include "mapping/occupancy_grid.h"
#include "sim/core/error.h"
#include "sim/core/progress.h"
#include "tools/fixtures/box_room.h"

namespace millimap::benchmarks {
namespace {

// CPU seconds of this thread.
double ThreadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// The OcTree's state at the height z of each cell of `box` (mid-voxel), as a CellState raster
// laid out like OccupancyGrid::ToRosMap (row 0 = largest y).
cv::Mat OctreeSlice(const octomap::OcTree& tree, const mapping::CellBox& box, double resolution,
                    double z) {
  cv::Mat states(box.Height(), box.Width(), CV_8UC1);
  for (int row = 0; row < box.Height(); ++row) {
    for (int col = 0; col < box.Width(); ++col) {
      const double x = (box.min_x + col + 0.5) * resolution;
      const double y = (box.max_y - row + 0.5) * resolution;
      const octomap::OcTreeNode* node = tree.search(x, y, z);
      const CellState s = node == nullptr             ? CellState::kUnknown
                          : tree.isNodeOccupied(node) ? CellState::kOccupied
                                                      : CellState::kFree;
      states.at<uint8_t>(row, col) = static_cast<uint8_t>(s);
    }
  }
  return states;
}

}  // namespace

MappingBenchmark RunMappingBenchmark(const MappingBenchmarkOptions& options) {
  RequireInput(options.scans > 0 && options.rays > 0 && options.repeats > 0,
               "--scans/--rays/--repeats", "expected positive counts");
  RequireInput(options.resolution > 0 && options.max_range > 0, "--resolution/--max-range",
               "expected positive metres");
  MappingBenchmark result;
  // The sensor sits mid-voxel (z = 0.25 m at 0.1 m) so both maps put the scan in one layer.
  result.slice_z_m = 2.5 * options.resolution;
  const double z = result.slice_z_m;
  const fixtures::BoxRoom room;  // 19.9 m x 19.9 m
  std::vector<mapping::Scan> scans;
  for (const Eigen::Isometry3d& pose : fixtures::BoxRoomLoop(room, options.scans, 3.0, z)) {
    // True ranges: each library cuts at max_range itself.
    scans.push_back(fixtures::SimulateBoxRoomScan(room, pose, options.rays, 1e9));
  }
  result.rays = static_cast<double>(options.scans) * options.rays;

  // OctoMap's input: the same points in the world frame, the sensor origins, the same max range.
  std::vector<octomap::Pointcloud> clouds(scans.size());
  for (size_t i = 0; i < scans.size(); ++i) {
    for (const Eigen::Vector3f& p : scans[i].points) {
      const Eigen::Vector3d w = scans[i].sensor_pose * p.cast<double>();
      clouds[i].push_back(static_cast<float>(w.x()), static_cast<float>(w.y()),
                          static_cast<float>(w.z()));
    }
  }
  mapping::OccupancyGridOptions grid_options;
  grid_options.resolution = options.resolution;
  grid_options.max_range = options.max_range;

  result.millimap_s = std::numeric_limits<double>::infinity();
  result.octomap_s = std::numeric_limits<double>::infinity();
  RosMap ours_map;
  mapping::CellBox box;
  std::unique_ptr<octomap::OcTree> tree;
  Progress progress("bench mapping", 2 * options.repeats);
  for (int round = 0; round < options.repeats; ++round) {
    mapping::OccupancyGrid grid(grid_options);
    double start = ThreadSeconds();
    for (const mapping::Scan& scan : scans) grid.InsertScan(scan);
    result.millimap_s = std::min(result.millimap_s, ThreadSeconds() - start);
    progress.Advance();
    if (round == 0) {
      box = grid.ObservedBox();
      ours_map = grid.ToRosMap(box);
    }
    tree = std::make_unique<octomap::OcTree>(options.resolution);
    start = ThreadSeconds();
    for (size_t i = 0; i < scans.size(); ++i) {
      const Eigen::Vector3d o = scans[i].sensor_pose.translation();
      tree->insertPointCloud(clouds[i], octomap::point3d(o.x(), o.y(), o.z()), options.max_range);
    }
    result.octomap_s = std::min(result.octomap_s, ThreadSeconds() - start);
    progress.Advance();
  }
  progress.Finish();
  result.agreement = mapping::CompareStates(OctreeSlice(*tree, box, options.resolution, z),
                                            mapping::StatesOf(ours_map), options.resolution);
  return result;
}

}  // namespace millimap::benchmarks
