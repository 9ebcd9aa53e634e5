#pragma once
// A tiny training set for the reconstruction tests, drawn by hand and written with
// mapping::WriteDataset (no simulator): a rectangular room with an inner wall, its lidar map
// (walls occupied, inside free, outside unknown), the same as truth, and a sparse radar map
// (about a third of the wall cells dropped, a few ghost cells, seeded) along a straight path.
// Its hits: 4 on each occupied radar cell, 1 on each dropped wall cell (a hit that later rays
// freed).

#include <string>
#include <vector>

#include "mapping/dataset/dataset_writer.h"
#include "mapping/occupancy_grid.h"
#include "mapping/patches.h"
#include "sim/core/random.h"
#include "sim/core/ros_map.h"

namespace millimap::models::tiny {

inline mapping::DatasetRun TinyRun(const std::string& name, uint64_t seed) {
  const int width = 128, height = 96;
  mapping::DatasetRun run;
  run.name = name;
  run.scene = "tiny_room";
  run.seed = seed;
  RosMap grid;
  grid.resolution = 0.1;
  grid.image = cv::Mat(height, width, CV_8UC1, cv::Scalar(kUnknownPixel));
  run.lidar = grid;
  run.lidar.image = grid.image.clone();
  cv::Mat& lidar = run.lidar.image;
  lidar(cv::Rect(10, 10, width - 20, height - 20)).setTo(kFreePixel);
  const auto wall = [&lidar](cv::Rect r) { lidar(r).setTo(kOccupiedPixel); };
  wall({10, 10, width - 20, 1});
  wall({10, height - 11, width - 20, 1});
  wall({10, 10, 1, height - 20});
  wall({width - 11, 10, 1, height - 20});
  wall({60, 10, 1, 50});  // the inner wall
  run.truth = lidar.clone();
  run.radar = run.lidar;
  run.radar.image = cv::Mat(height, width, CV_8UC1, cv::Scalar(kUnknownPixel));
  run.radar_hits = cv::Mat(height, width, CV_8UC1, cv::Scalar(0));
  Random random(seed);
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      const uint8_t truth = lidar.at<uint8_t>(r, c);
      uint8_t& out = run.radar.image.at<uint8_t>(r, c);
      if (truth == kOccupiedPixel) {
        out = random.Bernoulli(0.65) ? kOccupiedPixel : kFreePixel;
      } else if (truth == kFreePixel) {
        out = random.Bernoulli(0.02) ? kOccupiedPixel : kFreePixel;
      }
      if (out == kOccupiedPixel || truth == kOccupiedPixel) {
        run.radar_hits.at<uint8_t>(r, c) = mapping::HitPixel(out == kOccupiedPixel ? 4 : 1);
      }
    }
  }
  run.trajectory = cv::Mat(height, width, CV_8UC1, cv::Scalar(0));
  run.trajectory.row(height / 2).colRange(15, width - 15).setTo(mapping::kTrajectoryPixel);
  for (int c = 15; c < width - 15; c += 5) {
    run.positions.emplace_back(run.radar.PixelCenter(c, height / 2));
  }
  return run;
}

// Writes two tiny runs to `dir` (pairs: 2 runs x 12 tiles x (1 + augmentations)).
inline void WriteTinyDataset(const std::string& dir, int augmentations = 1, uint64_t seed = 1) {
  mapping::DatasetOptions options;
  options.patches.augmentations = augmentations;
  options.patches.seed = seed;
  options.test_fraction = 0.25;
  options.threads = 1;
  mapping::WriteDataset({TinyRun("room_a", seed), TinyRun("room_b", seed + 1)}, dir, options);
}

}  // namespace millimap::models::tiny
