#pragma once
// Small hand-made three-state maps for the mapping tests: F, O, U and States(rows, cols, {...}).

#include <opencv2/core.hpp>

#include <cstdint>
#include <initializer_list>

#include "sim/core/ros_map.h"

namespace millimap::mapping::test {

constexpr uint8_t F = static_cast<uint8_t>(CellState::kFree);
constexpr uint8_t O = static_cast<uint8_t>(CellState::kOccupied);
constexpr uint8_t U = static_cast<uint8_t>(CellState::kUnknown);

// A CV_8UC1 map of cell states, row by row.
inline cv::Mat States(int rows, int cols, std::initializer_list<uint8_t> values) {
  cv::Mat m(rows, cols, CV_8UC1);
  auto it = values.begin();
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m.at<uint8_t>(r, c) = *it++;
  return m;
}

}  // namespace millimap::mapping::test
