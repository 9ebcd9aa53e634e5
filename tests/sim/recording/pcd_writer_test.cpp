#include "sim/recording/pcd_writer.h"

#include <gtest/gtest.h>

#include <sstream>

namespace millimap {
namespace {

TEST(PcdWriter, HeaderAndOneLinePerPoint) {
  RadarPoint a;
  a.x = 1.5f, a.y = -0.25f, a.z = 0.125f, a.velocity = -2, a.snr_db = 17.5f;
  a.is_ghost = true, a.bounces = 2, a.element = 42, a.semantic_class = SemanticClass::kGlass;
  a.is_geometric_ghost = true;
  RadarPoint b;
  const std::string text = RadarPointsToPcd({a, b});
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 13u);  // comment + 10 header lines + 2 points
  EXPECT_EQ(lines[1], "VERSION 0.7");
  EXPECT_EQ(lines[2],
            "FIELDS x y z velocity snr_db is_ghost bounces element class ghost_geometric");
  EXPECT_EQ(lines[3], "SIZE 4 4 4 4 4 1 4 4 1 1");
  EXPECT_EQ(lines[4], "TYPE F F F F F U I U U U");
  EXPECT_EQ(lines[6], "WIDTH 2");
  EXPECT_EQ(lines[9], "POINTS 2");
  EXPECT_EQ(lines[10], "DATA ascii");
  EXPECT_EQ(lines[11], "1.5 -0.25 0.125 -2 17.5 1 2 42 2 1");
  EXPECT_EQ(lines[12], "0 0 0 0 0 0 1 0 4 0");
  EXPECT_EQ(RadarPointsToPcd({}).find("POINTS 0\nDATA ascii\n") != std::string::npos, true);
}

}  // namespace
}  // namespace millimap
