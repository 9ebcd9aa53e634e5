#include "tools/pipeline/smoke_stress.h"

#include <chrono>
#include <sstream>
#include <utility>

#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/core/json.h"
#include "sim/core/log.h"
#include "sim/core/number_text.h"
#include "sim/core/ros_map_io.h"
#include "sim/scene/io/scene_loader.h"
#include "tools/config/construction_config.h"
#include "tools/figures/line_plot.h"
#include "tools/pipeline/provenance.h"

namespace millimap::pipeline {
namespace {

bool IsGated(GatedMaps gated, const std::string& sensor) {
  return gated == GatedMaps::kBoth || (gated == GatedMaps::kLidar) == (sensor == "lidar");
}

std::string VisibilityListText(const std::vector<double>& visibilities_m) {
  std::string text;
  for (const double v : visibilities_m) text += (text.empty() ? "" : ",") + VisibilityText(v);
  return text;
}

}  // namespace

std::string StressCsv(const std::vector<StressRow>& rows) {
  std::ostringstream csv;
  csv << "visibility_m,sensor,coverage,precision_0.1,recall_0.1,fscore_0.1,fscore_0.2,"
         "iou_occupied,miou,chamfer_m,mod_hausdorff_m\n";
  for (const StressRow& r : rows) {
    const mapping::MapEvaluation& e = r.evaluation;
    const mapping::SurfaceFScore& f = e.surfaces.fscores.front();
    csv << VisibilityText(r.visibility_m) << "," << r.sensor << "," << FormatNumber(e.coverage)
        << "," << FormatNumber(f.precision) << "," << FormatNumber(f.recall) << ","
        << FormatNumber(f.fscore) << "," << FormatNumber(e.FScoreAt(0.2)) << ","
        << FormatNumber(e.region.iou_occupied) << "," << FormatNumber(e.region.miou) << ","
        << FormatNumber(e.surfaces.chamfer_m) << "," << FormatNumber(e.surfaces.mod_hausdorff_m)
        << "\n";
  }
  return csv.str();
}

cv::Mat StressPlot(const std::vector<double>& visibilities_m, const std::vector<StressRow>& rows) {
  const auto panel = [&](const std::string& title, const std::string& y_label, auto value) {
    figures::LinePlot plot;
    plot.title = title;
    plot.x_label = "visibility (m)";
    plot.y_label = y_label;
    for (size_t i = 0; i < visibilities_m.size(); ++i) {
      plot.x_ticks.emplace_back(static_cast<double>(i), VisibilityText(visibilities_m[i]));
    }
    plot.x_lo = -0.3;
    plot.x_hi = static_cast<double>(visibilities_m.size()) - 0.7;
    for (const std::string sensor : {"lidar", "radar", "reconstruction"}) {
      figures::PlotSeries s;
      s.label = sensor;
      for (size_t i = 0; i < visibilities_m.size(); ++i) {
        for (const StressRow& r : rows) {
          if (r.sensor == sensor && r.visibility_m == visibilities_m[i]) {
            s.x.push_back(static_cast<double>(i));
            s.y.push_back(value(r.evaluation));
          }
        }
      }
      if (!s.x.empty()) plot.series.push_back(s);
    }
    return plot;
  };
  figures::LinePlot fscore = panel("F-score at 0.1 m", "F",
                                   [](const mapping::MapEvaluation& e) { return e.FScoreAt(0.1); });
  fscore.y_lo = 0, fscore.y_hi = 1;
  figures::LinePlot iou =
      panel("occupied IoU (observed region)", "IoU",
            [](const mapping::MapEvaluation& e) { return e.region.iou_occupied; });
  iou.y_lo = 0, iou.y_hi = 1;
  figures::LinePlot chamfer = panel("Chamfer distance", "m", [](const mapping::MapEvaluation& e) {
    return e.surfaces.chamfer_m;
  });
  chamfer.y_from_zero = true;
  cv::Mat image;
  cv::hconcat(std::vector<cv::Mat>{figures::DrawLinePlot(fscore, 520, 380),
                                   figures::DrawLinePlot(iou, 520, 380),
                                   figures::DrawLinePlot(chamfer, 520, 380)},
              image);
  return image;
}

StressResult RunStressTest(const StressOptions& o) {
  if (o.visibilities_m.empty()) throw InputError("stress: no visibility to run at");
  if (o.out.empty()) throw InputError("stress: no output folder");
  if (!o.model.empty() && !o.reconstruct) {
    throw InputError("stress: a model (" + o.model + ") needs a reconstructor to run it");
  }
  const auto start = std::chrono::steady_clock::now();
  const ConstructionLibrary library = config::LoadSceneConstructionLibrary(o.scenario.scene_path);
  const TriangleMesh mesh = LoadSceneMesh(o.scenario.scene_path, library);
  const auto scene = EmbreeScene::Create(mesh);
  const config::ScoringTruth truth = ScenarioTruth(o.scenario.scene_path);
  CreateDirectories(o.out);

  StressResult result;
  Json runs = Json::array();
  const std::string radar_label = o.model.empty() ? "radar" : "reconstruction";
  for (const double v : o.visibilities_m) {
    Scenario scenario = o.scenario;
    scenario.visibility_m = v;
    const std::string dir = o.out + "/v_" + VisibilityText(v);
    const SimulationSummary summary =
        SimulateScenario(scenario, mesh, *scene, library, dir + "/run");
    const RecordingReader run = RecordingReader::Open(dir + "/run");
    SensorScore lidar =
        MapAndScore(run, mapping::MapSensor::kLidar, o.poses, truth, scenario.threads);
    SensorScore radar =
        MapAndScore(run, mapping::MapSensor::kRadar, o.poses, truth, scenario.threads);
    SaveRosMap(dir + "/lidar.yaml", lidar.map, "png");
    SaveRosMap(dir + "/radar.yaml", radar.map, "png");
    if (!o.model.empty()) {
      // With a model the radar rows score the reconstruction instead of the raw grid.
      const RosMap reconstructed =
          o.reconstruct(o.model, dir + "/run", o.poses, dir + "/reconstruction.yaml");
      radar.evaluation = mapping::EvaluateMap(reconstructed, truth.occupancy, radar.region);
    }
    for (const auto& [sensor, evaluation] :
         {std::pair<std::string, const mapping::MapEvaluation*>{"lidar", &lidar.evaluation},
          {radar_label, &radar.evaluation}}) {
      StressRow row;
      row.visibility_m = v;
      row.sensor = sensor;
      row.evaluation = *evaluation;
      row.gated = IsGated(o.gated, row.sensor);
      row.failures = row.gated ? o.gates.Failures(row.evaluation, 0.1) : "";
      if (!row.failures.empty()) {
        result.failures += " [" + row.sensor + " at " + VisibilityText(v) + " m]" + row.failures;
      }
      Json entry = {{"visibility_m", VisibilityText(v)},
                    {"sensor", row.sensor},
                    {"gated", row.gated},
                    {"pass", row.failures.empty()}};
      entry.update(mapping::EvaluationJson(row.evaluation));
      runs.push_back(entry);
      result.rows.push_back(std::move(row));
    }
    MM_LOG_INFO("visibility {} m: {}; lidar F@0.1 {:.3f}, {} F@0.1 {:.3f}", VisibilityText(v),
                summary.ToString(), lidar.evaluation.FScoreAt(0.1), radar_label,
                radar.evaluation.FScoreAt(0.1));
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Provenance provenance;
  provenance.settings = ScenarioSettings(o.scenario) +
                        "visibility=" + VisibilityListText(o.visibilities_m) +
                        " poses=" + mapping::ToString(o.poses) + " model=" + o.model;
  provenance.seeds = {o.scenario.seed};
  const Json json = {{"scene", o.scenario.scene_path},   {"duration_s", o.scenario.duration_s},
                     {"mode", o.scenario.mode},          {"poses", mapping::ToString(o.poses)},
                     {"radar_map", radar_label},         {"wall_s", result.wall_s},
                     {"pass", result.Passed()},          {"results", runs},
                     {"provenance", provenance.ToJson()}};
  WriteFileAtomic(o.out + "/stress.csv", StressCsv(result.rows));
  WriteFileAtomic(o.out + "/stress.json", json.dump(2) + "\n");
  WriteImage(o.out + "/stress.png", StressPlot(o.visibilities_m, result.rows));
  return result;
}

}  // namespace millimap::pipeline
