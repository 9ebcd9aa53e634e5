#pragma once
// The part of a true map that a range sensor can see.
//
// 1. The faces of the solids, not their inside. A floor-plan raster marks every cell a wall
//    covers (a 0.3 m outer wall is three or four 0.1 m cells), but a lidar or a radar only ever
//    returns from the surface facing it, so a thick wall seen from one side can never score
//    above about a third of its cells. Comparing a sensor map against the visible surface
//    instead keeps what the sensor could have measured: an occupied truth cell stays occupied
//    when one of its 8 neighbours is free, and becomes unknown (excluded, like every cell
//    unknown in the truth; mapping/metrics.h) otherwise.
// 2. The observed region of a run: the faces that the run's sensor could have seen from where
//    it went. Rays are cast on the truth raster (Amanatides-Woo traversal,
//    mapping/ray_traversal.h) from every sensor pose of the route, over the sensor's field of
//    view and out to its range; a ray stops at the first occupied cell (that surface is seen)
//    or at the first cell unknown in the truth (outside the building). Glass panes stop the
//    radar (at 77 GHz a pane reflects strongly) and not the lidar (905 nm passes glass), so for
//    a see-through sensor a glass cell neither stops the ray nor counts as a surface to see.

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "mapping/sensor_track.h"
#include "sim/core/ros_map.h"

namespace millimap::mapping {

// `truth_states`: CV_8UC1 of CellState values. Returns a copy in which the occupied cells with no
// free 8-neighbour (the inside of solids; cells off the raster count as not free) are unknown.
cv::Mat VisibleSurfaceStates(const cv::Mat& truth_states);

// The same on a map: the image is re-read with the map's thresholds and written as map_saver
// pixels (0 / 254 / 205), with the map's grid.
RosMap VisibleSurfaceTruth(const RosMap& truth);

// How a sensor sees, for the observed region.
struct SensorView {
  double max_range_m = 30.0;           // m; surfaces farther than this are not seen
  double half_fov_rad =
      3.14159265358979323846;          // azimuth half-angle about the heading; pi: all round
  bool sees_through_glass = false;     // true for the lidar, false for the radar
  // Angle between neighbouring rays, in cells of arc at max_range (0.5: two rays per cell at
  // the farthest range, so no cell within range falls between two rays).
  double rays_per_cell_at_range = 2.0;

  bool IsValid(std::string* error) const;  // error names the field
  std::string ToString() const;
};

// The radar's azimuth field of view, half-angle: the AWR1443BOOST's patch antennas cover about
// +-60 degrees at their 3 dB points (TI AWR1443BOOST user's guide, antenna radiation pattern).
constexpr double kRadarHalfFovRad = 60.0 * 3.14159265358979323846 / 180.0;

// The view of a run's sensor as its map is built (mapping/recording_mapper.h): the lidar all
// round out to the mapping's lidar_max_range (longer rays only clear free space) and through
// glass; the radar out to its sensing radius (milliMap drops points beyond 6 m) over
// kRadarHalfFovRad, stopped by glass.
SensorView ViewOf(MapSensor sensor, const RecordingMapOptions& options = {});

struct ObservedRegion {
  // CellState raster on the truth's grid: occupied = a surface cell some ray hit first, free = a
  // cell some ray crossed, unknown = every other cell.
  cv::Mat states;
  int64_t seen_surface = 0;  // occupied cells of `states`
  // The truth's faces that this kind of sensor can see at all: the occupied cells with a side
  // neighbour a ray can arrive from (free, or glass for a see-through sensor; glass panes
  // themselves excluded for it). Coverage's denominator.
  int64_t all_surface = 0;
  size_t poses_cast = 0;  // sensor poses rays were cast from (repeated poses are cast once)
  // seen / (seen + the faces not seen); 0 when the truth has no surface.
  double Coverage() const;
};

// The observed region of `poses` (sensor poses in the truth map's world frame) on `truth` (a map
// whose origin yaw is 0). `glass`: empty, or a CV_8UC1 mask of the truth's size, non-zero at
// glass cells. Poses outside the truth raster cast nothing. The result does not depend on
// `threads`. Throws InputError when the view or the inputs are invalid.
ObservedRegion ComputeObservedRegion(const RosMap& truth, const cv::Mat& glass,
                                     const std::vector<Pose2>& poses,
                                     const SensorView& view, int threads = 1);

// The region a map is scored over without a run: the whole truth (its free and occupied
// cells), or with `faces_only` its free cells and faces (VisibleSurfaceStates); glass panes
// leave the surface for a sensor that sees through them. Its coverage is 1.
ObservedRegion WholeTruthRegion(const RosMap& truth, const cv::Mat& glass, bool faces_only,
                                bool sees_through_glass);

}  // namespace millimap::mapping
