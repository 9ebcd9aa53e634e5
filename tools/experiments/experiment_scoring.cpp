#include "tools/experiments/experiment_scoring.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "mapping/dataset/dataset_runs.h"
#include "mapping/line_fit_baseline.h"
#include "mapping/map_alignment.h"
#include "mapping/metrics.h"
#include "mapping/patches.h"
#include "mapping/trajectory_patches.h"
#include "mapping/visible_truth.h"
#include "models/reconstruction/map_reconstruction.h"
#include "models/reconstruction/reconstruction_model.h"
#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/core/log.h"
#include "sim/core/number_text.h"
#include "tools/config/train_config.h"

namespace millimap::experiments {
namespace {

constexpr uint8_t kUnknownState = static_cast<uint8_t>(CellState::kUnknown);

// Sums over a test set's runs, turned into a Score at the end.
struct ScoreSum {
  int64_t intersection = 0, union_count = 0;
  double patch_iou_sum = 0, l1_sum = 0, chamfer_sum = 0;
  int patches = 0, finite_runs = 0;

  void Add(const cv::Mat& predicted, const cv::Mat& reference, double resolution,
           const std::vector<mapping::PatchWindow>& windows) {
    const mapping::MapMetrics m = mapping::CompareStates(predicted, reference, resolution);
    intersection += m.occupied_intersection;
    union_count += m.predicted_occupied + m.truth_occupied - m.occupied_intersection;
    if (std::isfinite(m.chamfer_m) && std::isfinite(m.l1_dm)) {
      l1_sum += m.l1_dm;
      chamfer_sum += m.chamfer_m;
      ++finite_runs;
    }
    for (const mapping::PatchWindow& w : windows) {
      const cv::Mat ref = mapping::CutPatch(reference, w, kUnknownState);
      const mapping::MapMetrics p =
          mapping::CompareStates(mapping::CutPatch(predicted, w, kUnknownState), ref, resolution);
      if (p.truth_occupied == 0) continue;  // nothing to reconstruct in this patch
      patch_iou_sum += p.iou_occupied;
      ++patches;
    }
  }

  Score Get() const {
    Score s;
    s.iou = union_count > 0 ? static_cast<double>(intersection) / union_count : 1.0;
    s.patch_iou = patches > 0 ? patch_iou_sum / patches : 0.0;
    s.l1_dm = finite_runs > 0 ? l1_sum / finite_runs : INFINITY;
    s.chamfer_m = finite_runs > 0 ? chamfer_sum / finite_runs : INFINITY;
    s.patches = patches;
    return s;
  }
};

// The unique patches the run's trajectory visits.
std::vector<mapping::PatchWindow> VisitedWindows(const mapping::DatasetRun& run) {
  std::vector<mapping::PatchWindow> windows;
  std::set<std::pair<int, int>> seen;
  for (const auto& visit : mapping::TrajectoryPatches(run.radar, run.positions, 64)) {
    if (seen.insert({visit.window.col, visit.window.row}).second) windows.push_back(visit.window);
  }
  return windows;
}

std::string Number(double value, int decimals) {
  if (!std::isfinite(value)) return "inf";
  return FormatFixed(value, decimals);
}

}  // namespace

cv::Mat WithinRadarReach(const cv::Mat& reference, const cv::Mat& trajectory, double radius_cells) {
  RequireInput(reference.size() == trajectory.size() && reference.type() == CV_8UC1 &&
                   trajectory.type() == CV_8UC1,
               "WithinRadarReach", "expected a reference and a trajectory raster of one size");
  cv::Mat distance;  // to the nearest cell the radar passed, in cells
  cv::distanceTransform(trajectory == 0, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::Mat within = reference.clone();
  within.setTo(kUnknownState, distance > radius_cells);
  return within;
}

std::string Slug(const std::string& name) {
  std::string slug;
  for (const char c : name) slug += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return slug;
}

RowScores ScoreRow(const ExperimentRow& row, const std::string& model_dir,
                   const std::vector<TestSet>& tests, const std::string& out) {
  std::optional<models::ReconstructionModel> model;
  if (row.network) {
    model.emplace(models::ReconstructionModel::Load(
        model_dir, config::LoadModelSidecar(model_dir, models::ModelKind::kReconstruction)));
  }
  RowScores scores;
  scores.row = row.name;
  const double radius = mapping::DatasetRunOptions{}.radar_radius;  // m
  for (const TestSet& test : tests) {
    ScoreSum lidar, truth;
    for (const mapping::DatasetRun& run : test.runs) {
      RosMap predicted = run.radar;
      if (row.name == "line fitting") {
        predicted = mapping::FitLineMap(run.radar, mapping::LineFitOptions{});
      } else if (model) {
        predicted =
            models::ReconstructMap(run.radar, run.radar_hits, run.positions, *model, {}).map;
      }
      const std::vector<mapping::PatchWindow> windows = VisitedWindows(run);
      const cv::Mat states = mapping::StatesOf(predicted, "prediction");
      auto within_reach = [&run, radius](const cv::Mat& reference) {
        return WithinRadarReach(reference, run.trajectory, radius / run.radar.resolution);
      };
      lidar.Add(states, within_reach(mapping::StatesOf(run.lidar, "lidar map")),
                run.radar.resolution, windows);
      if (!run.truth.empty()) {
        RosMap truth_map = run.lidar;
        truth_map.image = run.truth;
        truth.Add(
            states,
            within_reach(mapping::VisibleSurfaceStates(mapping::StatesOf(truth_map, "truth"))),
            run.radar.resolution, windows);
      }
      WriteImage(out + "/maps/" + Slug(test.name) + "/" + run.name + "_" + Slug(row.name) + ".png",
                 predicted.image);
    }
    scores.sets.push_back({lidar.Get(), truth.Get()});
    MM_LOG_INFO("experiment: {} on {}: lidar IoU {:.3f} (patches {:.3f}), truth IoU {:.3f}",
                row.name, test.name, scores.sets.back().lidar.iou,
                scores.sets.back().lidar.patch_iou, scores.sets.back().truth.iou);
  }
  return scores;
}

void WriteExperimentTables(const ExperimentPlan& plan, const std::vector<RowScores>& rows,
                           const std::vector<TestSet>& tests) {
  std::ostringstream csv, md;
  csv << "test_set,row,reference,iou_occupied,patch_iou,l1_dm,chamfer_m,patches\n";
  md << "# Reconstruction (milliMap, section 6.2) in our setting\n\n"
     << "Training set: every floor of a generated office building (A, " << plan.office_floors
     << " floors) but its top one, about " << plan.target_pairs
     << " augmented 64 x 64 pairs; clear air. Every network row trained from seed " << plan.seed
     << " for the same budget of " << Number(plan.minutes, 1) << " min on " << plan.threads
     << " threads"
     << (plan.max_steps > 0 ? " (capped at " + std::to_string(plan.max_steps) + " steps)" : "")
     << ". References count within the radar's sensing radius of the route. IoU: occupied "
        "cells over the whole map, and the mean over the trajectory's patches that hold a wall "
        "in the reference; L1: milliMap's mapping error read as the city-block "
        "Chamfer distance, dm; Chamfer: m. Truth: the floor plan's visible surface.\n";
  for (size_t t = 0; t < tests.size(); ++t) {
    md << "\n## " << tests[t].name << "\n\n"
       << "| row | lidar IoU (map) | lidar IoU (patches) | lidar L1 (dm) | lidar Chamfer (m) "
       << "| truth IoU (map) | truth IoU (patches) | truth L1 (dm) | truth Chamfer (m) |\n"
       << "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const RowScores& r : rows) {
      const SetScores& s = r.sets[t];
      md << "| " << r.row;
      for (const Score* score : {&s.lidar, &s.truth}) {
        md << " | " << Number(score->iou, 3) << " | " << Number(score->patch_iou, 3) << " | "
           << Number(score->l1_dm, 2) << " | " << Number(score->chamfer_m, 3);
      }
      md << " |\n";
      for (const auto& [name, score] :
           {std::pair{"lidar", &s.lidar}, std::pair{"truth", &s.truth}}) {
        csv << "\"" << tests[t].name << "\",\"" << r.row << "\"," << name << ","
            << Number(score->iou, 4) << "," << Number(score->patch_iou, 4) << ","
            << Number(score->l1_dm, 3) << "," << Number(score->chamfer_m, 4) << ","
            << score->patches << "\n";
      }
    }
  }
  CreateDirectories(plan.out);
  WriteFileAtomic(plan.out + "/reconstruction.csv", csv.str());
  WriteFileAtomic(plan.out + "/reconstruction.md", md.str());
}

}  // namespace millimap::experiments
