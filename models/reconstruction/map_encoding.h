#pragma once
// How map pixels enter and leave the network. Inputs and targets are 8-bit images as the
// dataset holds them (map_saver pixels: 0 occupied, 205 unknown, 254 free; trajectory 0 / 255),
// scaled to [-1, 1] as pix2pixHD normalises its images: v = p / 127.5 - 1. An output value is
// read as the state whose encoded value is nearest: occupied below the midpoint of the occupied
// and unknown levels, free above the midpoint of the unknown and free levels, unknown between.

#include <opencv2/core.hpp>

#include <cstdint>

#include "sim/core/ros_map.h"

namespace millimap::models {

constexpr float EncodePixel(uint8_t pixel) { return pixel / 127.5f - 1.0f; }

constexpr float kOccupiedLevel = EncodePixel(kOccupiedPixel);  // -1
constexpr float kUnknownLevel = EncodePixel(kUnknownPixel);    // 0.608
constexpr float kFreeLevel = EncodePixel(kFreePixel);          // 0.992
constexpr float kOccupiedBelow = 0.5f * (kOccupiedLevel + kUnknownLevel);
constexpr float kFreeAbove = 0.5f * (kUnknownLevel + kFreeLevel);

constexpr CellState DecodeState(float value) {
  return value < kOccupiedBelow ? CellState::kOccupied
         : value > kFreeAbove   ? CellState::kFree
                                : CellState::kUnknown;
}

// map_saver pixels (CV_8UC1) of a network output patch (CV_32FC1, values in [-1, 1]).
cv::Mat DecodeMapPixels(const cv::Mat& output);

}  // namespace millimap::models
