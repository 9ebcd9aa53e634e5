#include "tools/pipeline/polar_scoring.h"

#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "tools/figures/line_plot.h"

namespace millimap::pipeline {

cv::Mat PolarCdfPlot(const mapping::PolarEvaluation& e) {
  figures::LinePlot plot;
  plot.title = "RadarHD's metric, per frame (" + std::to_string(e.frames.size()) + " frames)";
  plot.x_label = "distance to the lidar, m";
  plot.y_label = "share of frames";
  std::vector<double> chamfer, mhd;
  for (const mapping::PolarFrameScore& f : e.frames) {
    chamfer.push_back(f.chamfer_m);
    mhd.push_back(f.modified_hausdorff_m);
  }
  plot.series = {figures::CdfSeries("Chamfer", chamfer),
                 figures::CdfSeries("modified Hausdorff", mhd)};
  for (figures::PlotSeries& series : plot.series) series.markers = false;
  plot.y_lo = 0;
  plot.y_hi = 1;
  return figures::DrawLinePlot(plot);
}

PolarScore ScorePolarImages(const PolarScoringOptions& o) {
  RequireInput(!o.labels.empty(), "--truth", "with --polar: the folder of lidar labels");
  PolarScore score;
  score.evaluation = mapping::EvaluatePolarImages(o.predictions, o.labels, o.min_pixel, o.threads);
  std::vector<std::string> plots = o.plots;
  if (!o.out.empty()) {
    CreateDirectories(o.out);
    plots.push_back(o.out + "/polar_cdf.png");
  }
  if (!plots.empty()) {
    const cv::Mat image = PolarCdfPlot(score.evaluation);
    for (const std::string& path : plots) WriteImage(path, image);
  }
  score.json = {{"predictions", o.predictions}, {"labels", o.labels}, {"min_pixel", o.min_pixel}};
  score.json.update(score.evaluation.ToJson());
  if (!o.out.empty()) WriteFileAtomic(o.out + "/polar_scores.json", JsonLine(score.json) + "\n");
  return score;
}

}  // namespace millimap::pipeline
