#include "models/semantic/semantic_layer.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <vector>

#include "mapping/recording_mapper.h"
#include "models/semantic/stop_probabilities.h"
#include "sim/core/class_colour.h"
#include "sim/core/legend_strip.h"
#include "sim/core/number_text.h"

namespace millimap::models {
namespace {

const cv::Vec3b kUnknownColour{200, 40, 200};  // magenta

cv::Scalar Colour(int label) {
  const cv::Vec3b c =
      label < 0 ? kUnknownColour : ClassColour(KnownSurfaceClasses()[static_cast<size_t>(label)]);
  return cv::Scalar(c[0], c[1], c[2]);
}

}  // namespace

std::string SemanticSurface::ClassName() const {
  return label < 0 ? "unknown" : ToString(KnownSurfaceClasses()[static_cast<size_t>(label)]);
}

std::vector<SemanticSurface> ClassifyStops(const SurfaceModel& model, const SoiDataset& data) {
  const size_t k = KnownSurfaceClasses().size();
  std::vector<SemanticSurface> out;
  for (const StopProbabilities& stop :
       CombineStops(data, model.Probabilities(SoiFeatures(data)), k)) {
    SemanticSurface s;
    s.stop = stop.stop;
    s.profiles = static_cast<int>(stop.rows.size());
    s.t_begin = data.samples[stop.rows.front()].time;
    s.t_end = data.samples[stop.rows.back()].time;
    s.truth = data.samples[stop.rows.front()].label;
    for (size_t r : stop.rows)
      s.range_m += data.samples[r].peak_bin * data.bin_m / stop.rows.size();
    s.confidence = stop.confidence;
    s.label =
        s.confidence < model.info().unknown_threshold ? kUnknownLabel : static_cast<int>(stop.best);
    out.push_back(s);
  }
  return out;
}

void PlaceSurfaces(const std::vector<PoseStamped>& poses, const SensorExtrinsic& extrinsic,
                   std::vector<SemanticSurface>* surfaces) {
  const Eigen::Isometry3d body_T_sensor = extrinsic.Isometry();
  for (SemanticSurface& s : *surfaces) {
    Eigen::Isometry3d world_T_body;
    s.placed = mapping::InterpolatePose(poses, 0.5 * (s.t_begin + s.t_end), 0.05, &world_T_body);
    if (!s.placed) continue;
    const Eigen::Isometry3d world_T_sensor = world_T_body * body_T_sensor;
    Eigen::Vector2d boresight = world_T_sensor.linear().col(0).head<2>();
    if (boresight.norm() < 1e-9) {
      s.placed = false;  // looking straight up or down: no place on the floor
      continue;
    }
    boresight.normalize();
    s.position = world_T_sensor.translation().head<2>() + s.range_m * boresight;
  }
}

cv::Mat DrawSemanticLayer(const RosMap& map, const std::vector<SemanticSurface>& surfaces,
                          int scale) {
  scale = std::max(1, scale);
  cv::Mat grey;
  cv::cvtColor(map.image, grey, cv::COLOR_GRAY2BGR);
  cv::Mat body;
  cv::resize(grey, body, cv::Size(), scale, scale, cv::INTER_NEAREST);
  const int radius = std::max(2, static_cast<int>(std::lround(0.12 / map.resolution * scale)));
  for (const SemanticSurface& s : surfaces) {
    if (!s.placed) continue;
    const Eigen::Vector2i px = map.WorldToPixel(s.position);
    const cv::Point centre(px.x() * scale + scale / 2, px.y() * scale + scale / 2);
    cv::circle(body, centre, radius, Colour(s.label), cv::FILLED, cv::LINE_AA);
    cv::circle(body, centre, radius, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  // The four classes and "unknown", then the scale bar.
  std::vector<LegendEntry> legend;
  const int entries = static_cast<int>(KnownSurfaceClasses().size()) + 1;
  for (int e = 0; e < entries; ++e) {
    SemanticSurface named;
    named.label = e < entries - 1 ? e : kUnknownLabel;
    legend.push_back({Colour(named.label), named.ClassName(), true});
  }
  return WithLegendStrip(body, legend, map.resolution / scale);
}

std::string SemanticSurfacesCsv(const std::vector<SemanticSurface>& surfaces) {
  std::ostringstream s;
  s << "stop,t_begin_s,t_end_s,profiles,x_m,y_m,class,confidence,recorded_label\n";
  for (const SemanticSurface& v : surfaces) {
    s << v.stop << "," << FormatNumber(v.t_begin) << "," << FormatNumber(v.t_end) << ","
      << v.profiles << "," << (v.placed ? FormatNumber(v.position.x()) : "") << ","
      << (v.placed ? FormatNumber(v.position.y()) : "") << "," << v.ClassName() << ","
      << FormatNumber(v.confidence) << "," << ToString(v.truth) << "\n";
  }
  return s.str();
}

}  // namespace millimap::models
