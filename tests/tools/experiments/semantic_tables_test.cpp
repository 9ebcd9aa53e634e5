// The surface experiment's tables (tools/experiments/semantic_tables.h) from evaluations made by
// hand: every figure lands in its column beside the paper's.

#include "tools/experiments/semantic_tables.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace millimap::experiments {
namespace {

using models::ClassifierKind;

// Two known classes; truth wall, wall, wall, door; predicted wall, door, unknown, door.
ClassificationReport Report() {
  return MakeReport({0, 0, 0, 1}, {0, 1, kUnknownLabel, 1}, {"wall", "door"});
}

models::SurfaceEvaluation Evaluation(double accuracy, double detection) {
  models::SurfaceEvaluation e;
  e.closed_set.accuracy = accuracy;
  e.closed_set.macro_f1 = accuracy - 0.1;
  e.open_set.accuracy = accuracy - 0.2;
  e.known_rejected_rate = 0.025;
  e.out_of_set = 40;
  e.detection_rate = detection;
  e.auroc = 0.7;
  e.stops.closed_set.accuracy = accuracy + 0.01;
  e.stops.closed_set.macro_f1 = accuracy - 0.05;
  e.stops.known_rejected_rate = 0.05;
  e.stops.detection_rate = detection + 0.25;
  e.stops.auroc = 0.8;
  e.stops.detection_at_5pct = 0.6;
  return e;
}

TEST(ConfusionTables, CountTruthAgainstPredictionWithAnUnknownColumn) {
  EXPECT_EQ(ConfusionCsv(Report()), "truth,wall,door,unknown\nwall,1,1,1\ndoor,0,1,0\n");
  EXPECT_EQ(ConfusionMarkdown(Report()),
            "| truth \\ predicted | wall | door |\n|---|---|---|\n| wall | 1 | 1 |\n"
            "| door | 0 | 1 |\n");
}

TEST(TabulateClassifiers, PutsEachFigureInItsColumnBesideThePapers) {
  const ClassifierTables t = TabulateClassifiers(
      {{ClassifierKind::kCnn, "cross_floor", Evaluation(0.95, 0.5), "", true},
       {ClassifierKind::kCnn, "cross_building", Evaluation(0.85, 0.25), "", true},
       {ClassifierKind::kCnn, "cross_floor", Evaluation(0.9, 0.5), "cnn_oe", false},
       {ClassifierKind::kCnn, "cross_building", Evaluation(0.8, 0.5), "cnn_oe", false}});
  EXPECT_EQ(t.csv.substr(0, t.csv.find('\n')),
            "classifier,split,accuracy,macro_f1,open_set_accuracy,known_called_unknown,"
            "out_of_set,out_of_set_detected,auroc,stop_accuracy,stop_macro_f1,"
            "stop_known_called_unknown,stop_out_of_set_detected,stop_auroc,"
            "stop_detected_at_5pct_rejected,paper_accuracy");
  EXPECT_NE(t.csv.find("\ncnn,cross_floor,0.950,0.850,0.750,0.025,40,0.500,0.700,0.960,0.900,"
                       "0.050,0.750,0.800,0.600,0.920\n"),
            std::string::npos)
      << t.csv;
  EXPECT_NE(t.csv.find("\ncnn,cross_building,0.850,0.750,0.650,0.025,40,0.250,"), std::string::npos)
      << t.csv;
  EXPECT_NE(t.csv.find(",0.600,\n"), std::string::npos) << "no paper figure for cnn_oe";
  EXPECT_NE(
      t.accuracy_md.find("| cnn | 0.950 | 0.850 | 0.960 | 0.900 | 0.850 | 0.750 | 0.860 | 0.800 | "
                         "0.920 / 0.800 |"),
      std::string::npos)
      << t.accuracy_md;
  EXPECT_NE(t.accuracy_md.find("| cnn_oe | 0.900 |"), std::string::npos) << t.accuracy_md;
  EXPECT_NE(t.accuracy_md.find("not in the paper |"), std::string::npos) << t.accuracy_md;
  EXPECT_NE(
      t.unknown_md.find(
          "| cnn | cross-building | 2.5 % | 25.0 % | 0.700 | 5.0 % | 50.0 % | 0.800 | 60.0 % |"),
      std::string::npos)
      << t.unknown_md;
  ASSERT_EQ(t.results.size(), 4u);
  EXPECT_EQ(t.results[1].at("split"), "cross_building");
  EXPECT_EQ(t.results[2].at("classifier"), "cnn_oe");
}

TEST(TabulateClassifiers, RejectsRowsThatAreNotFloorThenBuildingPairs) {
  EXPECT_THROW(TabulateClassifiers({{ClassifierKind::kCnn, "cross_floor", {}, "", true}}),
               std::invalid_argument);
  EXPECT_THROW(TabulateClassifiers({{ClassifierKind::kCnn, "cross_building", {}, "", true},
                                    {ClassifierKind::kCnn, "cross_floor", {}, "", true}}),
               std::invalid_argument);
  EXPECT_THROW(TabulateClassifiers({{ClassifierKind::kCnn, "cross_floor", {}, "", true},
                                    {ClassifierKind::kMlp, "cross_building", {}, "", true}}),
               std::invalid_argument);
}

TEST(PaperSurfaceAccuracy, HasEveryClassifier) {
  for (const ClassifierKind kind : models::AllClassifierKinds()) {
    EXPECT_EQ(PaperSurfaceAccuracy().count(kind), 1u) << models::ToString(kind);
  }
  EXPECT_DOUBLE_EQ(PaperSurfaceAccuracy().at(ClassifierKind::kCnn).floor, 0.92);
}

}  // namespace
}  // namespace millimap::experiments
