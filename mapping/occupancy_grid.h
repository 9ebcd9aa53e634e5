#pragma once
// A 2-D log-odds occupancy grid (Moravec & Elfes 1985; Thrun, Burgard & Fox, Probabilistic
// Robotics, ch. 9) with OctoMap's inverse sensor model (mapping/occupancy_model.h).
//
// Cells are anchored at the world origin: cell (i, j) covers [i r, (i+1) r) x [j r, (j+1) r)
// for resolution r, so grids of one resolution share cell boundaries. The storage grows as
// scans reach new ground (one dense array, re-allocated with an offset and a margin).
//
// One scan updates each cell at most once (as OctoMap's insertPointCloud does): the cells that hold
// a hit get one hit update; the other cells that rays pass through get one miss update, so a free
// update never overrides an occupied one within the same scan (OctoMap, Hornung et al. 2013). A ray
// flagged as max-range (or cut at max_range) only clears: its cells, end cell included, get a miss
// update and no cell gets a hit.
//
// Each cell also counts the scans that hit it, which the log-odds forget: a wall cell hit in some
// scans and crossed by the rays of later ones (a radar's multipath points behind the wall) ends
// free, but its hits stay counted (HitImage, an input of the reconstruction network). It counts
// the scans that passed through it too (miss updates), from which the inverse sensor model can
// be learnt against a reference map (mapping/inverse_model_fit.h).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "mapping/occupancy_model.h"
#include "mapping/ray_traversal.h"
#include "sim/core/ros_map.h"

namespace millimap::mapping {

struct OccupancyGridOptions {
  double resolution = 0.1;  // m per cell (milliMap: 1 dm per pixel, Lu et al. MobiSys 2020)
  OccupancyModel model;     // hit/miss probabilities, clamping, occupancy threshold
  // Height slice in the world frame, m: points with z outside [z_min, z_max] are dropped.
  double z_min = -std::numeric_limits<double>::infinity();
  double z_max = std::numeric_limits<double>::infinity();
  // m; points farther than this from the sensor are dropped entirely (radar: 6 m, milliMap).
  double sensing_radius = std::numeric_limits<double>::infinity();
  // m; longer rays are cut here and only clear free space (OctoMap's maxrange).
  double max_range = std::numeric_limits<double>::infinity();

  bool IsValid(std::string* error) const;  // error names the key
  std::string ToString() const;
};

// An inclusive rectangle of cells; empty when min > max.
struct CellBox {
  int min_x = 0;
  int min_y = 0;
  int max_x = -1;
  int max_y = -1;
  bool Empty() const { return min_x > max_x || min_y > max_y; }
  int Width() const { return Empty() ? 0 : max_x - min_x + 1; }
  int Height() const { return Empty() ? 0 : max_y - min_y + 1; }
  bool Contains(int x, int y) const { return x >= min_x && x <= max_x && y >= min_y && y <= max_y; }
  void Extend(int x, int y);
  void Extend(const CellBox& other);
  std::string ToString() const;
};

// A hit count as an 8-bit pixel, 0 for none and saturating towards 255 with each doubling:
// round(255 (1 - 2^(-hits / 4))), so 1, 4 and 16 hits give 41, 128 and 239.
uint8_t HitPixel(uint32_t hits);

// One sensor scan, as the recordings hold it.
struct Scan {
  Eigen::Isometry3d sensor_pose = Eigen::Isometry3d::Identity();  // sensor frame -> world frame
  std::vector<Eigen::Vector3f> points;  // sensor frame, m
  std::vector<uint8_t> max_range;       // empty, or per point: non-zero = the ray hit nothing
};

// The pose of a sensor at (x, y, z) m with heading `yaw` rad about +z (REP-103).
Eigen::Isometry3d PlanarPose(double x, double y, double yaw, double z = 0);

class OccupancyGrid {
 public:
  // Throws InputError naming the key when `options` is invalid.
  explicit OccupancyGrid(const OccupancyGridOptions& options = {});

  // One scan: `points` in the sensor frame (m), `sensor_pose` maps the sensor frame to the world
  // frame. `max_range`, empty or one flag per point: non-zero means the ray saw nothing up to
  // that point. Applies the sensing radius, the height slice and max_range, then projects the
  // rays onto the x-y plane.
  void InsertScan(const Eigen::Isometry3d& sensor_pose, const std::vector<Eigen::Vector3f>& points,
                  const std::vector<uint8_t>& max_range = {});
  void InsertScan(const Scan& scan) { InsertScan(scan.sensor_pose, scan.points, scan.max_range); }

  // One scan of 2-D rays in the world frame (m), already filtered: no radius, slice or range cut.
  void InsertRays(const Eigen::Vector2d& origin, const std::vector<Eigen::Vector2d>& endpoints,
                  const std::vector<uint8_t>& max_range = {});

  GridCell CellAt(const Eigen::Vector2d& world) const;  // the cell containing a world point
  bool IsObserved(const GridCell& cell) const;          // updated by at least one scan
  float LogOddsAt(const GridCell& cell) const;          // 0 where never observed
  uint32_t HitsAt(const GridCell& cell) const;          // scans that hit the cell; 0 off the grid
  uint32_t PassesAt(const GridCell& cell) const;        // scans that passed through it (misses)
  CellState StateAt(const GridCell& cell) const;        // by the model's occupied_thresh

  CellBox ObservedBox() const { return observed_; }  // every observed cell lies inside
  double resolution() const { return options_.resolution; }
  const OccupancyGridOptions& options() const { return options_; }
  int64_t scans_inserted() const { return scans_; }
  int64_t rays_inserted() const { return rays_; }

  // Three-state map over `box` (default: the observed box): never observed -> unknown,
  // P(occupied) > occupied_thresh -> occupied, else free; pixel values as map_saver writes them.
  RosMap ToRosMap() const;
  RosMap ToRosMap(const CellBox& box) const;
  // The hit counts over `box` (the ToRosMap raster's cells) as HitPixel values, CV_8UC1.
  cv::Mat HitImage(const CellBox& box) const;
  // The ToRosMap image as a PNG, written atomically.
  void SavePng(const std::string& path) const;

  std::string ToString() const;

 private:
  struct Cell {
    float log_odds = 0;
    uint32_t mark = 0;  // 0: never observed; 2s: hit in scan s; 2s+1: freed in scan s
    uint32_t hits = 0;  // scans that hit the cell
    uint32_t passes = 0;  // scans whose rays passed through it without a hit (miss updates)
  };
  void EnsureCovers(const CellBox& box);
  int64_t IndexOf(int x, int y) const {
    return static_cast<int64_t>(y - offset_y_) * width_ + (x - offset_x_);
  }

  OccupancyGridOptions options_;
  float hit_ = 0, miss_ = 0, clamp_min_ = 0, clamp_max_ = 0, occupied_log_odds_ = 0;
  std::vector<Cell> cells_;  // row-major, row y - offset_y_
  int offset_x_ = 0, offset_y_ = 0, width_ = 0, height_ = 0;
  CellBox observed_;
  uint32_t scan_id_ = 0;
  int64_t scans_ = 0, rays_ = 0;
  std::vector<int64_t> hits_;                 // scratch: this scan's hit cells
  std::vector<Eigen::Vector2d> cell_points_;  // scratch: endpoints in cell units
  std::vector<Eigen::Vector2d> rays_2d_;      // scratch: InsertScan's projected rays
  std::vector<uint8_t> flags_2d_;
};

}  // namespace millimap::mapping
