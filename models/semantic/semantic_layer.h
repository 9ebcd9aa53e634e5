#pragma once
// The semantic layer of a map (milliMap, Lu et al. 2020, section 5): each surveyed stop's
// surface classified from its SOIs and placed where it lies, drawn on the map's picture with a
// legend, and listed in a CSV beside it.
//
// A stop's class: the mean of its profiles' class probabilities; its confidence that mean's
// largest value; "unknown" (out of set) when the confidence is under the model's threshold.
// Its place: at the middle of the stop, the radar's position plus the surface's range along the
// boresight, projected on the floor; the range is the mean over the stop's profiles of the
// SOI's peak bin times the bin size (the face's echo peaks where its reflection starts).
// Torch-free header.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "models/features/classification_report.h"
#include "models/features/soi_dataset.h"
#include "models/semantic/surface_model.h"
#include "sim/core/ros_map.h"
#include "sim/recording/recording.h"
#include "sim/recording/sensor_extrinsic.h"

namespace millimap::models {

struct SemanticSurface {
  int stop = 0;                   // group in the dataset
  double t_begin = 0, t_end = 0;  // s, first and last profile
  int profiles = 0;
  int label = kUnknownLabel;                    // KnownSurfaceClasses() index, or kUnknownLabel
  double confidence = 0;                        // mean top probability
  SemanticClass truth = SemanticClass::kOther;  // the profiles' recorded label
  double range_m = 0;                           // mean peak range from the radar
  Eigen::Vector2d position{0, 0};               // world x, y, m (after PlaceSurfaces)
  bool placed = false;                          // false when the poses do not cover the stop

  std::string ClassName() const;  // "wall" ... or "unknown"
};

// One surface per stop of `data` (a single run), classified by `model`.
std::vector<SemanticSurface> ClassifyStops(const SurfaceModel& model, const SoiDataset& data);

// Places each surface from the body poses and the radar's extrinsic (sensor in body).
void PlaceSurfaces(const std::vector<PoseStamped>& poses, const SensorExtrinsic& extrinsic,
                   std::vector<SemanticSurface>* surfaces);

// The map's picture (BGR, one pixel per cell times `scale`) with every placed surface as a
// disc in its class's colour (sim/core/class_colour.h; unknown magenta), a legend and a scale
// bar (sim/core/legend_strip.h).
cv::Mat DrawSemanticLayer(const RosMap& map, const std::vector<SemanticSurface>& surfaces,
                          int scale = 4);

// "stop,t_begin_s,t_end_s,profiles,x_m,y_m,class,confidence,recorded_label" and a row per
// surface.
std::string SemanticSurfacesCsv(const std::vector<SemanticSurface>& surfaces);

}  // namespace millimap::models
