// `millimap stress --scene S --visibility inf,20,10,5,2,1,0.5 --duration 60 --out DIR
//   [--seed 1] [--mode robot|handheld] [--poses truth|odom] [--model MODEL_DIR]
//   [--gate radar|lidar|both] [--min-fscore V] [--min-iou V] [--max-chamfer M] [--threads N]`:
// the smoke stress test. The same route (one seed) is simulated at each visibility; the lidar
// and the radar are mapped (the radar reconstructed by `millimap reconstruct` when --model is
// given, raw otherwise) and both are scored against the floor-plan truth over the region each
// sensor observed (mapping/map_evaluation.h). Writes DIR/stress.csv (one line per visibility and
// sensor), DIR/stress.json (with provenance) and DIR/stress.png (F-score at 0.1 m, IoU and
// Chamfer against visibility), the runs and maps under DIR/v_<visibility>/. Exit 1 when a gate
// fails for the gated maps at any visibility, 2 on bad input (e.g. a negative visibility).

#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "mapping/recording_mapper.h"
#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/core/json.h"
#include "sim/core/log.h"
#include "sim/core/number_text.h"
#include "sim/core/ros_map_io.h"
#include "sim/scene/io/scene_loader.h"
#include "tools/cli/number_checks.h"
#include "tools/commands/commands.h"
#include "tools/commands/evaluation_gates.h"
#include "tools/commands/line_plot.h"
#include "tools/commands/provenance.h"
#include "tools/commands/reconstruct_child.h"
#include "tools/commands/scenario_runs.h"
#include "tools/commands/scene_inputs.h"
#include "tools/commands/shared_flags.h"

namespace millimap::tools {
namespace {

struct StressFlags {
  Scenario scenario;
  std::string visibility = "inf,20,10,5,2,1,0.5";
  std::string out, poses = "truth", model, gate = "radar";
  EvaluationGates gates;
};

struct StressRow {
  double visibility_m = 0;
  std::string sensor;  // "lidar", "radar" or "reconstruction"
  mapping::MapEvaluation evaluation;
};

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

// Three panels against visibility (clear air on the left, thickest smoke on the right).
cv::Mat StressPlot(const std::vector<double>& visibilities, const std::vector<StressRow>& rows) {
  const auto panel = [&](const std::string& title, const std::string& y_label, auto value) {
    LinePlot plot;
    plot.title = title;
    plot.x_label = "visibility (m)";
    plot.y_label = y_label;
    for (size_t i = 0; i < visibilities.size(); ++i) {
      plot.x_ticks.emplace_back(static_cast<double>(i), VisibilityText(visibilities[i]));
    }
    plot.x_lo = -0.3;
    plot.x_hi = static_cast<double>(visibilities.size()) - 0.7;
    for (const std::string sensor : {"lidar", "radar", "reconstruction"}) {
      PlotSeries s;
      s.label = sensor;
      for (size_t i = 0; i < visibilities.size(); ++i) {
        for (const StressRow& r : rows) {
          if (r.sensor == sensor && r.visibility_m == visibilities[i]) {
            s.x.push_back(static_cast<double>(i));
            s.y.push_back(value(r.evaluation));
          }
        }
      }
      if (!s.x.empty()) plot.series.push_back(s);
    }
    return plot;
  };
  LinePlot fscore = panel("F-score at 0.1 m", "F", [](const mapping::MapEvaluation& e) {
    return e.FScoreAt(0.1);
  });
  fscore.y_lo = 0, fscore.y_hi = 1;
  LinePlot iou = panel("occupied IoU (observed region)", "IoU",
                       [](const mapping::MapEvaluation& e) { return e.region.iou_occupied; });
  iou.y_lo = 0, iou.y_hi = 1;
  const LinePlot chamfer = panel("Chamfer distance", "m", [](const mapping::MapEvaluation& e) {
    return e.surfaces.chamfer_m;
  });
  cv::Mat image;
  cv::hconcat(std::vector<cv::Mat>{DrawLinePlot(fscore, 520, 380), DrawLinePlot(iou, 520, 380),
                                   DrawLinePlot(chamfer, 520, 380)},
              image);
  return image;
}

void PrintRows(const std::vector<StressRow>& rows) {
  std::printf("%-10s %-15s %9s %9s %9s %9s %10s\n", "visibility", "sensor", "coverage", "F@0.1m",
              "F@0.2m", "IoU", "Chamfer m");
  for (const StressRow& r : rows) {
    const mapping::MapEvaluation& e = r.evaluation;
    std::printf("%-10s %-15s %9.4f %9.4f %9.4f %9.4f %10.4f\n",
                VisibilityText(r.visibility_m).c_str(), r.sensor.c_str(), e.coverage,
                e.FScoreAt(0.1), e.FScoreAt(0.2), e.region.iou_occupied, e.surfaces.chamfer_m);
  }
}

int RunStress(const StressFlags& f) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<double> visibilities = ParseVisibilityList(f.visibility, "--visibility");
  const mapping::PoseSource poses = mapping::ParsePoseSource(f.poses, "--poses");
  const ConstructionLibrary library = SceneConstructionLibrary("");
  const TriangleMesh mesh = LoadSceneMesh(f.scenario.scene_path, library);
  const auto scene = EmbreeScene::Create(mesh);
  const config::ScoringTruth truth = ScenarioTruth(f.scenario.scene_path);
  CreateDirectories(f.out);

  std::vector<StressRow> rows;
  Json runs = Json::array();
  std::string failures;
  const std::string radar_label = f.model.empty() ? "radar" : "reconstruction";
  for (const double v : visibilities) {
    Scenario scenario = f.scenario;
    scenario.visibility_m = v;
    const std::string dir = f.out + "/v_" + VisibilityText(v);
    const SimulationSummary summary =
        SimulateScenario(scenario, mesh, *scene, library, dir + "/run");
    const RecordingReader run = RecordingReader::Open(dir + "/run");
    SensorScore lidar = MapAndScore(run, mapping::MapSensor::kLidar, poses, truth,
                                    scenario.threads);
    SensorScore radar = MapAndScore(run, mapping::MapSensor::kRadar, poses, truth,
                                    scenario.threads);
    SaveRosMap(dir + "/lidar.yaml", lidar.map, "png");
    SaveRosMap(dir + "/radar.yaml", radar.map, "png");
    if (!f.model.empty()) {
      // With a model the radar rows score `millimap reconstruct`'s map instead of the raw grid.
      const RosMap reconstructed =
          ReconstructInChild(f.model, dir + "/run", poses, dir + "/reconstruction.yaml");
      radar.evaluation = mapping::EvaluateMap(reconstructed, truth.occupancy, radar.region);
    }
    rows.push_back({v, "lidar", lidar.evaluation});
    rows.push_back({v, radar_label, radar.evaluation});
    for (const StressRow* row : {&rows[rows.size() - 2], &rows.back()}) {
      const bool gated = f.gate == "both" || (f.gate == "lidar") == (row->sensor == "lidar");
      const std::string fail = gated ? f.gates.Failures(row->evaluation, 0.1) : "";
      if (!fail.empty()) failures += " [" + row->sensor + " at " + VisibilityText(v) + " m]" + fail;
      Json entry = {{"visibility_m", VisibilityText(v)}, {"sensor", row->sensor},
                    {"gated", gated}, {"pass", fail.empty()}};
      entry.update(mapping::EvaluationJson(row->evaluation));
      runs.push_back(entry);
    }
    MM_LOG_INFO("visibility {} m: {}; lidar F@0.1 {:.3f}, {} F@0.1 {:.3f}", VisibilityText(v),
                summary.ToString(), lidar.evaluation.FScoreAt(0.1), radar_label,
                radar.evaluation.FScoreAt(0.1));
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Provenance provenance;
  provenance.settings = ScenarioSettings(f.scenario) + "visibility=" + f.visibility +
                        " poses=" + f.poses + " model=" + f.model;
  provenance.seeds = {f.scenario.seed};
  const Json json = {{"scene", f.scenario.scene_path}, {"duration_s", f.scenario.duration_s},
                     {"mode", f.scenario.mode},        {"poses", f.poses},
                     {"radar_map", radar_label},       {"wall_s", wall_s},
                     {"pass", failures.empty()},       {"results", runs},
                     {"provenance", provenance.ToJson()}};
  WriteFileAtomic(f.out + "/stress.csv", StressCsv(rows));
  WriteFileAtomic(f.out + "/stress.json", json.dump(2) + "\n");
  WriteImage(f.out + "/stress.png", StressPlot(visibilities, rows));
  PrintRows(rows);
  std::printf("%zu visibilities in %.1f s; wrote %s/stress.csv, stress.json, stress.png\n",
              visibilities.size(), wall_s, f.out.c_str());
  if (failures.empty()) return 0;
  std::fprintf(stderr, "millimap stress: gate failed:%s\n", failures.c_str());
  return 1;
}

}  // namespace

void AddStressCommand(CLI::App& app, CommandContext& context) {
  CLI::App* cmd = app.add_subcommand(
      "stress", "Smoke stress test: one route at several visibilities, lidar and radar scored");
  auto f = std::make_shared<StressFlags>();
  f->scenario.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  cmd->add_option("--scene", f->scenario.scene_path,
                  "Scene: floor-plan, mesh-scene or ROS-map YAML")
      ->required();
  cmd->add_option("--out", f->out, "Output folder")->required();
  cmd->add_option("--visibility", f->visibility,
                  "Visibilities, m, comma-separated; inf for clear air")
      ->capture_default_str();
  cmd->add_option("--duration", f->scenario.duration_s, "Simulated seconds of each run")
      ->check(Above(0))
      ->capture_default_str();
  cmd->add_option("--seed", f->scenario.seed, "Seed of the route and the sensors' draws")
      ->capture_default_str();
  cmd->add_option("--mode", f->scenario.mode, "robot or handheld")
      ->check(CLI::IsMember({"robot", "handheld"}))
      ->capture_default_str();
  cmd->add_option("--poses", f->poses, "Poses the maps are built with: truth or odom")
      ->check(CLI::IsMember({"truth", "odom"}))
      ->capture_default_str();
  cmd->add_option("--model", f->model,
                  "Reconstruction model folder: score `millimap reconstruct`'s map instead of the "
                  "raw radar grid");
  cmd->add_option("--gate", f->gate, "Maps the gates apply to: radar (or its reconstruction), "
                                     "lidar or both")
      ->check(CLI::IsMember({"radar", "lidar", "both"}))
      ->capture_default_str();
  AddEvaluationGateFlags(*cmd, f->gates);
  AddRunConfigFlags(cmd, &f->scenario.files);
  AddThreadsFlag(cmd, &f->scenario.threads, "Threads (the output does not depend on it)");
  cmd->callback([f, &context] { context.exit_code = RunStress(*f); });
}

}  // namespace millimap::tools
