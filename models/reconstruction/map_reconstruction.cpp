#include "models/reconstruction/map_reconstruction.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <utility>

#include "mapping/patch_stitching.h"
#include "sim/core/error.h"

namespace millimap::models {
namespace {

// Every tile of the lattice of step `step` (anchored where the trajectory's patches are) that
// holds a known cell.
std::vector<mapping::PatchWindow> ObservedWindows(const RosMap& radar,
                                                  const mapping::PatchWindow& anchor, int step) {
  const int size = anchor.size;
  const auto floor_div = [step](int v) {
    return static_cast<int>(std::floor(static_cast<double>(v) / step));
  };
  // The first tile reaching onto the map starts up to size - 1 px before it.
  const int first_col = floor_div(-anchor.col - size + step);
  const int last_col = floor_div(radar.width() - 1 - anchor.col);
  const int first_row = floor_div(-anchor.row - size + step);
  const int last_row = floor_div(radar.height() - 1 - anchor.row);
  std::vector<mapping::PatchWindow> windows;
  for (int tr = first_row; tr <= last_row; ++tr) {
    for (int tc = first_col; tc <= last_col; ++tc) {
      const mapping::PatchWindow w{anchor.col + tc * step, anchor.row + tr * step, size, 0.0};
      const cv::Rect tile = cv::Rect(w.col, w.row, size, size) & cv::Rect(0, 0, radar.width(),
                                                                           radar.height());
      if (tile.empty()) continue;
      const cv::Mat cells = radar.image(tile);
      if (cv::countNonZero(cells != kUnknownPixel) > 0) windows.push_back(w);
    }
  }
  return windows;
}

}  // namespace

const char* ToString(PatchCover cover) {
  return cover == PatchCover::kObserved ? "observed" : "trajectory";
}

PatchCover ParsePatchCover(const std::string& text, const std::string& where) {
  if (text == "trajectory") return PatchCover::kTrajectory;
  if (text == "observed") return PatchCover::kObserved;
  ThrowInputError(where, "expected 'trajectory' or 'observed', got '" + text + "'");
}

bool MapReconstructionOptions::IsValid(std::string* error) const {
  if (!(overlap >= 0 && overlap < 1)) {
    if (error != nullptr) *error = "key 'overlap': expected a fraction in [0, 1)";
    return false;
  }
  if (batch < 1) {
    if (error != nullptr) *error = "key 'batch': expected at least 1";
    return false;
  }
  return true;
}

std::string MapReconstruction::ToString() const {
  std::ostringstream s;
  s << "MapReconstruction{" << windows.size() << " patches inferred, " << visits.size()
    << " trajectory patches, " << map.ToString() << "}";
  return s.str();
}

MapReconstruction ReconstructMap(const RosMap& radar, const cv::Mat& radar_hits,
                                 const std::vector<Eigen::Vector2d>& positions,
                                 const ReconstructionModel& model,
                                 const MapReconstructionOptions& options) {
  std::string error;
  RequireInput(options.IsValid(&error), "reconstruction options", error);
  RequireInput(!positions.empty(), "ReconstructMap", "expected a trajectory of at least one pose");
  RequireInput(radar_hits.type() == CV_8UC1 && radar_hits.size() == radar.image.size(),
               "ReconstructMap", "expected the radar's hits as CV_8UC1 of the radar map's size");
  MapReconstruction result;
  const int size = model.patch_size();
  result.visits = mapping::TrajectoryPatches(radar, positions, size);
  if (options.cover == PatchCover::kObserved) {
    const int step = std::max(1, static_cast<int>(std::lround(size * (1.0 - options.overlap))));
    result.windows = ObservedWindows(radar, result.visits.front().window, step);
  } else {
    std::set<std::pair<int, int>> seen;
    for (const mapping::TrajectoryPatch& visit : result.visits) {
      if (seen.insert({visit.window.col, visit.window.row}).second) {
        result.windows.push_back(visit.window);
      }
    }
  }
  const cv::Mat trajectory = mapping::TrajectoryRaster(radar, positions);
  std::vector<cv::Mat> radar_patches, trajectory_patches, hit_patches;
  for (const mapping::PatchWindow& w : result.windows) {
    radar_patches.push_back(mapping::CutPatch(radar.image, w, kUnknownPixel));
    trajectory_patches.push_back(mapping::CutPatch(trajectory, w, 0));
    if (model.uses_radar_hits()) hit_patches.push_back(mapping::CutPatch(radar_hits, w, 0));
  }
  const std::vector<cv::Mat> predicted =
      model.Reconstruct(radar_patches, trajectory_patches, hit_patches, options.batch);
  result.map = radar;
  result.map.thresholds = MapThresholds{};
  result.map.mode = "trinary";
  result.map.image = mapping::StitchPatches(radar.image.size(), result.windows, predicted);
  return result;
}

RunReconstruction ReconstructRecording(const RecordingReader& run,
                                       const mapping::RecordingMapOptions& map_options,
                                       const ReconstructionModel& model,
                                       const MapReconstructionOptions& options,
                                       Progress* progress) {
  mapping::RecordingMapOptions radar_options = map_options;
  radar_options.sensor = mapping::MapSensor::kRadar;
  const mapping::RecordingMap mapped = mapping::MapRecording(run, radar_options, progress);
  mapping::CellBox box = mapped.grid.ObservedBox();
  const int pad = model.patch_size();
  box = {box.min_x - pad, box.min_y - pad, box.max_x + pad, box.max_y + pad};
  RunReconstruction result;
  result.radar = mapped.grid.ToRosMap(box);
  result.reconstruction =
      ReconstructMap(result.radar, mapped.grid.HitImage(box), mapped.trajectory, model, options);
  return result;
}

}  // namespace millimap::models
