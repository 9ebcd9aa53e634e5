#include "tools/pipeline/report_page.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "mapping/map_alignment.h"
#include "mapping/map_evaluation.h"
#include "mapping/map_picture.h"
#include "mapping/radar_compare.h"
#include "mapping/radar_compare_figure.h"
#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/core/json.h"
#include "sim/core/log.h"
#include "sim/core/number_text.h"
#include "sim/recording/record_codec.h"
#include "sim/recording/recording_reader.h"
#include "tools/config/scene_truth.h"
#include "tools/config/train_config.h"
#include "tools/figures/html_page.h"
#include "tools/figures/line_plot.h"
#include "tools/pipeline/provenance.h"
#include "tools/pipeline/scenario_runs.h"

namespace millimap::pipeline {
namespace {

namespace fs = std::filesystem;

constexpr int kPanelWidth = 720;  // px: a panel at most; two side by side fit a laptop's screen

Json ReadJsonFile(const std::string& path) {
  const Json json = Json::parse(ReadWholeFile(path), nullptr, /*allow_exceptions=*/false);
  RequireInput(json.is_object(), path, "expected a JSON object");
  return json;
}

// A table row of `json`: the whole number at `count_key`, then each of `keys` to 3 decimals.
std::vector<std::string> JsonRow(const Json& json, const char* count_key,
                                 const std::vector<const char*>& keys) {
  std::vector<std::string> row{std::to_string(json.value(count_key, 0))};
  for (const char* key : keys) row.push_back(FormatFixed(json.value(key, 0.0), 3));
  return row;
}

// A CSV cell for people: a number with more than 3 decimals rounded to 3, any other text as is.
std::string CellText(const std::string& cell) {
  const std::optional<double> v = ParseNumber(cell);
  const size_t dot = cell.find('.');
  const bool long_number = v && dot != std::string::npos && cell.size() - dot - 1 > 3;
  return long_number ? FormatFixed(*v, 3) : cell;
}

// The rows of a CSV file that the commands write (no quoted cells), numbers as CellText.
std::vector<std::vector<std::string>> ReadCsvCells(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  ForEachLine(ReadWholeFile(path), [&rows](std::string_view line, int) {
    if (line.empty()) return;
    std::vector<std::string> cells;
    std::istringstream cell_stream{std::string(line)};
    for (std::string cell; std::getline(cell_stream, cell, ',');) cells.push_back(CellText(cell));
    rows.push_back(cells);
  });
  RequireInput(rows.size() >= 2, path, "expected a header line and at least one row");
  return rows;
}

// "seeds 1, 7; millimap 0.1.0 (git abc), config fnv1a64:..." from a provenance object.
std::string ProvenanceText(const Json& provenance) {
  if (!provenance.is_object()) return "no provenance recorded";
  std::string seeds;
  for (const Json& s : provenance.value("seeds", Json::array())) {
    seeds += (seeds.empty() ? "" : ", ") + s.dump();
  }
  return (seeds.empty() ? std::string() : "seeds " + seeds + "; ") + "millimap " +
         provenance.value("millimap_version", "?") + " (git " + provenance.value("git_hash", "?") +
         "), settings " + provenance.value("config_hash", "?");
}

std::vector<std::string> ScoreRow(const std::string& name, const mapping::MapEvaluation& e) {
  return {name,
          FormatFixed(e.coverage, 3),
          FormatFixed(e.FScoreAt(0.1), 3),
          FormatFixed(e.FScoreAt(0.2), 3),
          FormatFixed(e.region.iou_occupied, 3),
          FormatFixed(e.surfaces.chamfer_m, 3)};
}

const std::vector<std::string> kScoreHeader{"map",           "coverage",     "F-score 0.1 m",
                                            "F-score 0.2 m", "IoU occupied", "Chamfer m"};

class ReportWriter {
 public:
  explicit ReportWriter(const ReportOptions& flags) : f_(flags), page_(flags.title) {
    CreateDirectories(f_.out + "/figures");
    CreateDirectories(f_.out + "/work");
  }

  void Model();
  void SimulatedRun(const std::string& run_dir);
  void RealRun(const std::string& run_dir);
  void Stress(const std::string& dir);
  void Localize(const std::string& dir);
  void Semantic(const std::string& png);
  void Experiment(const std::string& dir);
  void Upsampling(const std::string& dir);
  void Write();

 private:
  // Saves `image` as figures/NN_<name>.png and returns that path, relative to the page.
  std::string Save(const cv::Mat& image, const std::string& name) {
    char prefix[16];
    std::snprintf(prefix, sizeof(prefix), "%02d_", ++figures_);
    const std::string file = "figures/" + std::string(prefix) + name + ".png";
    WriteImage(f_.out + "/" + file, image);
    return file;
  }
  std::string Copy(const std::string& path, const std::string& name) {
    return Save(ReadImage(path), name);
  }
  // The map's picture on `grid` (the truth's), so that every panel of a run shares one scale.
  std::string SavePanel(const RosMap& map, const RosMap& grid, const std::string& name) {
    RosMap aligned = grid;
    aligned.image = mapping::PixelsOf(mapping::AlignStates(map, grid, name));
    return Save(mapping::RenderOccupancyMap(aligned, mapping::PixelsPerCellFor(grid, kPanelWidth)),
                name);
  }
  std::string Name(const std::string& path) const {
    const fs::path p = fs::path(path).lexically_normal();
    const std::string leaf =
        p.filename().empty() ? p.parent_path().filename().string() : p.filename().string();
    std::string name;
    for (const char c : leaf) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    return name;
  }

  const ReportOptions& f_;
  figures::HtmlPage page_;
  int figures_ = 0;
};

void ReportWriter::SimulatedRun(const std::string& run_dir) {
  const RecordingReader run = RecordingReader::Open(run_dir);
  const RecordingHeader& h = run.header();
  const mapping::PoseSource poses = mapping::ParsePoseSource(f_.poses, "--poses");
  const mapping::RecordingMapOptions map_options;
  const config::ScoringTruth truth =
      config::RunScoringTruth(run, 0.1, map_options.lidar_z_min, map_options.lidar_z_max,
                              "give a recording without a scene with --real");
  const std::string name = Name(run_dir);
  const std::string made_by = "run " + run_dir + " (" + h.source + ", seed " +
                              std::to_string(h.seed) + ", " + h.mode +
                              ", smoke: " + (h.smoke.empty() ? "clear" : h.smoke) + ")";
  page_.Heading("Run " + run_dir + " on " + truth.scene_path);
  page_.Paragraph("Maps from " + made_by + ", built with the " + f_.poses +
                  " poses and drawn on the truth's 0.1 m grid. Scores over the region each "
                  "sensor could have seen from its true poses (`millimap evaluate --run`).");
  std::vector<figures::HtmlFigure> panels{
      {SavePanel(truth.occupancy, truth.occupancy, name + "_truth"),
       "truth: " + truth.scene_path + " rasterised at 0.1 m (`millimap scene raster`)"}};
  std::vector<std::vector<std::string>> scores;
  mapping::ObservedRegion radar_region;
  for (const mapping::MapSensor sensor : {mapping::MapSensor::kLidar, mapping::MapSensor::kRadar}) {
    const bool present = sensor == mapping::MapSensor::kLidar ? h.lidar.present : h.radar.present;
    if (!present) continue;
    const std::string s = mapping::ToString(sensor);
    const SensorScore score = MapAndScore(run, sensor, poses, truth, f_.threads);
    if (sensor == mapping::MapSensor::kRadar) radar_region = score.region;
    panels.push_back({SavePanel(score.map, truth.occupancy, name + "_" + s),
                      s + " map (`millimap map --run " + run_dir + " --sensor " + s + " --poses " +
                          f_.poses + "`), seed " + std::to_string(h.seed)});
    scores.push_back(ScoreRow((s == "radar" ? "raw radar" : s), score.evaluation));
  }
  if (!f_.model.empty() && h.radar.present) {
    const RosMap rec =
        f_.reconstruct(f_.model, run_dir, poses, f_.out + "/work/" + name + "_reconstruction.yaml");
    panels.push_back({SavePanel(rec, truth.occupancy, name + "_reconstruction"),
                      "reconstruction (`millimap reconstruct --run " + run_dir + " --model " +
                          f_.model + " --poses " + f_.poses + "`), seed " +
                          std::to_string(h.seed)});
    scores.push_back(
        ScoreRow("reconstruction", mapping::EvaluateMap(rec, truth.occupancy, radar_region)));
  }
  page_.Figures(panels);
  if (f_.model.empty()) {
    page_.Paragraph(
        "No reconstruction: no --model was given (the shipped one is "
        "models/pretrained/reconstruction).");
  }
  page_.Table(kScoreHeader, scores,
              "Scores of run " + run_dir +
                  " against its floor-plan truth; coverage is the share "
                  "of the truth's surfaces the sensor could have seen.");
}

void ReportWriter::RealRun(const std::string& run_dir) {
  const RecordingReader run = RecordingReader::Open(run_dir);
  const RecordingHeader& h = run.header();
  const std::string name = Name(run_dir);
  page_.Heading("Real recording " + run_dir);
  page_.Paragraph("Recording " + run_dir + " (" + h.source + ", sensor " + h.radar.sensor +
                  "): its radar mapped with its odometry (`millimap map --run " + run_dir +
                  " --sensor radar --poses odom`).");
  mapping::RecordingMapOptions options;
  options.sensor = mapping::MapSensor::kRadar;
  options.poses = mapping::PoseSource::kOdometry;
  mapping::RequireSensorAndPoses(run, options.sensor, options.poses);
  const RosMap raw = mapping::MapRecording(run, options).grid.ToRosMap();
  std::vector<figures::HtmlFigure> panels{
      {SavePanel(raw, raw, name + "_radar"), "raw radar map of " + run_dir + " (odometry)"}};
  if (!f_.model.empty()) {
    const RosMap rec = f_.reconstruct(f_.model, run_dir, options.poses,
                                      f_.out + "/work/" + name + "_reconstruction.yaml");
    panels.push_back({SavePanel(rec, raw, name + "_reconstruction"),
                      "reconstruction by " + f_.model + " (`millimap reconstruct --run " + run_dir +
                          " --poses odom`)"});
  }
  page_.Figures(panels);
  if (f_.runs.empty()) {
    page_.Paragraph(
        "Give a simulated --run to compare this radar's statistics with the "
        "simulator's.");
    return;
  }
  const RecordingReader sim = RecordingReader::Open(f_.runs.front());
  const mapping::RadarComparison c = mapping::CompareRadarRuns(sim, run);
  page_.Figures({{Save(mapping::DrawRadarComparison(c), name + "_radar_statistics"),
                  "simulated (" + f_.runs.front() + ", seed " + std::to_string(sim.header().seed) +
                      ") against real (" + run_dir + ") radar (`millimap radar compare`)"}});
  std::vector<std::vector<std::string>> rows;
  for (const mapping::RadarQuantityComparison& q : c.quantities) {
    rows.push_back({q.name + (q.unit.empty() ? "" : " (" + q.unit + ")"),
                    q.compared ? FormatFixed(q.sim_median, 3) : "-",
                    q.compared ? FormatFixed(q.real_median, 3) : "-",
                    q.compared ? FormatFixed(q.ks_distance, 3) : q.missing});
  }
  page_.Table({"quantity", "simulated median", "real median", "KS distance"}, rows,
              "Kolmogorov-Smirnov distance between the simulated and the real distributions "
              "(0 alike, 1 disjoint).");
}

void ReportWriter::Stress(const std::string& dir) {
  const Json json = ReadJsonFile(dir + "/stress.json");
  const std::vector<std::vector<std::string>> cells = ReadCsvCells(dir + "/stress.csv");
  const std::string command = "millimap stress --scene " + json.value("scene", "?") +
                              " --duration " + FormatNumber(json.value("duration_s", 0.0)) +
                              " --mode " + json.value("mode", "?") + " --poses " +
                              json.value("poses", "?");
  page_.Heading("Smoke stress test: " + json.value("scene", dir));
  page_.Command(command);
  page_.Figures({{Copy(dir + "/stress.png", Name(dir) + "_stress"),
                  "F-score, IoU and Chamfer against visibility (" + dir + "/stress.png); " +
                      ProvenanceText(json.value("provenance", Json()))}});
  page_.Table(cells.front(), {cells.begin() + 1, cells.end()},
              dir + "/stress.csv; the radar rows score " +
                  (json.value("radar_map", "radar") == "radar" ? std::string("the raw radar grid")
                                                               : "the reconstruction") +
                  ".");
}

void ReportWriter::Localize(const std::string& dir) {
  const Json json = ReadJsonFile(dir + "/localization.json");
  const std::string command = "millimap localize --map " + json.value("map", "?") + " --run " +
                              json.value("run", "?") + " --trials " +
                              std::to_string(json.value("trials", 0)) + " --frames " +
                              std::to_string(json.value("frames_per_trial", 0));
  page_.Heading("Localisation on " + json.value("map", dir));
  page_.Command(command);
  page_.Figures({{Copy(dir + "/localization_cdf.png", Name(dir) + "_localization"),
                  "CDFs of amcl's translation and orientation errors, taken at " +
                      json.value("error_taken_at", std::string("?")) + "; " +
                      ProvenanceText(json.value("provenance", Json()))}});
  page_.Table({"trials", "translation mean m", "median m", "orientation mean rad", "median rad"},
              {JsonRow(json, "trials",
                       {"translation_mean_m", "translation_median_m", "orientation_mean_rad",
                        "orientation_median_rad"})},
              dir + "/localization.json");
}

void ReportWriter::Semantic(const std::string& png) {
  page_.Heading("Semantic map: " + png);
  page_.Figures(
      {{Copy(png, Name(png)), "surfaces classified on the map (`millimap classify map`, " + png +
                                  "; the stops and their classes are in the CSV beside it)"}});
}

void ReportWriter::Experiment(const std::string& dir) {
  const std::vector<std::vector<std::string>> cells = ReadCsvCells(dir + "/table.csv");
  page_.Heading("Experiment tables: " + dir);
  page_.Table(cells.front(), {cells.begin() + 1, cells.end()},
              dir + "/table.csv, from `millimap experiment` (" + dir +
                  "/table.md gives the paper's figures beside ours)");
}

void ReportWriter::Upsampling(const std::string& dir) {
  const Json json = ReadJsonFile(dir + "/polar_scores.json");
  const std::string predictions = json.value("predictions", std::string("?"));
  const std::string labels = json.value("labels", std::string("?"));
  page_.Heading("Upsampled radar against the lidar: " + predictions);
  page_.Command("millimap evaluate --polar " + predictions + " --truth " + labels + " --out " +
                dir);
  page_.Figures({{Copy(dir + "/polar_cdf.png", Name(dir) + "_polar"),
                  "CDFs over the frames of RadarHD's Chamfer and modified Hausdorff distances "
                  "(eval/pc_distance.m, bin size 0) of " +
                      predictions + " against " + labels}});
  page_.Table({"frames", "Chamfer median m", "mean m", "modified Hausdorff median m", "mean m"},
              {JsonRow(json, "frames_scored",
                       {"chamfer_median_m", "chamfer_mean_m", "modified_hausdorff_median_m",
                        "modified_hausdorff_mean_m"})},
              dir + "/polar_scores.json");
}

void ReportWriter::Model() {
  const models::ModelSidecar m =
      config::LoadModelSidecar(f_.model, models::ModelKind::kReconstruction);
  page_.Heading("Reconstruction model " + f_.model);
  page_.Paragraph("Trained on " + m.dataset.path + " (" + std::to_string(m.dataset.train_pairs) +
                  " training pairs, " + std::to_string(m.dataset.test_pairs) + " test pairs): " +
                  std::to_string(m.progress.step) + " steps of " + std::to_string(m.options.batch) +
                  " in " + FormatFixed(m.progress.elapsed_s / 60.0, 1) + " minutes" +
                  (m.progress.finished ? "" : ", not finished") + ", code " + m.code_version + ".");
  figures::LinePlot plot;
  plot.title = "validation after each epoch";
  plot.x_label = "training step";
  plot.y_label = "occupied IoU on the test pairs";
  plot.y_from_zero = true;
  figures::PlotSeries pooled{"pooled", {}, {}}, per_patch{"mean per patch", {}, {}};
  for (const models::EpochMetrics& e : m.metrics) {
    pooled.x.push_back(static_cast<double>(e.step));
    pooled.y.push_back(e.val_iou_occupied);
    per_patch.x.push_back(static_cast<double>(e.step));
    per_patch.y.push_back(e.val_patch_iou);
  }
  pooled.markers = per_patch.markers = m.metrics.size() <= 40;
  plot.series = {pooled, per_patch};
  page_.Figures({{Save(figures::DrawLinePlot(plot), Name(f_.model) + "_training"),
                  "the training curve of " + f_.model +
                      ": occupied IoU of its generator on the "
                      "dataset's test pairs, against the target it was trained for (" +
                      (m.options.target == models::TrainTarget::kTruth ? "the floor-plan truth"
                                                                       : "the lidar map") +
                      ")"}});
}

void ReportWriter::Write() {
  Provenance provenance;
  provenance.settings = "report poses=" + f_.poses + " model=" + f_.model;
  page_.Paragraph("Report made by millimap: " + ProvenanceText(provenance.ToJson()) + ".");
  WriteFileAtomic(f_.out + "/index.html", page_.Html());
}

}  // namespace

void WriteReport(const ReportOptions& f) {
  if (f.runs.empty() && f.real.empty() && f.stress.empty() && f.localize.empty() &&
      f.semantic.empty() && f.experiments.empty() && f.upsampling.empty()) {
    throw InputError(
        "report: nothing to report: give --run, --real, --stress, --localize, --semantic, "
        "--experiment or --upsampling");
  }
  if (!f.model.empty() && !f.reconstruct) {
    throw InputError("report: a model (" + f.model + ") needs a reconstructor to run it");
  }
  ReportWriter report(f);
  if (!f.model.empty()) report.Model();
  for (const std::string& r : f.runs) report.SimulatedRun(r);
  for (const std::string& p : f.semantic) report.Semantic(p);
  for (const std::string& d : f.localize) report.Localize(d);
  for (const std::string& d : f.upsampling) report.Upsampling(d);
  for (const std::string& d : f.stress) report.Stress(d);
  for (const std::string& d : f.experiments) report.Experiment(d);
  for (const std::string& r : f.real) report.RealRun(r);
  report.Write();
  MM_LOG_INFO("wrote {}/index.html", f.out);
}

}  // namespace millimap::pipeline
