// `millimap bench mapping [--json]`: insertion rate of our 2-D occupancy grid against OctoMap's
// OcTree on the same synthetic scans of a box room, by the CPU time of one thread, and the two
// maps' agreement at the scan height (tools/benchmarks/mapping_benchmark.h).

#include <cstdio>
#include <memory>

#include "sim/core/json.h"
#include "tools/benchmarks/mapping_benchmark.h"
#include "tools/commands/commands.h"

namespace millimap::tools {
namespace {

struct BenchMappingFlags {
  benchmarks::MappingBenchmarkOptions options;
  bool json = false;
};

void PrintReport(const BenchMappingFlags& f, const benchmarks::MappingBenchmark& r) {
  const benchmarks::MappingBenchmarkOptions& options = f.options;
  const double ours_rate = r.millimap_rays_per_s();
  const double octomap_rate = r.octomap_rays_per_s();
  if (f.json) {
    const Json json = {{"scans", options.scans},
                       {"rays_per_scan", options.rays},
                       {"resolution_m", options.resolution},
                       {"max_range_m", options.max_range},
                       {"millimap_rays_per_s", ours_rate},
                       {"octomap_rays_per_s", octomap_rate},
                       {"ratio_vs_octomap", ours_rate / octomap_rate},
                       {"repeats", options.repeats},
                       {"agreement_iou_occupied", r.agreement.iou_occupied},
                       {"agreement_miou", r.agreement.miou}};
    std::printf("%s\n", JsonLine(json).c_str());
    return;
  }
  std::printf(
      "%d scans x %d rays, box room 19.9 m, %.2f m cells, max range %.1f m, "
      "1 thread, CPU time\n",
      options.scans, options.rays, options.resolution, options.max_range);
  std::printf("%-28s %14.0f rays/s  (best of %d: %.4f s)\n", "millimap OccupancyGrid (2-D)",
              ours_rate, options.repeats, r.millimap_s);
  std::printf("%-28s %14.0f rays/s  (best of %d: %.4f s)\n", "OctoMap OcTree (3-D)", octomap_rate,
              options.repeats, r.octomap_s);
  std::printf("%-28s %14.1f x\n", "ratio vs OctoMap", ours_rate / octomap_rate);
  std::printf("%-28s IoU occupied %.4f, mIoU %.4f (OctoMap's z = %.2f m slice vs ours)\n",
              "map agreement", r.agreement.iou_occupied, r.agreement.miou, r.slice_z_m);
}

}  // namespace

void AddBenchMappingCommand(CLI::App& app, CommandContext& context) {
  CLI::App* bench = CommandGroup(
      app, "bench", "Benchmarks: the speed of the simulators, the mapping and the dataset");
  CLI::App* cmd = bench->add_subcommand(
      "mapping", "Occupancy-grid insertion rate against OctoMap on the same synthetic scans");
  auto flags = std::make_shared<BenchMappingFlags>();
  benchmarks::MappingBenchmarkOptions& options = flags->options;
  cmd->add_option("--scans", options.scans, "Scans (poses along a loop)")->capture_default_str();
  cmd->add_option("--rays", options.rays, "Rays per scan")->capture_default_str();
  cmd->add_option("--resolution", options.resolution, "Cell size, m")->capture_default_str();
  cmd->add_option("--max-range", options.max_range, "Max range, m")->capture_default_str();
  cmd->add_option("--repeats", options.repeats, "Rounds of both maps (best time counts)")
      ->capture_default_str();
  cmd->add_flag("--json", flags->json, "Print one JSON object");
  cmd->callback([flags, &context] {
    PrintReport(*flags, benchmarks::RunMappingBenchmark(flags->options));
    context.exit_code = 0;
  });
}

}  // namespace millimap::tools
