// End to end: a simulated lidar run of a known plan, mapped with the true poses, against the
// plan's own raster: `simulate` -> `map --sensor lidar --poses truth` -> `scene raster` ->
// `evaluate --visible-truth --min-iou 0.9`.
//
// What the comparison has to allow for, and why (measured on scenes/three_rooms.yaml):
// - The raster marks every cell a wall covers; a lidar sees only the face turned to it. The
//   0.3 m shell is four 0.1 m cells of which the inside one can be seen, so against the full
//   raster even a noise-free lidar scores an occupied IoU of 0.33. --visible-truth keeps the
//   raster's wall faces (occupied cells next to free space) and excludes the inside of solids,
//   as unknown truth cells are excluded (mapping/visible_truth.h).
// - Glass: the 905 nm beam passes panes (sim/lidar), the raster holds them. The plan has none,
//   so every truth face is one the lidar can return from (scenes/three_rooms.yaml).
// - Range noise against the 0.1 m grid: a face in the middle of a cell is 5 cm from the next
//   cell. Within one scan an occupied cell wins over free (OctoMap's rule, mapping/), and about
//   a hundred endpoints land near each face cell per scan, so a cell one step off the face gets
//   a hit whenever one endpoint strays 5 cm, and is mapped occupied. With the VLP-16's
//   3 cm sigma (configs/lidar/vlp16.yaml, ~5 % of endpoints beyond 5 cm) that happens every
//   scan: walls map three cells thick and the IoU against the visible faces is 0.63; at 2 cm it
//   is 0.87, at 1.5 cm 0.975, at 1 cm and noise-free 0.97. The test therefore uses a lidar of
//   1 cm range noise (otherwise the bundled VLP-16), which isolates what it checks: that the
//   simulated scans, the extrinsic, the poses, the height slice, the mapper and the raster all
//   agree to a cell.

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "tests/e2e/cli_runner.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {

using testing::RunMillimap;

TEST(LidarTruthCli, SlowLidarMapOfKnownPlanReachesIou09) {
  const std::string d = testing::TestFolder() + "/";
  const std::string plan = std::string(MILLIMAP_SOURCE_DIR) + "/scenes/three_rooms.yaml";
  // The bundled VLP-16 with 1 cm range noise (the file's other keys, its mount included, kept).
  {
    std::ifstream in(std::string(MILLIMAP_SOURCE_DIR) + "/configs/lidar/vlp16.yaml");
    std::ofstream out(d + "lidar.yaml");
    int replaced = 0;
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("range_noise_sigma_m:", 0) == 0) {
        line = "range_noise_sigma_m: 0.01  # m";
        ++replaced;
      }
      out << line << "\n";
    }
    ASSERT_EQ(replaced, 1);
  }

  auto r = RunMillimap("-q simulate --no-radar --seed 3 --scene " + plan + " --lidar " + d +
                       "lidar.yaml --out " + d + "run");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunMillimap("-q map --sensor lidar --poses truth --run " + d + "run --out " + d + "map.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The raster's default band, 0.2 to 1.8 m, is the lidar map's height slice.
  r = RunMillimap("-q scene raster --resolution 0.1 --scene " + plan + " --out " + d +
                  "truth.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const std::string compare = "evaluate --json --map " + d + "map.yaml --truth " + d + "truth.yaml";
  r = RunMillimap(compare + " --visible-truth --min-iou 0.9 --max-chamfer 0.05");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::printf("visible faces: %s", r.output.c_str());
  // Against the full raster the inside of the walls counts and no range sensor reaches 0.9.
  r = RunMillimap(compare + " --min-iou 0.9");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  std::printf("full raster: %s", r.output.c_str());
}

}  // namespace
}  // namespace millimap
