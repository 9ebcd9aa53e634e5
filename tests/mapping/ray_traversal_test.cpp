#include "mapping/ray_traversal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/core/random.h"

namespace millimap::mapping {
namespace {

using Cells = std::vector<GridCell>;

std::string Describe(const Cells& cells) {
  std::string s;
  for (const GridCell& c : cells) s += c.ToString() + " ";
  return s;
}

void ExpectCells(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Cells& expected) {
  const Cells got = TraverseCells(a, b);
  EXPECT_EQ(got, expected) << "got " << Describe(got) << "expected " << Describe(expected);
}

TEST(RayTraversal, AxisAlignedBothWays) {
  ExpectCells({0.5, 0.5}, {3.5, 0.5}, {{0, 0}, {1, 0}, {2, 0}, {3, 0}});
  ExpectCells({3.5, 0.5}, {0.5, 0.5}, {{3, 0}, {2, 0}, {1, 0}, {0, 0}});
  // x stays in column 0 while y runs from 3.7 down to 0.1.
  ExpectCells({0.2, 3.7}, {0.9, 0.1}, {{0, 3}, {0, 2}, {0, 1}, {0, 0}});
}

TEST(RayTraversal, SameCell) { ExpectCells({0.1, 0.2}, {0.9, 0.8}, {{0, 0}}); }

TEST(RayTraversal, ExactDiagonalsStepThroughCorners) {
  // (0.5,0.5) -> (2.5,2.5) crosses x = 1 and y = 1 both at t = 0.25: the corner (1,1), so the
  // cells (1,0) and (0,1) are only touched at a point and are not visited.
  ExpectCells({0.5, 0.5}, {2.5, 2.5}, {{0, 0}, {1, 1}, {2, 2}});
  ExpectCells({2.5, 0.5}, {0.5, 2.5}, {{2, 0}, {1, 1}, {0, 2}});
  ExpectCells({-0.5, -0.5}, {-2.5, -2.5}, {{-1, -1}, {-2, -2}, {-3, -3}});
}

TEST(RayTraversal, ShallowSlope) {
  // (0.5,0.5) -> (2.5,1.5): x = 1 at t = 0.25, y = 1 at t = 0.5 (point (1.5, 1)), x = 2 at
  // t = 0.75.
  ExpectCells({0.5, 0.5}, {2.5, 1.5}, {{0, 0}, {1, 0}, {1, 1}, {2, 1}});
  // Reversed: y = 1 at t = 0.5 (point (1.5, 1)) after x = 2 at t = 0.25.
  ExpectCells({2.5, 1.5}, {0.5, 0.5}, {{2, 1}, {1, 1}, {1, 0}, {0, 0}});
}

TEST(RayTraversal, StartsOnBoundaries) {
  // Start x = 1.0 lies in cell 1 (floor); heading -x the ray leaves it at t = 0.
  ExpectCells({1.0, 0.5}, {-0.5, 0.5}, {{1, 0}, {0, 0}, {-1, 0}});
  ExpectCells({1.0, 0.5}, {2.5, 0.5}, {{1, 0}, {2, 0}});
  // Start on the corner (1,1) heading to (-1,-1): ties at t = 0 and t = 0.5 step diagonally; the
  // end point -1.0 lies in cell -1.
  ExpectCells({1.0, 1.0}, {-1.0, -1.0}, {{1, 1}, {0, 0}, {-1, -1}});
  // Ends exactly on a boundary: x = 2.0 lies in cell 2.
  ExpectCells({0.5, 0.5}, {2.0, 0.5}, {{0, 0}, {1, 0}, {2, 0}});
}

TEST(RayTraversal, RandomSegmentsMatchDenseSampling) {
  // Invariants on random segments: ends in the right cells, each step moves to an 8-neighbour,
  // no cell twice, and every cell a dense sample of the segment falls in is visited.
  Random random(7);
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Vector2d a(random.Uniform(-20, 20), random.Uniform(-20, 20));
    const Eigen::Vector2d b(random.Uniform(-20, 20), random.Uniform(-20, 20));
    const Cells cells = TraverseCells(a, b);
    ASSERT_EQ(cells.front(), CellOf(a));
    ASSERT_EQ(cells.back(), CellOf(b));
    for (size_t i = 1; i < cells.size(); ++i) {
      ASSERT_LE(std::abs(cells[i].x - cells[i - 1].x), 1);
      ASSERT_LE(std::abs(cells[i].y - cells[i - 1].y), 1);
      ASSERT_NE(cells[i], cells[i - 1]);
    }
    const int bound = std::abs(CellOf(b).x - CellOf(a).x) + std::abs(CellOf(b).y - CellOf(a).y) + 1;
    ASSERT_LE(static_cast<int>(cells.size()), bound);
    for (int k = 0; k <= 4000; ++k) {
      const GridCell c = CellOf(a + (b - a) * (k / 4000.0));
      ASSERT_NE(std::find(cells.begin(), cells.end(), c), cells.end())
          << "trial " << trial << " misses " << c.ToString();
    }
  }
}

}  // namespace
}  // namespace millimap::mapping
