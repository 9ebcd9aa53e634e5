// `millimap bench mapping [--json]`: insertion rate of our 2-D occupancy grid against OctoMap's
// OcTree (Hornung et al. 2013) on the same scans: synthetic planar lidar scans of a box room
// along a loop, inserted with the same resolution and max range (OctoMap: insertPointCloud).
// Both run on one thread (Debian's liboctomap is built without OpenMP). The two maps are also
// compared at the scan height, as a check that both consumed the same rays.

#include <octomap/octomap.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "mapping/map_alignment.h"
#include "mapping/metrics.h"
#include "mapping/occupancy_grid.h"
#include "sim/core/error.h"
#include "sim/core/json.h"
#include "sim/core/progress.h"
#include "tools/commands/commands.h"
#include "tools/fixtures/box_room.h"

namespace millimap::tools {
namespace {

struct BenchOptions {
  int scans = 50;           // poses along the loop
  int rays = 1800;          // beams per scan, evenly over 360 degrees
  double resolution = 0.1;  // m per cell / voxel
  double max_range = 10.0;  // m; longer beams only clear free space
  int repeats = 5;          // rounds of both maps; the best time of each counts
  bool json = false;
};

// CPU seconds of this thread: on a machine shared with other jobs, wall time measures the
// neighbours as much as the code, so both maps are timed by the CPU time they use.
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

void RunBench(const BenchOptions& options) {
  RequireInput(options.scans > 0 && options.rays > 0 && options.repeats > 0,
               "--scans/--rays/--repeats", "expected positive counts");
  RequireInput(options.resolution > 0 && options.max_range > 0, "--resolution/--max-range",
               "expected positive metres");
  // The sensor sits mid-voxel (z = 0.25 m at 0.1 m) so both maps put the scan in one layer.
  const double z = 2.5 * options.resolution;
  const fixtures::BoxRoom room;  // 19.9 m x 19.9 m
  std::vector<mapping::Scan> scans;
  for (const Eigen::Isometry3d& pose : fixtures::BoxRoomLoop(room, options.scans, 3.0, z)) {
    // True ranges: each library cuts at max_range itself.
    scans.push_back(fixtures::SimulateBoxRoomScan(room, pose, options.rays, 1e9));
  }
  const double rays = static_cast<double>(options.scans) * options.rays;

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

  // Rounds alternate the two, each from an empty map; the best time of each counts (the
  // machine's other load only ever adds time).
  double ours_seconds = std::numeric_limits<double>::infinity();
  double octomap_seconds = std::numeric_limits<double>::infinity();
  RosMap ours_map;
  mapping::CellBox box;
  std::unique_ptr<octomap::OcTree> tree;
  Progress progress("bench mapping", 2 * options.repeats);
  for (int round = 0; round < options.repeats; ++round) {
    mapping::OccupancyGrid grid(grid_options);
    double start = ThreadSeconds();
    for (const mapping::Scan& scan : scans) grid.InsertScan(scan);
    ours_seconds = std::min(ours_seconds, ThreadSeconds() - start);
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
    octomap_seconds = std::min(octomap_seconds, ThreadSeconds() - start);
    progress.Advance();
  }
  progress.Finish();

  const double ours_rate = rays / ours_seconds;
  const double octomap_rate = rays / octomap_seconds;
  const mapping::MapMetrics agreement =
      mapping::CompareStates(OctreeSlice(*tree, box, options.resolution, z),
                             mapping::StatesOf(ours_map), options.resolution);
  if (options.json) {
    const Json json = {{"scans", options.scans},
                       {"rays_per_scan", options.rays},
                       {"resolution_m", options.resolution},
                       {"max_range_m", options.max_range},
                       {"millimap_rays_per_s", ours_rate},
                       {"octomap_rays_per_s", octomap_rate},
                       {"ratio_vs_octomap", ours_rate / octomap_rate},
                       {"repeats", options.repeats},
                       {"agreement_iou_occupied", agreement.iou_occupied},
                       {"agreement_miou", agreement.miou}};
    std::printf("%s\n", JsonLine(json).c_str());
    return;
  }
  std::printf(
      "%d scans x %d rays, box room 19.9 m, %.2f m cells, max range %.1f m, "
      "1 thread, CPU time\n",
      options.scans, options.rays, options.resolution, options.max_range);
  std::printf("%-28s %14.0f rays/s  (best of %d: %.4f s)\n", "millimap OccupancyGrid (2-D)",
              ours_rate, options.repeats, ours_seconds);
  std::printf("%-28s %14.0f rays/s  (best of %d: %.4f s)\n", "OctoMap OcTree (3-D)", octomap_rate,
              options.repeats, octomap_seconds);
  std::printf("%-28s %14.1f x\n", "ratio vs OctoMap", ours_rate / octomap_rate);
  std::printf("%-28s IoU occupied %.4f, mIoU %.4f (OctoMap's z = %.2f m slice vs ours)\n",
              "map agreement", agreement.iou_occupied, agreement.miou, z);
}

}  // namespace

void AddBenchMappingCommand(CLI::App& app, CommandContext& context) {
  CLI::App* bench = CommandGroup(
      app, "bench", "Benchmarks: the speed of the simulators, the mapping and the dataset");
  CLI::App* cmd = bench->add_subcommand(
      "mapping", "Occupancy-grid insertion rate against OctoMap on the same synthetic scans");
  auto options = std::make_shared<BenchOptions>();
  cmd->add_option("--scans", options->scans, "Scans (poses along a loop)")->capture_default_str();
  cmd->add_option("--rays", options->rays, "Rays per scan")->capture_default_str();
  cmd->add_option("--resolution", options->resolution, "Cell size, m")->capture_default_str();
  cmd->add_option("--max-range", options->max_range, "Max range, m")->capture_default_str();
  cmd->add_option("--repeats", options->repeats, "Rounds of both maps (best time counts)")
      ->capture_default_str();
  cmd->add_flag("--json", options->json, "Print one JSON object");
  cmd->callback([options, &context] {
    RunBench(*options);
    context.exit_code = 0;
  });
}

}  // namespace millimap::tools
