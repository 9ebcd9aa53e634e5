#pragma once
// One run's layers for the dataset, on one grid: the radar map, the sensor's trajectory and the
// radar's hit counts (input A), the lidar map (target B) and the true map (the third aligned
// image), plus what the manifest says about the run and how well its layers line up
// (run_agreement.h).

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mapping/dataset/run_agreement.h"
#include "mapping/recording_mapper.h"
#include "sim/core/ros_map.h"

namespace millimap::mapping {

// Which part of a layer, the true map or the lidar map, the dataset keeps.
// - kWhole: all of it. The plan's raster on the run's grid holds every cell its walls cover (a
//   0.3 m wall is three cells) and every room, seen or not; the lidar map every wall its 30 m
//   rays reached.
// - kRadarView: what the run's radar could have seen of it from where it went
//   (mapping/visible_truth.h: ComputeObservedRegion with the radar's view, 6 m and +-60 degrees):
//   the wall cells its rays reached first, the cells they crossed free, the rest unknown. Of the
//   plan (cast from the true poses) this is the region `evaluate --sensor radar` scores a map
//   over; of the lidar map (cast from the poses it was built with), the lidar's walls that the
//   radar was placed to see.
// - kRadarFootprint: the layer as it is within the radar's field of view (6 m, +-60 degrees) of
//   some pose, walls hidden behind walls included; unknown beyond.
enum class LayerRegion { kWhole, kRadarView, kRadarFootprint };

// "whole" / "radar" / "radar-fov"; ParseLayerRegion throws InputError naming `where` for any other
// text.
std::string ToString(LayerRegion region);
LayerRegion ParseLayerRegion(const std::string& text, const std::string& where);

struct DatasetRun {
  std::string name;   // unique among the runs, used in file names ([A-Za-z0-9_.-] only)
  std::string scene;  // the recording header's scene
  int floor = 0;      // floor number within the building
  double smoke_extinction_per_m = 0;  // the recording header's smoke extinction, 1/m
  uint64_t seed = 0;  // the recording header's seed (of the simulation run)
  RosMap radar;       // map_saver pixels (0 occupied, 254 free, 205 unknown)
  RosMap lidar;       // the same grid
  cv::Mat trajectory; // CV_8UC1 over the grid: 255 where the radar passed, 0 elsewhere
  cv::Mat radar_hits;  // CV_8UC1 over the grid: the radar scans that hit each cell (HitPixel)
  std::vector<Eigen::Vector2d> positions;  // the radar's world x, y per frame (m), in order
  cv::Mat truth;      // CV_8UC1 map_saver pixels over the grid, or empty (no truth)
  LayerRegion truth_region = LayerRegion::kWhole;  // what `truth` holds of the plan
  LayerRegion lidar_region = LayerRegion::kWhole;  // what `lidar` holds of the lidar map
  OdometryDrift odometry_drift;               // the run's odometry against its true poses
  std::optional<MapMetrics> lidar_agreement;  // lidar map against the truth, when there is one
  std::string ToString() const;
};

// The radar and lidar maps of one run on the grid spanning both (cells anchored at the world
// origin, so both maps' cells coincide), the trajectory channel from the radar's sensor
// positions and the radar grid's hit counts. Throws InputError when the resolutions differ.
// Header fields are left for the caller.
DatasetRun MakeDatasetRun(const std::string& name, const RecordingMap& radar,
                          const RecordingMap& lidar);

// `truth` resampled onto the run's grid (mapping/map_alignment.h), as map_saver pixels; throws
// InputError naming `truth_name` when they do not overlap.
void SetTruth(const RosMap& truth, const std::string& truth_name, DatasetRun* run);

// A file-name-safe run name from a run directory: its last path component with every character
// outside [A-Za-z0-9_.-] replaced by '_'.
std::string RunNameFromPath(const std::string& dir);

// The world pose (x, y m; yaw rad) of the centre of a window (col, row, size px; yaw) on `grid`.
Eigen::Vector3d WindowCentrePose(const RosMap& grid, int col, int row, int size, double yaw);

}  // namespace millimap::mapping
