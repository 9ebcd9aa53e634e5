#include "mapping/trajectory_patches.h"

#include <cmath>
#include <sstream>

#include "sim/core/error.h"

namespace millimap::mapping {

std::string TrajectoryPatch::ToString() const {
  std::ostringstream s;
  s << "TrajectoryPatch{" << window.ToString() << ", poses " << first_pose << ".." << last_pose
    << "}";
  return s.str();
}

std::vector<TrajectoryPatch> TrajectoryPatches(const RosMap& frame,
                                               const std::vector<Eigen::Vector2d>& positions,
                                               int size) {
  RequireInput(size >= 1, "TrajectoryPatches", "size: expected at least 1 pixel");
  std::vector<TrajectoryPatch> patches;
  if (positions.empty()) return patches;
  const Eigen::Vector2d first = WorldToPixel(frame, positions.front());
  // Lattice anchor: the top-left pixel of the patch centred on the first pose.
  const int anchor_col = static_cast<int>(std::floor(first.x())) - size / 2;
  const int anchor_row = static_cast<int>(std::floor(first.y())) - size / 2;
  auto tile_of = [&](const Eigen::Vector2d& pixel) {
    const double col = std::floor(pixel.x()) - anchor_col;
    const double row = std::floor(pixel.y()) - anchor_row;
    return Eigen::Vector2i(static_cast<int>(std::floor(col / size)),
                           static_cast<int>(std::floor(row / size)));
  };
  Eigen::Vector2i current(0, 0);
  for (size_t i = 0; i < positions.size(); ++i) {
    const Eigen::Vector2i tile = tile_of(WorldToPixel(frame, positions[i]));
    if (patches.empty() || tile != current) {
      current = tile;
      TrajectoryPatch p;
      p.window = {anchor_col + tile.x() * size, anchor_row + tile.y() * size, size, 0.0};
      p.first_pose = i;
      patches.push_back(p);
    }
    patches.back().last_pose = i;
  }
  return patches;
}

}  // namespace millimap::mapping
