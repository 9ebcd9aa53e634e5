#include "tools/experiments/semantic_experiment.h"

#include <Eigen/Core>
#include <filesystem>
#include <sstream>
#include <vector>

#include "models/semantic/surface_evaluation.h"
#include "models/semantic/surface_training.h"
#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/core/number_text.h"
#include "sim/recording/recording_reader.h"
#include "sim/scene/embree/embree_scene.h"
#include "sim/scene/generator/building_generator.h"
#include "sim/scene/io/floor_plan_io.h"
#include "sim/scene/io/scene_loader.h"
#include "sim/simulation/simulation.h"
#include "tools/config/config_paths.h"
#include "tools/config/construction_config.h"
#include "tools/config/radar_config_loader.h"
#include "tools/config/trajectory_config.h"
#include "tools/experiments/semantic_tables.h"
#include "tools/pipeline/generated_building.h"

namespace millimap::experiments {
namespace {

namespace fs = std::filesystem;
using models::ClassifierKind;

constexpr int kPaperSoiWidth = 6;  // milliMap's SOI, for the paper's table

struct Plan {
  int office_floors, rooms_floors;
  std::vector<int> train_floors;  // of the office building
  int test_floor;                 // of the office building
  double train_dwell_s, test_dwell_s;
  int train_cap, test_cap;  // stops per class
  int folds;
  int variants;             // drawn constructions of each kind per building
  int training_buildings;   // office buildings
  std::vector<int> widths;  // of the SOI window, bins
};

Plan MakePlan(bool quick) {
  if (quick) return {2, 1, {0}, 1, 0.5, 0.5, 12, 8, 2, 3, 1, {6, 12}};
  return {4, 4, {0, 1, 2}, 3, 1.0, 3.0, 50, 30, 5, 4, 3, {3, 6, 9, 12, 16}};
}

struct SavedFloor {
  std::string path;
  // The survey starts near the centre of its first corridor (the office's south one, the
  // rooms' spine): the traversable cell nearest it.
  Eigen::Vector2d start;
};

struct Building {
  std::vector<SavedFloor> floors;
  ConstructionLibrary library;  // the bundled one and the building's drawn constructions
};

// A survey of one floor (reused when a complete one is there), starting in its corridor so that
// the doors, lift doors and glazing along it are reached whichever doors stand open.
std::string Survey(const SavedFloor& floor, const std::string& run_dir, int cap, double dwell_s,
                   uint64_t seed, int threads, const ConstructionLibrary& library) {
  const std::string& floor_yaml = floor.path;
  if (fs::exists(fs::path(run_dir) / kRecordingHeaderFile)) {
    try {
      if (RecordingReader::Open(run_dir).header().complete) {
        MM_LOG_INFO("{}: reusing the complete survey", run_dir);
        return run_dir;
      }
    } catch (const InputError&) {
    }
  }
  fs::remove_all(run_dir);
  SimulationOptions options;
  options.scene_path = floor_yaml;
  options.trajectory =
      config::LoadTrajectoryConfig(config::BundledConfig("trajectory/default.yaml"));
  options.trajectory.mode = "survey";
  options.trajectory.survey.dwell_s = dwell_s;
  options.trajectory.survey.route.start_near = floor.start;
  options.trajectory.survey_targets.max_per_class = cap;
  options.trajectory.survey_targets.classes.push_back(SemanticClass::kOther);
  const std::string radar = config::BundledConfig("radar/awr1443.yaml");
  options.radar = config::LoadRadarConfig(radar);
  options.radar_simulator = config::LoadRadarSimulatorOptions(radar);
  options.range_profiles.tracer = options.radar_simulator.tracer;
  options.radar_config_path = radar;
  options.with_lidar = false;
  options.threads = threads;
  options.seed = seed;
  const TriangleMesh mesh = LoadSceneMesh(floor_yaml, library);
  const auto scene = EmbreeScene::Create(mesh);
  const SimulationSummary summary = RunSimulation(mesh, *scene, library, options, run_dir);
  MM_LOG_INFO("{}: {}", run_dir, summary.ToString());
  return run_dir;
}

struct Split {
  std::string name;  // "train", "cross_floor", "cross_building"
  std::vector<std::string> runs;
};

struct Splits {
  Split train{"train", {}}, cross_floor{"cross_floor", {}}, cross_building{"cross_building", {}};
};

// 1. A building of `style` saved as out/scenes/<style>_s<seed>/floor_<level>.yaml with its own
// drawn constructions (constructions.yaml beside), each floor with its survey's start in its
// first corridor.
Building MakeBuilding(const std::string& out, BuildingStyle style, int floors, int variants,
                      uint64_t seed) {
  GeneratorOptions g;
  g.style = style;
  g.floors = floors;
  g.seed = seed;
  const std::string dir = out + "/scenes/" + ToString(style) + "_s" + std::to_string(seed);
  std::vector<FloorPlan> plans;
  Building building;
  for (GeneratedFloor& floor : GenerateBuildingFloors(g)) {
    const CmRect& corridor = floor.layout.spaces.front().rect;
    building.floors.push_back({"", Eigen::Vector2d(Metres(corridor.x0 + corridor.x1) / 2,
                                                   Metres(corridor.y0 + corridor.y1) / 2)});
    plans.push_back(std::move(floor.plan));
  }
  SavedBuilding saved =
      SaveBuilding(std::move(plans), dir, config::LoadBundledConstructionLibrary(), variants, seed);
  for (size_t i = 0; i < saved.floors.size(); ++i) building.floors[i].path = saved.floors[i];
  building.library = std::move(saved.library);
  return building;
}

// 2. The surveys, at the four classes and the out-of-set objects: the office buildings' training
// floors with short dwells (more stops matter more than more profiles of one), each one's held-out
// floor and B's floors with the survey's 3 s (30 profiles a stop), which the per-stop figures
// read.
Splits SurveyFloors(const Plan& plan, const SemanticExperimentOptions& options,
                    const std::vector<Building>& offices, const Building& rooms) {
  const auto survey = [&](const Building& building, size_t floor, const std::string& name,
                          bool test, uint64_t seed) {
    return Survey(building.floors[floor], options.out + "/runs/" + name,
                  test ? plan.test_cap : plan.train_cap,
                  test ? plan.test_dwell_s : plan.train_dwell_s, seed, options.threads,
                  building.library);
  };
  Splits splits;
  for (size_t b = 0; b < offices.size(); ++b) {
    // The first building's runs keep their names, so that one-building runs are reused.
    const std::string prefix = b == 0 ? "office_floor_" : "office" + std::to_string(b) + "_floor_";
    const uint64_t seed = options.seed + 1000 * b;
    for (int f : plan.train_floors) {
      splits.train.runs.push_back(
          survey(offices[b], static_cast<size_t>(f), prefix + std::to_string(f), false, seed + f));
    }
    splits.cross_floor.runs.push_back(survey(offices[b], static_cast<size_t>(plan.test_floor),
                                             prefix + std::to_string(plan.test_floor), true,
                                             seed + plan.test_floor));
  }
  for (size_t f = 0; f < rooms.floors.size(); ++f) {
    splits.cross_building.runs.push_back(
        survey(rooms, f, "rooms_floor_" + std::to_string(f), true, options.seed + 100 + f));
  }
  return splits;
}

// 3. The SOIs of each split at SOI width `width`: the training floors with the out-of-set kinds
// outlier exposure may train on; each test split twice, with the held-out kinds (the out-of-set
// figures) and with the trained kinds (how much exposure to a kind helps on new objects of it).
struct Datasets {
  SoiDataset train, floor, building, floor_seen, building_seen;
};

Datasets LoadDatasets(const Splits& splits, int width) {
  SoiOptions soi;
  soi.width = width;
  const OutOfSetKinds& kinds = ExperimentOutOfSetKinds();
  const SoiDataset floor = LoadSoiDataset(splits.cross_floor.runs, soi);
  const SoiDataset building = LoadSoiDataset(splits.cross_building.runs, soi);
  return {KeepOutOfSetKinds(LoadSoiDataset(splits.train.runs, soi), kinds.trained),
          KeepOutOfSetKinds(floor, kinds.held_out), KeepOutOfSetKinds(building, kinds.held_out),
          KeepOutOfSetKinds(floor, kinds.trained), KeepOutOfSetKinds(building, kinds.trained)};
}

struct TrainedClassifiers {
  std::vector<ClassifierRow> rows;   // per classifier: cross-floor, then cross-building
  std::vector<ClassifierRow> seen;   // the CNN without and with exposure on the trained kinds
  Json selections = Json::object();  // each classifier's cross-validated choice
  Json cnn_hyperparameters;
};

// 4. Every classifier trained with its hyperparameters chosen by grouped cross-validation, and
// the CNN once more with outlier exposure; saved under out/models/<name>, evaluated on both
// test splits.
TrainedClassifiers TrainEveryClassifier(const Plan& plan, const SemanticExperimentOptions& options,
                                        const Datasets& data) {
  TrainedClassifiers trained;
  std::vector<std::pair<ClassifierKind, bool>> runs;
  for (ClassifierKind kind : models::AllClassifierKinds()) runs.emplace_back(kind, false);
  runs.emplace_back(ClassifierKind::kCnn, true);
  for (const auto& [kind, exposure] : runs) {
    const std::string name = std::string(models::ToString(kind)) + (exposure ? "_oe" : "");
    models::SurfaceTrainingOptions t;
    t.kind = kind;
    t.folds = plan.folds;
    t.seed = options.seed;
    t.quick = options.quick;
    t.outlier_exposure = exposure;
    MM_LOG_INFO("training {}", name);
    const models::SurfaceTrainingResult result = models::TrainSurfaceModel(data.train, t);
    result.model.Save(options.out + "/models/" + name);
    trained.selections[name] = result.model.info().training;
    if (kind == ClassifierKind::kCnn && !exposure) {
      trained.cnn_hyperparameters =
          result.candidates[static_cast<size_t>(result.chosen)].hyperparameters;
    }
    const auto row = [&](const std::string& split, const SoiDataset& test) {
      return ClassifierRow{kind, split, models::EvaluateSurfaceModel(result.model, test), name,
                           !exposure};
    };
    trained.rows.push_back(row("cross_floor", data.floor));
    trained.rows.push_back(row("cross_building", data.building));
    if (kind == ClassifierKind::kCnn) {
      trained.seen.push_back(row("cross_floor", data.floor_seen));
      trained.seen.push_back(row("cross_building", data.building_seen));
    }
  }
  return trained;
}

struct WidthSweep {
  std::string csv, markdown;
  Json json = Json::array();
  int chosen = 0;  // the width of the best cross-validation macro-F1 (by building where it can)
};

// 5. The SOI window: the CNN with outlier exposure and the chosen hyperparameters at each width,
// scored by cross-validation on the training floors (macro-F1): grouped by stop, and with one
// training building a fold, which asks what the goal asks (a building never seen) and chooses
// the width (by stop with one training building); and on both test splits: accuracy and
// macro-F1 per sample, and per stop on the held-out out-of-set kinds the AUROC and the share
// detected where 5 % of the known stops are rejected.
// Wider windows hold more of the profile behind the surface: its internal layers and their
// decay. Each model is saved as out/models/cnn_oe_w<width>.
WidthSweep SweepSoiWidth(const Plan& plan, const Splits& splits, const Json& cnn_hyperparameters,
                         const SemanticExperimentOptions& options) {
  WidthSweep sweep;
  const int buildings = static_cast<int>(splits.train.runs.size() / plan.train_floors.size());
  std::vector<int> building_of_run;
  for (size_t r = 0; r < splits.train.runs.size(); ++r) {
    building_of_run.push_back(static_cast<int>(r / plan.train_floors.size()));
  }
  sweep.csv =
      "width,cv_macro_f1,cv_by_building_macro_f1,cross_floor_accuracy,cross_floor_macro_f1,cross_"
      "floor_stop_auroc,"
      "cross_floor_stop_detected_at_5pct,cross_building_accuracy,cross_building_macro_f1,"
      "cross_building_stop_auroc,cross_building_stop_detected_at_5pct\n";
  std::string rows;
  double best = -1;
  for (const int w : plan.widths) {
    const Datasets data = LoadDatasets(splits, w);
    models::SurfaceTrainingOptions t;
    t.kind = ClassifierKind::kCnn;
    t.folds = plan.folds;
    t.seed = options.seed;
    t.outlier_exposure = true;
    t.grid = {cnn_hyperparameters};
    const models::SurfaceTrainingResult result = models::TrainSurfaceModel(data.train, t);
    result.model.Save(options.out + "/models/cnn_oe_w" + std::to_string(w));
    const auto a = models::EvaluateSurfaceModel(result.model, data.floor);
    const auto b = models::EvaluateSurfaceModel(result.model, data.building);
    double by_building = 0;
    if (buildings >= 2) {
      t.folds = buildings;
      t.fold_of_run = building_of_run;
      by_building = models::TrainSurfaceModel(data.train, t).validation.macro_f1;
    }
    const double score = buildings >= 2 ? by_building : result.validation.macro_f1;
    if (score > best) {
      best = score;
      sweep.chosen = w;
    }
    const std::vector<double> figures = {
        result.validation.macro_f1, by_building,           a.closed_set.accuracy,
        a.closed_set.macro_f1,      a.stops.auroc,         a.stops.detection_at_5pct,
        b.closed_set.accuracy,      b.closed_set.macro_f1, b.stops.auroc,
        b.stops.detection_at_5pct};
    sweep.csv += std::to_string(w);
    rows += "| " + std::to_string(w);
    for (size_t i = 0; i < figures.size(); ++i) {
      sweep.csv += "," + FormatFixed(figures[i], 3);
      rows += " | " + (i == 5 || i == 9 ? Percent(figures[i]) : FormatFixed(figures[i], 3));
    }
    sweep.csv += "\n";
    rows += " |\n";
    sweep.json.push_back({{"width", w},
                          {"cv_macro_f1", result.validation.macro_f1},
                          {"cv_by_building_macro_f1", by_building},
                          {"cross_floor", a.ToJson()},
                          {"cross_building", b.ToJson()}});
  }
  sweep.markdown =
      "| SOI width | CV macro-F1, by stop | by building | cross-floor accuracy | macro-F1 | "
      "out-of-set stop AUROC | detected at 5 % rejected | cross-building accuracy | macro-F1 | "
      "out-of-set stop AUROC | detected at 5 % rejected |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n" +
      rows + "\nCross-validation " + (buildings >= 2 ? "by building" : "by stop") +
      " chooses width " + std::to_string(sweep.chosen) + ".\n";
  return sweep;
}

}  // namespace

bool SemanticExperimentOptions::IsValid(std::string* error) const {
  if (out.empty()) {
    if (error != nullptr) *error = "--out: expected a folder";
    return false;
  }
  if (threads < 1) {
    if (error != nullptr) *error = "--threads: expected at least 1";
    return false;
  }
  if (construction_variants < -1) {
    if (error != nullptr) *error = "--construction-variants: expected 0 or more";
    return false;
  }
  if (training_buildings < 0 || training_buildings > 10) {
    if (error != nullptr) *error = "--training-buildings: expected 1 to 10 (0: the plan's)";
    return false;
  }
  return true;
}

const OutOfSetKinds& ExperimentOutOfSetKinds() {
  // Held out: the rooms style's furniture (chipboard desks and shelves, metal cabinets, the
  // only out-of-set objects most rooms floors have) with tables and sofas; exposure trains on
  // pillars, basins, fridges and chairs. tests/e2e/semantic_experiment_cli_test.cpp checks that
  // no trained kind reaches a test split.
  static const OutOfSetKinds kinds = {
      {"ceramic_basin", "concrete_pillar", "fridge", "wood_chair"},
      {"chipboard_furniture", "metal_cabinet", "upholstered_sofa", "wood_table"}};
  return kinds;
}

Json RunSemanticExperiment(const SemanticExperimentOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError(error);
  const Plan plan = MakePlan(options.quick);
  const std::string& out = options.out;
  CreateDirectories(out);

  const uint64_t office_seed = options.seed, rooms_seed = options.seed + 10;
  const int variants =
      options.construction_variants >= 0 ? options.construction_variants : plan.variants;
  const int buildings =
      options.training_buildings > 0 ? options.training_buildings : plan.training_buildings;
  std::vector<Building> offices;
  for (int b = 0; b < buildings; ++b) {
    offices.push_back(MakeBuilding(out, BuildingStyle::kOffice, plan.office_floors, variants,
                                   office_seed + 20 * static_cast<uint64_t>(b)));
  }
  const Building rooms =
      MakeBuilding(out, BuildingStyle::kRooms, plan.rooms_floors, variants, rooms_seed);
  const Splits splits = SurveyFloors(plan, options, offices, rooms);

  const Datasets data = LoadDatasets(splits, kPaperSoiWidth);
  WriteFileAtomic(out + "/datasets.csv",
                  "split,sois,stops,wall,door,glass,lift,other\n" +
                      DatasetCsvRow("train", data.train) +
                      DatasetCsvRow("cross_floor", data.floor) +
                      DatasetCsvRow("cross_building", data.building) +
                      DatasetCsvRow("cross_floor_trained_kinds", data.floor_seen) +
                      DatasetCsvRow("cross_building_trained_kinds", data.building_seen));
  MM_LOG_INFO("train {}; cross-floor {}; cross-building {}", data.train.ToString(),
              data.floor.ToString(), data.building.ToString());

  const TrainedClassifiers trained = TrainEveryClassifier(plan, options, data);
  const WidthSweep sweep = SweepSoiWidth(plan, splits, trained.cnn_hyperparameters, options);
  WriteFileAtomic(out + "/width_sweep.csv", sweep.csv);

  // 6. The tables.
  const ClassifierTables tables = TabulateClassifiers(trained.rows);
  const ClassifierTables seen = TabulateClassifiers(trained.seen);
  const models::SurfaceEvaluation& cnn_floor = trained.rows[0].evaluation;
  const models::SurfaceEvaluation& cnn_building = trained.rows[1].evaluation;
  WriteFileAtomic(out + "/confusion_cross_floor.csv", ConfusionCsv(cnn_floor.closed_set));
  WriteFileAtomic(out + "/confusion_cross_building.csv", ConfusionCsv(cnn_building.closed_set));
  WriteFileAtomic(out + "/table.csv", tables.csv);
  const OutOfSetKinds& kinds = ExperimentOutOfSetKinds();
  const auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  };
  std::ostringstream md;
  md << "# Surface classification" << (options.quick ? " (quick)" : "") << "\n\n"
     << "Seed " << options.seed << ". Each building draws " << variants
     << " variants of each construction from its spread (configs/constructions.yaml; 0: the "
     << "library's fixed constructions). Training: office building";
  for (int b = 0; b < buildings; ++b) {
    md << (b ? ", " : "s ") << "s" << office_seed + 20 * static_cast<uint64_t>(b);
  }
  md << ", floors";
  for (int f : plan.train_floors) md << " " << f;
  md << " (" << data.train.ToString() << "). Cross-floor: their floor " << plan.test_floor << " ("
     << data.floor.ToString() << "). Cross-building: rooms building s" << rooms_seed << " ("
     << data.building.ToString()
     << "). Out-of-set kinds trained on by outlier exposure (cnn_oe): " << join(kinds.trained)
     << "; held out, and the only ones in the out-of-set figures: " << join(kinds.held_out)
     << ".\n\n"
     << "At milliMap's SOI (6 bins): accuracy and macro-F1 on the known classes (most probable "
     << "class), per sample and per stop (the mean of its profiles' probabilities):\n\n"
     << tables.accuracy_md << "\nOut-of-set objects of the held-out kinds, never trained on, at "
     << "the unknown threshold 0.92 (milliMap: over 96 % detected, under 2.2 % false negatives; "
     << "RSA and SVM give one-hot outputs and never say unknown); AUROC of 1 - top probability; "
     << "and the share of out-of-set stops detected where 5 % of the known stops are rejected:\n\n"
     << tables.unknown_md << "\nThe same for the CNN on new objects of the kinds exposure trained "
     << "on:\n\n"
     << seen.unknown_md << "\nCNN confusion, cross-floor:\n\n"
     << ConfusionMarkdown(cnn_floor.closed_set) << "\nCNN confusion, cross-building:\n\n"
     << ConfusionMarkdown(cnn_building.closed_set) << "\nSOI-width sweep (CNN with outlier "
     << "exposure, " << trained.cnn_hyperparameters.dump() << "):\n\n"
     << sweep.markdown;
  WriteFileAtomic(out + "/table.md", md.str());
  const Json summary = {
      {"quick", options.quick},
      {"seed", options.seed},
      {"construction_variants", variants},
      {"training_buildings", buildings},
      {"results", tables.results},
      {"trained_kinds_results", seen.results},
      {"width_sweep", sweep.json},
      {"chosen_width", sweep.chosen},
      {"selection", trained.selections},
      {"out_of_set_kinds", {{"trained", kinds.trained}, {"held_out", kinds.held_out}}},
      {"kinds_present",
       {{"train", OutOfSetKindsIn(data.train)},
        {"cross_floor", OutOfSetKindsIn(data.floor)},
        {"cross_building", OutOfSetKindsIn(data.building)}}}};
  WriteFileAtomic(out + "/summary.json", summary.dump(2) + "\n");
  return summary;
}

}  // namespace millimap::experiments
