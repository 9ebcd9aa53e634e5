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
  return e;
}

TEST(ConfusionTables, CountTruthAgainstPredictionWithAnUnknownColumn) {
  EXPECT_EQ(ConfusionCsv(Report()), "truth,wall,door,unknown\nwall,1,1,1\ndoor,0,1,0\n");
  EXPECT_EQ(ConfusionMarkdown(Report()),
            "| truth \\ predicted | wall | door |\n|---|---|---|\n| wall | 1 | 1 |\n"
            "| door | 0 | 1 |\n");
}

TEST(TabulateClassifiers, PutsEachFigureInItsColumnBesideThePapers) {
  const ClassifierTables t =
      TabulateClassifiers({{ClassifierKind::kCnn, "cross_floor", Evaluation(0.95, 0.5)},
                           {ClassifierKind::kCnn, "cross_building", Evaluation(0.85, 0.25)}});
  EXPECT_EQ(t.csv,
            "classifier,split,accuracy,macro_f1,open_set_accuracy,known_called_unknown,"
            "out_of_set,out_of_set_detected,paper_accuracy\n"
            "cnn,cross_floor,0.950,0.850,0.750,0.025,40,0.500,0.920\n"
            "cnn,cross_building,0.850,0.750,0.650,0.025,40,0.250,0.800\n");
  EXPECT_NE(t.accuracy_md.find("| cnn | 0.950 | 0.850 | 0.850 | 0.750 | 0.920 / 0.800 |"),
            std::string::npos)
      << t.accuracy_md;
  EXPECT_NE(t.unknown_md.find("| cnn | 2.5 % | 50.0 % | 2.5 % | 25.0 % |"), std::string::npos)
      << t.unknown_md;
  ASSERT_EQ(t.results.size(), 2u);
  EXPECT_EQ(t.results[1].at("split"), "cross_building");
}

TEST(TabulateClassifiers, RejectsRowsThatAreNotFloorThenBuildingPairs) {
  EXPECT_THROW(TabulateClassifiers({{ClassifierKind::kCnn, "cross_floor", {}}}),
               std::invalid_argument);
  EXPECT_THROW(TabulateClassifiers({{ClassifierKind::kCnn, "cross_building", {}},
                                    {ClassifierKind::kCnn, "cross_floor", {}}}),
               std::invalid_argument);
  EXPECT_THROW(TabulateClassifiers({{ClassifierKind::kCnn, "cross_floor", {}},
                                    {ClassifierKind::kMlp, "cross_building", {}}}),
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
