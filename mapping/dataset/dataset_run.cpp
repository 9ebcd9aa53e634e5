#include "mapping/dataset/dataset_run.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "mapping/map_alignment.h"
#include "mapping/patches.h"
#include "sim/core/error.h"

namespace millimap::mapping {

std::string ToString(LayerRegion region) {
  switch (region) {
    case LayerRegion::kRadarView:
      return "radar";
    case LayerRegion::kRadarFootprint:
      return "radar-fov";
    case LayerRegion::kWhole:
      break;
  }
  return "whole";
}

LayerRegion ParseLayerRegion(const std::string& text, const std::string& where) {
  if (text == "whole") return LayerRegion::kWhole;
  if (text == "radar") return LayerRegion::kRadarView;
  if (text == "radar-fov") return LayerRegion::kRadarFootprint;
  ThrowInputError(where, "expected whole, radar or radar-fov, got '" + text + "'");
}

std::string DatasetRun::ToString() const {
  std::ostringstream s;
  s << "DatasetRun{" << name << ", scene '" << scene << "', floor " << floor << ", smoke "
    << smoke_extinction_per_m << " /m, seed " << seed << ", " << lidar.ToString()
    << (truth.empty() ? ", no truth" : ", truth " + mapping::ToString(truth_region)) << "}";
  return s.str();
}

DatasetRun MakeDatasetRun(const std::string& name, const RecordingMap& radar,
                          const RecordingMap& lidar) {
  RequireInput(radar.grid.resolution() == lidar.grid.resolution(), name,
               "radar and lidar maps must have the same resolution");
  CellBox box = radar.grid.ObservedBox();
  box.Extend(lidar.grid.ObservedBox());
  RequireInput(!box.Empty(), name, "neither the radar nor the lidar observed any cell");
  DatasetRun run;
  run.name = name;
  run.radar = radar.grid.ToRosMap(box);
  run.lidar = lidar.grid.ToRosMap(box);
  run.trajectory = TrajectoryRaster(run.radar, radar.trajectory);
  run.radar_hits = radar.grid.HitImage(box);
  run.positions = radar.trajectory;
  return run;
}

void SetTruth(const RosMap& truth, const std::string& truth_name, DatasetRun* run) {
  run->truth = PixelsOf(AlignStates(truth, run->lidar, truth_name));
}

std::string RunNameFromPath(const std::string& dir) {
  std::filesystem::path p(dir);
  while (!p.empty() && p.filename().empty()) p = p.parent_path();  // "runs/a/" -> "runs/a"
  std::string name = p.filename().string();
  if (name.empty() || name == "." || name == "..") {
    name = std::filesystem::absolute(p).lexically_normal().filename().string();
  }
  for (char& c : name) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '-';
    if (!ok) c = '_';
  }
  return name.empty() ? "run" : name;
}

Eigen::Vector3d WindowCentrePose(const RosMap& grid, int col, int row, int size, double yaw) {
  // Continuous pixel (u, v) of the centre, v counted up from the bottom edge; map_server's
  // origin is the bottom-left corner, rotated by its yaw.
  const double u = (col + 0.5 * size) * grid.resolution;
  const double v = (grid.height() - (row + 0.5 * size)) * grid.resolution;
  const double c = std::cos(grid.origin.z()), s = std::sin(grid.origin.z());
  return {grid.origin.x() + c * u - s * v, grid.origin.y() + s * u + c * v, yaw + grid.origin.z()};
}

}  // namespace millimap::mapping
