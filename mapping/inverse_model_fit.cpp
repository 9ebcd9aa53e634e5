#include "mapping/inverse_model_fit.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "sim/core/error.h"

namespace millimap::mapping {
namespace {

double Share(int64_t part, int64_t rest) {
  const int64_t total = part + rest;
  return total > 0 ? static_cast<double>(part) / static_cast<double>(total)
                   : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

void InverseModelCounts::Add(const InverseModelCounts& other) {
  occupied_cells += other.occupied_cells;
  free_cells += other.free_cells;
  occupied_hits += other.occupied_hits;
  occupied_passes += other.occupied_passes;
  free_hits += other.free_hits;
  free_passes += other.free_passes;
}

double InverseModelCounts::HitShareOccupied() const {
  return Share(occupied_hits, occupied_passes);
}

double InverseModelCounts::HitShareFree() const { return Share(free_hits, free_passes); }

std::string InverseModelCounts::ToString() const {
  std::ostringstream s;
  s << "InverseModelCounts{occupied: " << occupied_cells << " cells, " << occupied_hits << " hits, "
    << occupied_passes << " passes; free: " << free_cells << " cells, " << free_hits << " hits, "
    << free_passes << " passes}";
  return s.str();
}

InverseModelCounts CountSensorEvents(const OccupancyGrid& grid, const RosMap& reference) {
  RequireInput(std::abs(reference.resolution - grid.resolution()) <= 1e-9 * grid.resolution(),
               "reference map",
               "expected the grid's resolution of " + std::to_string(grid.resolution()) + " m");
  RequireInput(reference.origin.z() == 0, "reference map", "expected an origin of yaw 0");
  InverseModelCounts counts;
  for (int row = 0; row < reference.height(); ++row) {
    for (int col = 0; col < reference.width(); ++col) {
      const CellState state = reference.Cell(col, row);
      if (state == CellState::kUnknown) continue;
      const GridCell cell = grid.CellAt(reference.PixelCenter(col, row));
      if (!grid.IsObserved(cell)) continue;
      const int64_t hits = grid.HitsAt(cell);
      const int64_t passes = grid.PassesAt(cell);
      if (state == CellState::kOccupied) {
        ++counts.occupied_cells;
        counts.occupied_hits += hits;
        counts.occupied_passes += passes;
      } else {
        ++counts.free_cells;
        counts.free_hits += hits;
        counts.free_passes += passes;
      }
    }
  }
  return counts;
}

InverseModelCounts CountRadarEventsAgainstLidar(const RecordingReader& run,
                                                RecordingMapOptions options) {
  options.sensor = MapSensor::kLidar;
  const RosMap lidar = MapRecording(run, options).grid.ToRosMap();
  options.sensor = MapSensor::kRadar;
  return CountSensorEvents(MapRecording(run, options).grid, lidar);
}

OccupancyModel FitInverseModel(const InverseModelCounts& counts, const OccupancyModel& base) {
  const double hit_occupied = counts.HitShareOccupied();
  const double hit_free = counts.HitShareFree();
  RequireInput(!std::isnan(hit_occupied) && !std::isnan(hit_free), "inverse model fit",
               "expected sensor events in both occupied and free reference cells");
  RequireInput(hit_occupied > hit_free, "inverse model fit",
               "expected hits likelier in occupied cells than in free ones");
  OccupancyModel model = base;
  model.prob_hit = hit_occupied / (hit_occupied + hit_free);
  model.prob_miss = (1 - hit_occupied) / ((1 - hit_occupied) + (1 - hit_free));
  std::string error;
  RequireInput(model.IsValid(&error), "inverse model fit",
               "the fitted " + model.ToString() + " is not a valid model: " + error);
  return model;
}

}  // namespace millimap::mapping
