#include "tools/model_commands/semantic_experiment.h"

#include <Eigen/Core>
#include <cstdio>
#include <filesystem>
#include <map>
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

namespace millimap::tools {
namespace {

namespace fs = std::filesystem;
using models::ClassifierKind;

// milliMap's Table (Lu et al. 2020): accuracy on building A's unseen floor and on building B.
struct PaperFigure {
  double floor, building;
};
const std::map<ClassifierKind, PaperFigure>& PaperAccuracy() {
  static const std::map<ClassifierKind, PaperFigure> figures = {
      {ClassifierKind::kCnn, {0.92, 0.80}}, {ClassifierKind::kMlp, {0.90, 0.74}},
      {ClassifierKind::kRf, {0.86, 0.67}},  {ClassifierKind::kSvm, {0.82, 0.67}},
      {ClassifierKind::kKnn, {0.83, 0.67}}, {ClassifierKind::kRsa, {0.67, 0.50}}};
  return figures;
}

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
std::string Survey(const SavedFloor& floor, const std::string& run_dir, bool out_of_set,
                   int cap, double dwell_s, uint64_t seed, int threads,
                   const ConstructionLibrary& library) {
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

struct Row {
  ClassifierKind kind;
  std::string split;
  models::SurfaceEvaluation evaluation;
};

std::string Percent(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.1f %%", 100 * v);
  return s;
}

std::string DatasetRow(const std::string& split, const SoiDataset& d) {
  std::ostringstream s;
  const auto counts = d.CountByClass();
  s << split << "," << d.samples.size() << "," << d.num_groups;
  for (size_t c = 0; c < counts.size(); ++c) s << "," << counts[c];
  return s.str() + "\n";
}

std::string ConfusionCsv(const ClassificationReport& r) {
  std::ostringstream s;
  s << "truth";
  for (const std::string& name : r.class_names) s << "," << name;
  s << ",unknown\n";
  for (size_t t = 0; t < r.class_names.size(); ++t) {
    s << r.class_names[t];
    for (long n : r.confusion[t]) s << "," << n;
    s << "\n";
  }
  return s.str();
}

std::string ConfusionMarkdown(const ClassificationReport& r) {
  std::ostringstream s;
  s << "| truth \\ predicted |";
  for (const std::string& name : r.class_names) s << " " << name << " |";
  s << "\n|---|";
  for (size_t i = 0; i < r.class_names.size(); ++i) s << "---|";
  s << "\n";
  for (size_t t = 0; t < r.class_names.size(); ++t) {
    s << "| " << r.class_names[t] << " |";
    for (size_t p = 0; p < r.class_names.size(); ++p) s << " " << r.confusion[t][p] << " |";
    s << "\n";
  }
  return s.str();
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
  const std::string out = options.out;
  CreateDirectories(out);
  const ConstructionLibrary library = config::LoadBundledConstructionLibrary();

  // 1. Buildings.
  auto save_building = [&](BuildingStyle style, int floors, uint64_t seed) {
    GeneratorOptions g;
    g.style = style;
    g.floors = floors;
    g.seed = seed;
    const std::string dir = out + "/scenes/" + ToString(style) + "_s" + std::to_string(seed);
    CreateDirectories(dir);
    std::vector<SavedFloor> floors_saved;
    for (const GeneratedFloor& floor : GenerateBuildingFloors(g)) {
      const CmRect& corridor = floor.layout.spaces.front().rect;
      floors_saved.push_back({dir + "/floor_" + std::to_string(floor.plan.level) + ".yaml",
                              Eigen::Vector2d(Metres(corridor.x0 + corridor.x1) / 2,
                                              Metres(corridor.y0 + corridor.y1) / 2)});
      SaveFloorPlan(floors_saved.back().path, floor.plan);
    }
    return floors_saved;
  };
  const uint64_t office_seed = options.seed, rooms_seed = options.seed + 10;
  const auto office = save_building(BuildingStyle::kOffice, plan.office_floors, office_seed);
  const auto rooms = save_building(BuildingStyle::kRooms, plan.rooms_floors, rooms_seed);

  // 2. Surveys.
  Split train{"train", {}}, cross_floor{"cross_floor", {}}, cross_building{"cross_building", {}};
  auto survey = [&](const SavedFloor& floor, const std::string& name, bool out_of_set, int cap,
                    uint64_t seed) {
    return Survey(floor, out + "/runs/" + name, out_of_set, cap, plan.dwell_s, seed,
                  options.threads, library);
  };
  for (int f : plan.train_floors) {
    train.runs.push_back(survey(office[f], "office_floor_" + std::to_string(f), false,
                                plan.train_cap, options.seed + f));
  }
  cross_floor.runs.push_back(survey(office[plan.test_floor],
                                    "office_floor_" + std::to_string(plan.test_floor), true,
                                    plan.test_cap, options.seed + plan.test_floor));
  for (size_t f = 0; f < rooms.size(); ++f) {
    cross_building.runs.push_back(survey(rooms[f], "rooms_floor_" + std::to_string(f), true,
                                         plan.test_cap, options.seed + 100 + f));
  }

  // 3. Every classifier.
  SoiOptions soi;  // W = 6
  const SoiDataset train_data = LoadSoiDataset(train.runs, soi);
  const SoiDataset floor_data = LoadSoiDataset(cross_floor.runs, soi);
  const SoiDataset building_data = LoadSoiDataset(cross_building.runs, soi);
  std::string datasets = "split,sois,stops,wall,door,glass,lift,other\n";
  datasets += DatasetRow("train", train_data) + DatasetRow("cross_floor", floor_data) +
              DatasetRow("cross_building", building_data);
  WriteFileAtomic(out + "/datasets.csv", datasets);
  MM_LOG_INFO("train {}; cross-floor {}; cross-building {}", train_data.ToString(),
              floor_data.ToString(), building_data.ToString());

  std::vector<Row> rows;
  Json summary = Json::object();
  Json cnn_hyper;
  Json selections = Json::object();
  for (ClassifierKind kind : models::AllClassifierKinds()) {
    models::SurfaceTrainingOptions t;
    t.kind = kind;
    t.folds = plan.folds;
    t.seed = options.seed;
    t.quick = options.quick;
    MM_LOG_INFO("training {}", models::ToString(kind));
    const models::SurfaceTrainingResult result = models::TrainSurfaceModel(train_data, t);
    result.model.Save(out + "/models/" + models::ToString(kind));
    selections[models::ToString(kind)] = result.model.info().training;
    if (kind == ClassifierKind::kCnn) {
      cnn_hyper = result.candidates[static_cast<size_t>(result.chosen)].hyperparameters;
    }
    rows.push_back({kind, "cross_floor", models::EvaluateSurfaceModel(result.model, floor_data)});
    rows.push_back(
        {kind, "cross_building", models::EvaluateSurfaceModel(result.model, building_data)});
  }

  // 4. The SOI-width sweep (CNN, the chosen hyperparameters).
  std::string sweep =
      "width,cross_floor_accuracy,cross_floor_macro_f1,cross_building_accuracy,"
      "cross_building_macro_f1\n";
  std::string sweep_md =
      "| SOI width | cross-floor accuracy | macro-F1 | cross-building "
      "accuracy | macro-F1 |\n|---|---|---|---|---|\n";
  Json sweep_json = Json::array();
  for (int w = 1; w <= 9; ++w) {
    SoiOptions o;
    o.width = w;
    const SoiDataset tr = LoadSoiDataset(train.runs, o);
    const models::SurfaceModel model =
        models::TrainFixedSurfaceModel(tr, ClassifierKind::kCnn, cnn_hyper, options.seed, 0.92);
    const auto a = models::EvaluateSurfaceModel(model, LoadSoiDataset(cross_floor.runs, o));
    const auto b = models::EvaluateSurfaceModel(model, LoadSoiDataset(cross_building.runs, o));
    sweep += std::to_string(w) + "," + FormatFixed(a.closed_set.accuracy, 3) + "," +
             FormatFixed(a.closed_set.macro_f1, 3) + "," + FormatFixed(b.closed_set.accuracy, 3) +
             "," + FormatFixed(b.closed_set.macro_f1, 3) + "\n";
    sweep_md += "| " + std::to_string(w) + " | " + FormatFixed(a.closed_set.accuracy, 3) + " | " +
                FormatFixed(a.closed_set.macro_f1, 3) + " | " +
                FormatFixed(b.closed_set.accuracy, 3) + " | " +
                FormatFixed(b.closed_set.macro_f1, 3) + " |\n";
    sweep_json.push_back({{"width", w},
                          {"cross_floor", a.closed_set.ToJson()},
                          {"cross_building", b.closed_set.ToJson()}});
  }
  WriteFileAtomic(out + "/width_sweep.csv", sweep);

  // 5. Tables.
  std::string csv =
      "classifier,split,accuracy,macro_f1,open_set_accuracy,known_called_unknown,"
      "out_of_set,out_of_set_detected,paper_accuracy\n";
  std::string table =
      "| classifier | cross-floor accuracy | macro-F1 | cross-building accuracy "
      "| macro-F1 | paper (unseen floor / unseen building) |\n"
      "|---|---|---|---|---|---|\n";
  std::string unknown =
      "| classifier | cross-floor: known called unknown | out-of-set "
      "detected | cross-building: known called unknown | out-of-set detected "
      "|\n|---|---|---|---|---|\n";
  Json results = Json::array();
  for (size_t i = 0; i < rows.size(); i += 2) {
    const Row& a = rows[i];
    const Row& b = rows[i + 1];
    const PaperFigure paper = PaperAccuracy().at(a.kind);
    const char* name = models::ToString(a.kind);
    for (const Row* r : {&a, &b}) {
      const auto& e = r->evaluation;
      csv += std::string(name) + "," + r->split + "," + FormatFixed(e.closed_set.accuracy, 3) +
             "," + FormatFixed(e.closed_set.macro_f1, 3) + "," +
             FormatFixed(e.open_set.accuracy, 3) + "," + FormatFixed(e.known_rejected_rate, 3) +
             "," + std::to_string(e.out_of_set) + "," + FormatFixed(e.detection_rate, 3) + "," +
             FormatFixed(r == &a ? paper.floor : paper.building, 3) + "\n";
      results.push_back({{"classifier", name}, {"split", r->split}, {"evaluation", e.ToJson()}});
    }
    table += std::string("| ") + name + " | " + FormatFixed(a.evaluation.closed_set.accuracy, 3) +
             " | " + FormatFixed(a.evaluation.closed_set.macro_f1, 3) + " | " +
             FormatFixed(b.evaluation.closed_set.accuracy, 3) + " | " +
             FormatFixed(b.evaluation.closed_set.macro_f1, 3) + " | " +
             FormatFixed(paper.floor, 3) + " / " + FormatFixed(paper.building, 3) + " |\n";
    unknown += std::string("| ") + name + " | " + Percent(a.evaluation.known_rejected_rate) +
               " | " + Percent(a.evaluation.detection_rate) + " | " +
               Percent(b.evaluation.known_rejected_rate) + " | " +
               Percent(b.evaluation.detection_rate) + " |\n";
    if (a.kind == ClassifierKind::kCnn) {
      WriteFileAtomic(out + "/confusion_cross_floor.csv", ConfusionCsv(a.evaluation.closed_set));
      WriteFileAtomic(out + "/confusion_cross_building.csv", ConfusionCsv(b.evaluation.closed_set));
    }
  }
  WriteFileAtomic(out + "/table.csv", csv);
  std::ostringstream md;
  md << "# Surface classification" << (options.quick ? " (quick)" : "") << "\n\n"
     << "Seed " << options.seed << ". Training: office building s" << office_seed << " floors";
  for (int f : plan.train_floors) md << " " << f;
  md << " (" << train_data.ToString() << "). Cross-floor: its floor " << plan.test_floor << " ("
     << floor_data.ToString() << "). Cross-building: rooms building s" << rooms_seed << " ("
     << building_data.ToString() << ").\n\n"
     << "Accuracy and macro-F1 on the known classes (most probable class):\n\n"
     << table << "\nOut-of-set objects (class other, never trained on) at the unknown "
     << "threshold 0.92 (milliMap: over 96 % detected, under 2.2 % false negatives; RSA and "
     << "SVM give one-hot outputs and never say unknown):\n\n"
     << unknown << "\nCNN confusion, cross-floor:\n\n"
     << ConfusionMarkdown(rows[0].evaluation.closed_set) << "\nCNN confusion, cross-building:\n\n"
     << ConfusionMarkdown(rows[1].evaluation.closed_set) << "\nSOI-width sweep (CNN, "
     << cnn_hyper.dump() << "):\n\n"
     << sweep_md;
  WriteFileAtomic(out + "/table.md", md.str());
  summary["quick"] = options.quick;
  summary["seed"] = options.seed;
  summary["results"] = results;
  summary["width_sweep"] = sweep_json;
  summary["selection"] = selections;
  WriteFileAtomic(out + "/summary.json", summary.dump(2) + "\n");
  return summary;
}

}  // namespace millimap::tools
