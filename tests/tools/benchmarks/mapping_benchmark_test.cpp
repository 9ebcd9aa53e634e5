// The mapping benchmark (tools/benchmarks/mapping_benchmark.h) on a few scans of the box room:
// both maps take every ray, their times are positive CPU seconds, and the two maps agree at the
// scan height (here they match cell for cell). No timed assertion: only sane figures.

#include "tools/benchmarks/mapping_benchmark.h"

#include <gtest/gtest.h>

#include "tests/support/input_error.h"

namespace millimap::benchmarks {
namespace {

MappingBenchmarkOptions FewScans() {
  MappingBenchmarkOptions o;
  o.scans = 4;
  o.rays = 360;
  o.repeats = 2;
  return o;
}

TEST(RunMappingBenchmark, TimesBothMapsOnTheSameRaysAndTheyAgree) {
  const MappingBenchmark r = RunMappingBenchmark(FewScans());
  EXPECT_EQ(r.rays, 4 * 360);
  EXPECT_GT(r.millimap_s, 0);
  EXPECT_GT(r.octomap_s, 0);
  EXPECT_DOUBLE_EQ(r.millimap_rays_per_s(), r.rays / r.millimap_s);
  EXPECT_DOUBLE_EQ(r.octomap_rays_per_s(), r.rays / r.octomap_s);
  EXPECT_DOUBLE_EQ(r.slice_z_m, 0.25);
  EXPECT_GT(r.agreement.cells_compared, 0);
  EXPECT_GT(r.agreement.iou_occupied, 0.99) << r.agreement.ToString();
  EXPECT_GT(r.agreement.miou, 0.99) << r.agreement.ToString();
}

TEST(RunMappingBenchmark, NamesTheFlagsOfACountOrLengthThatIsNotPositive) {
  MappingBenchmarkOptions o = FewScans();
  o.repeats = 0;
  EXPECT_NE(testing::InputErrorOf([&] { RunMappingBenchmark(o); }).find("--repeats"),
            std::string::npos);
  o = FewScans();
  o.max_range = 0;
  EXPECT_NE(testing::InputErrorOf([&] { RunMappingBenchmark(o); }).find("--max-range"),
            std::string::npos);
}

}  // namespace
}  // namespace millimap::benchmarks
