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

namespace millimap::experiments {
namespace {

namespace fs = std::filesystem;
using models::ClassifierKind;

struct Plan {
  int office_floors, rooms_floors;
  std::vector<int> train_floors;  // of the office building
  int test_floor;                 // of the office building
  double dwell_s;
  int train_cap, test_cap;  // stops per class
  int folds;
};

Plan MakePlan(bool quick) {
  if (quick) return {2, 1, {0}, 1, 0.5, 12, 8, 2};
  return {4, 2, {0, 1, 2}, 3, 1.0, 50, 30, 5};
}

struct SavedFloor {
  std::string path;
  // The survey starts near the centre of its first corridor (the office's south one, the
  // rooms' spine): the traversable cell nearest it.
  Eigen::Vector2d start;
};

// A survey of one floor (reused when a complete one is there), starting in its corridor so that
// the doors, lift doors and glazing along it are reached whichever doors stand open.
std::string Survey(const SavedFloor& floor, const std::string& run_dir, bool out_of_set, int cap,
                   double dwell_s, uint64_t seed, int threads, const ConstructionLibrary& library) {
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
  if (out_of_set) options.trajectory.survey_targets.classes.push_back(SemanticClass::kOther);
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

// 1. A building of `style` saved as out/scenes/<style>_s<seed>/floor_<level>.yaml, each floor
// with its survey's start in its first corridor.
std::vector<SavedFloor> SaveBuilding(const std::string& out, BuildingStyle style, int floors,
                                     uint64_t seed) {
  GeneratorOptions g;
  g.style = style;
  g.floors = floors;
  g.seed = seed;
  const std::string dir = out + "/scenes/" + ToString(style) + "_s" + std::to_string(seed);
  CreateDirectories(dir);
  std::vector<SavedFloor> saved;
  for (const GeneratedFloor& floor : GenerateBuildingFloors(g)) {
    const CmRect& corridor = floor.layout.spaces.front().rect;
    saved.push_back({dir + "/floor_" + std::to_string(floor.plan.level) + ".yaml",
                     Eigen::Vector2d(Metres(corridor.x0 + corridor.x1) / 2,
                                     Metres(corridor.y0 + corridor.y1) / 2)});
    SaveFloorPlan(saved.back().path, floor.plan);
  }
  return saved;
}

// 2. The surveys: A's training floors at the four classes; A's held-out floor and B's floors
// also at the out-of-set objects.
Splits SurveyFloors(const Plan& plan, const SemanticExperimentOptions& options,
                    const std::vector<SavedFloor>& office, const std::vector<SavedFloor>& rooms,
                    const ConstructionLibrary& library) {
  const auto survey = [&](const SavedFloor& floor, const std::string& name, bool out_of_set,
                          int cap, uint64_t seed) {
    return Survey(floor, options.out + "/runs/" + name, out_of_set, cap, plan.dwell_s, seed,
                  options.threads, library);
  };
  Splits splits;
  for (int f : plan.train_floors) {
    splits.train.runs.push_back(survey(office[f], "office_floor_" + std::to_string(f), false,
                                       plan.train_cap, options.seed + f));
  }
  splits.cross_floor.runs.push_back(survey(office[plan.test_floor],
                                           "office_floor_" + std::to_string(plan.test_floor), true,
                                           plan.test_cap, options.seed + plan.test_floor));
  for (size_t f = 0; f < rooms.size(); ++f) {
    splits.cross_building.runs.push_back(survey(rooms[f], "rooms_floor_" + std::to_string(f), true,
                                                plan.test_cap, options.seed + 100 + f));
  }
  return splits;
}

struct TrainedClassifiers {
  std::vector<ClassifierRow> rows;   // per classifier: cross-floor, then cross-building
  Json selections = Json::object();  // each classifier's cross-validated choice
  Json cnn_hyperparameters;
};

// 3. Every classifier trained with its hyperparameters chosen by grouped cross-validation,
// saved under out/models/<classifier>, and evaluated on both test splits.
TrainedClassifiers TrainEveryClassifier(const Plan& plan, const SemanticExperimentOptions& options,
                                        const SoiDataset& train, const SoiDataset& cross_floor,
                                        const SoiDataset& cross_building) {
  TrainedClassifiers trained;
  for (ClassifierKind kind : models::AllClassifierKinds()) {
    models::SurfaceTrainingOptions t;
    t.kind = kind;
    t.folds = plan.folds;
    t.seed = options.seed;
    t.quick = options.quick;
    MM_LOG_INFO("training {}", models::ToString(kind));
    const models::SurfaceTrainingResult result = models::TrainSurfaceModel(train, t);
    result.model.Save(options.out + "/models/" + models::ToString(kind));
    trained.selections[models::ToString(kind)] = result.model.info().training;
    if (kind == ClassifierKind::kCnn) {
      trained.cnn_hyperparameters =
          result.candidates[static_cast<size_t>(result.chosen)].hyperparameters;
    }
    trained.rows.push_back(
        {kind, "cross_floor", models::EvaluateSurfaceModel(result.model, cross_floor)});
    trained.rows.push_back(
        {kind, "cross_building", models::EvaluateSurfaceModel(result.model, cross_building)});
  }
  return trained;
}

struct WidthSweep {
  std::string csv, markdown;
  Json json = Json::array();
};

// 4. The SOI-width sweep: the CNN with the chosen hyperparameters at widths 1 to 9.
WidthSweep SweepSoiWidth(const Splits& splits, const Json& cnn_hyperparameters, uint64_t seed) {
  WidthSweep sweep;
  sweep.csv =
      "width,cross_floor_accuracy,cross_floor_macro_f1,cross_building_accuracy,"
      "cross_building_macro_f1\n";
  sweep.markdown =
      "| SOI width | cross-floor accuracy | macro-F1 | cross-building "
      "accuracy | macro-F1 |\n|---|---|---|---|---|\n";
  for (int w = 1; w <= 9; ++w) {
    SoiOptions o;
    o.width = w;
    const SoiDataset train = LoadSoiDataset(splits.train.runs, o);
    const models::SurfaceModel model = models::TrainFixedSurfaceModel(
        train, ClassifierKind::kCnn, cnn_hyperparameters, seed, 0.92);
    const auto a = models::EvaluateSurfaceModel(model, LoadSoiDataset(splits.cross_floor.runs, o));
    const auto b =
        models::EvaluateSurfaceModel(model, LoadSoiDataset(splits.cross_building.runs, o));
    const std::string cells[] = {std::to_string(w), FormatFixed(a.closed_set.accuracy, 3),
                                 FormatFixed(a.closed_set.macro_f1, 3),
                                 FormatFixed(b.closed_set.accuracy, 3),
                                 FormatFixed(b.closed_set.macro_f1, 3)};
    for (size_t i = 0; i < 5; ++i) {
      sweep.csv += (i ? "," : "") + cells[i];
      sweep.markdown += (i ? " | " : "| ") + cells[i];
    }
    sweep.csv += "\n";
    sweep.markdown += " |\n";
    sweep.json.push_back({{"width", w},
                          {"cross_floor", a.closed_set.ToJson()},
                          {"cross_building", b.closed_set.ToJson()}});
  }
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
  return true;
}

Json RunSemanticExperiment(const SemanticExperimentOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError(error);
  const Plan plan = MakePlan(options.quick);
  const std::string& out = options.out;
  CreateDirectories(out);
  const ConstructionLibrary library = config::LoadBundledConstructionLibrary();

  const uint64_t office_seed = options.seed, rooms_seed = options.seed + 10;
  const auto office = SaveBuilding(out, BuildingStyle::kOffice, plan.office_floors, office_seed);
  const auto rooms = SaveBuilding(out, BuildingStyle::kRooms, plan.rooms_floors, rooms_seed);
  const Splits splits = SurveyFloors(plan, options, office, rooms, library);

  SoiOptions soi;  // W = 6
  const SoiDataset train_data = LoadSoiDataset(splits.train.runs, soi);
  const SoiDataset floor_data = LoadSoiDataset(splits.cross_floor.runs, soi);
  const SoiDataset building_data = LoadSoiDataset(splits.cross_building.runs, soi);
  WriteFileAtomic(out + "/datasets.csv", "split,sois,stops,wall,door,glass,lift,other\n" +
                                             DatasetCsvRow("train", train_data) +
                                             DatasetCsvRow("cross_floor", floor_data) +
                                             DatasetCsvRow("cross_building", building_data));
  MM_LOG_INFO("train {}; cross-floor {}; cross-building {}", train_data.ToString(),
              floor_data.ToString(), building_data.ToString());

  const TrainedClassifiers trained =
      TrainEveryClassifier(plan, options, train_data, floor_data, building_data);
  const WidthSweep sweep = SweepSoiWidth(splits, trained.cnn_hyperparameters, options.seed);
  WriteFileAtomic(out + "/width_sweep.csv", sweep.csv);

  // 5. The tables.
  const ClassifierTables tables = TabulateClassifiers(trained.rows);
  const models::SurfaceEvaluation& cnn_floor = trained.rows[0].evaluation;
  const models::SurfaceEvaluation& cnn_building = trained.rows[1].evaluation;
  WriteFileAtomic(out + "/confusion_cross_floor.csv", ConfusionCsv(cnn_floor.closed_set));
  WriteFileAtomic(out + "/confusion_cross_building.csv", ConfusionCsv(cnn_building.closed_set));
  WriteFileAtomic(out + "/table.csv", tables.csv);
  std::ostringstream md;
  md << "# Surface classification" << (options.quick ? " (quick)" : "") << "\n\n"
     << "Seed " << options.seed << ". Training: office building s" << office_seed << " floors";
  for (int f : plan.train_floors) md << " " << f;
  md << " (" << train_data.ToString() << "). Cross-floor: its floor " << plan.test_floor << " ("
     << floor_data.ToString() << "). Cross-building: rooms building s" << rooms_seed << " ("
     << building_data.ToString() << ").\n\n"
     << "Accuracy and macro-F1 on the known classes (most probable class):\n\n"
     << tables.accuracy_md << "\nOut-of-set objects (class other, never trained on) at the "
     << "unknown threshold 0.92 (milliMap: over 96 % detected, under 2.2 % false negatives; RSA "
     << "and SVM give one-hot outputs and never say unknown):\n\n"
     << tables.unknown_md << "\nCNN confusion, cross-floor:\n\n"
     << ConfusionMarkdown(cnn_floor.closed_set) << "\nCNN confusion, cross-building:\n\n"
     << ConfusionMarkdown(cnn_building.closed_set) << "\nSOI-width sweep (CNN, "
     << trained.cnn_hyperparameters.dump() << "):\n\n"
     << sweep.markdown;
  WriteFileAtomic(out + "/table.md", md.str());
  const Json summary = {{"quick", options.quick},
                        {"seed", options.seed},
                        {"results", tables.results},
                        {"width_sweep", sweep.json},
                        {"selection", trained.selections}};
  WriteFileAtomic(out + "/summary.json", summary.dump(2) + "\n");
  return summary;
}

}  // namespace millimap::experiments
