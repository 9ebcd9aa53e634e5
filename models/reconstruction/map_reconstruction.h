#pragma once
// A whole map reconstructed from a radar map and the sensor's path (milliMap, Lu et al.
// MobiSys 2020, section 4): patches are cut over the map (PatchCover), each inferred from the
// radar patch and the trajectory channel (and the radar's hits, for a model that reads them),
// and the predictions stitched back by a vote per cell (mapping/patch_stitching.h). Cells no
// patch covers stay unknown. Torch-free.

#include <Eigen/Core>

#include <string>
#include <vector>

#include "mapping/patches.h"
#include "mapping/recording_mapper.h"
#include "mapping/trajectory_patches.h"
#include "models/reconstruction/reconstruction_model.h"
#include "sim/core/ros_map.h"
#include "sim/recording/recording_reader.h"

namespace millimap {
class Progress;
}

namespace millimap::models {

// Which patches are inferred: those the trajectory visits (the paper; mapping/
// trajectory_patches.h: a new non-overlapping patch whenever the sensor leaves the current
// one), or every patch of a lattice anchored on them that holds an observed radar cell (also
// the ground the radar saw from afar), neighbours overlapping by MapReconstructionOptions::
// overlap.
enum class PatchCover { kTrajectory, kObserved };
const char* ToString(PatchCover cover);  // "trajectory", "observed"
PatchCover ParsePatchCover(const std::string& text, const std::string& where);

struct MapReconstructionOptions {
  // Observed by default: the trajectory's tiles alone leave unknown the cells the radar saw
  // beyond them (a 40 s office run: occupied IoU 0.12 along the path, 0.21 observed, at no
  // overlap, against the radar grid's 0.31).
  PatchCover cover = PatchCover::kObserved;
  // Observed cover: the fraction of a side that neighbouring patches share; every cell is then
  // voted on by the patches covering it (mapping/patch_stitching.h). 0.5 is the overlap of
  // the training tiles (mapping/patches.h; milliMap: 50 %).
  double overlap = mapping::PatchOptions{}.overlap;
  int batch = 16;  // patches per forward pass
  bool IsValid(std::string* error) const;
};

struct MapReconstruction {
  RosMap map;                                   // on the radar map's grid, map_saver pixels
  std::vector<mapping::PatchWindow> windows;    // the patches inferred, each once
  std::vector<mapping::TrajectoryPatch> visits; // the trajectory's patches, revisits included
  std::string ToString() const;
};

// Reconstructs `radar` (map_saver pixels) seen along `positions` (world x, y, m); `radar_hits`
// (CV_8UC1 of its size, OccupancyGrid::HitImage) is read by a model that uses them.
MapReconstruction ReconstructMap(const RosMap& radar, const cv::Mat& radar_hits,
                                 const std::vector<Eigen::Vector2d>& positions,
                                 const ReconstructionModel& model,
                                 const MapReconstructionOptions& options);

struct RunReconstruction {
  RosMap radar;  // the run's radar grid, padded by a patch on every side
  MapReconstruction reconstruction;
};

// The radar grid of `run` (mapping/recording_mapper.h, `map_options` with sensor radar), padded
// so that every patch lies on it, then ReconstructMap along the radar's trajectory. InputError
// when the run has no radar stream or no frame within its poses.
RunReconstruction ReconstructRecording(const RecordingReader& run,
                                       const mapping::RecordingMapOptions& map_options,
                                       const ReconstructionModel& model,
                                       const MapReconstructionOptions& options,
                                       Progress* progress = nullptr);

}  // namespace millimap::models
