#include "models/semantic/surface_classifier.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "models/semantic/rsa_classifier.h"
#include "models/semantic/stop_probabilities.h"
#include "models/semantic/surface_evaluation.h"
#include "models/semantic/surface_training.h"
#include "sim/core/error.h"
#include "tests/models/semantic/synthetic_sois.h"
#include "tests/support/test_folder.h"

namespace millimap::models {
namespace {

class EveryClassifier : public ::testing::TestWithParam<ClassifierKind> {};

TEST_P(EveryClassifier, TrainsOnASmallSetAndBeatsChanceByFar) {
  // 8 stops per class for training, 4 other stops per class for testing: chance is 0.25.
  const SoiDataset train = testing::SyntheticSois(8, 10, 1);
  const SoiDataset test = testing::SyntheticSois(4, 10, 2);
  SurfaceTrainingOptions options;
  options.kind = GetParam();
  options.folds = 4;
  options.quick = true;
  const SurfaceTrainingResult result = TrainSurfaceModel(train, options);
  EXPECT_GT(result.validation.accuracy, 0.7) << ToString(GetParam());
  const SurfaceEvaluation e = EvaluateSurfaceModel(result.model, test);
  EXPECT_GT(e.closed_set.accuracy, 0.8) << ToString(GetParam());
  EXPECT_GT(e.closed_set.macro_f1, 0.75) << ToString(GetParam());
}

TEST_P(EveryClassifier, CheckpointRoundTripGivesIdenticalOutputs) {
  const SoiDataset train = testing::SyntheticSois(4, 5, 3);
  const SurfaceModel model = TrainFixedSurfaceModel(
      train, GetParam(), HyperparameterGrid(GetParam(), true).front(), 7, 0.92);
  const std::string dir = testing::TestFolder() + "/model";
  model.Save(dir);
  const SurfaceModel back = SurfaceModel::Load(dir);
  EXPECT_EQ(back.info().kind, GetParam());
  const FeatureMatrix x = SoiFeatures(testing::SyntheticSois(2, 5, 4));
  EXPECT_EQ(back.Probabilities(x), model.Probabilities(x));
  // The same seed trains the same model.
  const SurfaceModel again = TrainFixedSurfaceModel(
      train, GetParam(), HyperparameterGrid(GetParam(), true).front(), 7, 0.92);
  EXPECT_EQ(again.Probabilities(x), model.Probabilities(x));
}

INSTANTIATE_TEST_SUITE_P(Kinds, EveryClassifier,
                         ::testing::Values(ClassifierKind::kCnn, ClassifierKind::kRsa,
                                           ClassifierKind::kKnn, ClassifierKind::kSvm,
                                           ClassifierKind::kRf, ClassifierKind::kMlp),
                         [](const auto& info) { return std::string(ToString(info.param)); });

TEST(SurfaceClassifier, RsaThresholdsSeparateThePeakLevels) {
  // Peaks: door 52, wall 58, glass 64, lift 76 (+-2 per stop): thresholds between them, in
  // that order.
  RsaClassifier rsa;
  const SoiDataset train = testing::SyntheticSois(10, 10, 5, 0.5);
  std::vector<int> labels;
  for (const SoiSample& s : train.samples) labels.push_back(KnownClassIndex(s.label));
  rsa.Train(SoiFeatures(train), labels, 4, 0);
  EXPECT_EQ(rsa.order(), (std::vector<int>{1, 0, 2, 3}));
  ASSERT_EQ(rsa.thresholds().size(), 3u);
  EXPECT_NEAR(rsa.thresholds()[0], 55, 2.5);
  EXPECT_NEAR(rsa.thresholds()[1], 61, 2.5);
  EXPECT_NEAR(rsa.thresholds()[2], 70, 3.5);
}

TEST(SurfaceClassifier, UnknownUnderTheThreshold) {
  // Decide: the most probable class, or unknown when its probability is under 0.92.
  SurfaceModelInfo info;
  info.soi.width = 6;
  info.unknown_threshold = 0.92;
  const SurfaceModel model(info, MakeClassifier(ClassifierKind::kRsa));
  const std::vector<float> p = {0.95f, 0.03f, 0.01f, 0.01f,   // wall
                                0.50f, 0.45f, 0.03f, 0.02f,   // unknown
                                0.00f, 0.00f, 0.08f, 0.92f,   // lift (at the threshold)
                                0.02f, 0.91f, 0.05f, 0.02f};  // unknown
  EXPECT_EQ(model.Decide(p), (std::vector<int>{0, kUnknownLabel, 3, kUnknownLabel}));
}

TEST(SurfaceClassifier, OutOfSetSamplesCountedAsDetectedWhenUnknown) {
  // A KNN (k = 5) on the four classes, tested on stops of the four and of "other" (a flat
  // slope no class has): the other samples are counted apart, detected when called unknown;
  // known test stops, close to their class, get 5 of 5 votes and are seldom rejected.
  const SoiDataset train = testing::SyntheticSois(6, 10, 6, 0.5);
  const SoiDataset test = testing::SyntheticSois(3, 10, 7, 0.5, true);
  SurfaceModel model = TrainFixedSurfaceModel(train, ClassifierKind::kKnn, {{"k", 5}}, 1, 0.92);
  const SurfaceEvaluation e = EvaluateSurfaceModel(model, test);
  EXPECT_EQ(e.out_of_set, 30);
  EXPECT_EQ(e.closed_set.samples, 120);
  EXPECT_LE(e.known_rejected_rate, 0.1);
  EXPECT_EQ(e.open_set.unknown, e.known_rejected);
  // Raising the threshold above 1 makes everything unknown.
  model.info().unknown_threshold = 1.01;
  const SurfaceEvaluation all = EvaluateSurfaceModel(model, test);
  EXPECT_EQ(all.out_of_set_detected, 30);
  EXPECT_EQ(all.known_rejected, 120);
}

TEST(SurfaceClassifier, AnEmptyClassOrTooFewStopsIsBadInput) {
  SoiDataset data = testing::SyntheticSois(6, 3, 8);
  SurfaceTrainingOptions options;
  options.kind = ClassifierKind::kKnn;
  options.quick = true;
  options.folds = 7;
  try {
    TrainSurfaceModel(data, options);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("6 stops"), std::string::npos) << e.what();
  }
  data.samples.erase(
      std::remove_if(data.samples.begin(), data.samples.end(),
                     [](const SoiSample& s) { return s.label == SemanticClass::kGlass; }),
      data.samples.end());
  options.folds = 3;
  try {
    TrainSurfaceModel(data, options);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("class 'glass': no samples"), std::string::npos)
        << e.what();
  }
}

TEST(SurfaceClassifier, UnknownHyperparameterIsBadInput) {
  EXPECT_THROW(MakeClassifier(ClassifierKind::kKnn, {{"neighbours", 3}}), InputError);
  EXPECT_THROW(MakeClassifier(ClassifierKind::kCnn, {{"kernel", 4}}), InputError);
}

}  // namespace
}  // namespace millimap::models

namespace millimap::models {
namespace {

TEST(SurfaceStops, AStopIsTheMeanOfItsProfilesProbabilities) {
  SoiDataset data;
  for (int group : {0, 0, 1, 0}) {
    SoiSample s;
    s.group = group;
    data.samples.push_back(s);
  }
  const std::vector<float> p = {0.9f, 0.1f, 0.0f, 0.0f,   // stop 0
                                0.5f, 0.5f, 0.0f, 0.0f,   // stop 0
                                0.0f, 0.0f, 0.2f, 0.8f,   // stop 1
                                0.1f, 0.9f, 0.0f, 0.0f};  // stop 0
  const std::vector<StopProbabilities> stops = CombineStops(data, p, 4);
  ASSERT_EQ(stops.size(), 2u);
  EXPECT_EQ(stops[0].rows, (std::vector<size_t>{0, 1, 3}));
  EXPECT_NEAR(stops[0].mean[0], 0.5, 1e-6);
  EXPECT_NEAR(stops[0].mean[1], 0.5, 1e-6);
  EXPECT_EQ(stops[0].best, 0u);  // the first of a tie
  EXPECT_NEAR(stops[0].confidence, 0.5, 1e-6);
  EXPECT_EQ(stops[1].best, 3u);
  EXPECT_NEAR(stops[1].confidence, 0.8, 1e-6);
}

TEST(SurfaceStops, EvaluationReportsStopsBesideSamples) {
  const SoiDataset train = testing::SyntheticSois(6, 10, 6, 0.5);
  const SoiDataset test = testing::SyntheticSois(3, 10, 7, 0.5, true);
  const SurfaceModel model =
      TrainFixedSurfaceModel(train, ClassifierKind::kKnn, {{"k", 5}}, 1, 0.92);
  const SurfaceEvaluation e = EvaluateSurfaceModel(model, test);
  EXPECT_EQ(e.stops.closed_set.samples, 12);  // 3 known stops of each of 4 classes
  EXPECT_EQ(e.stops.out_of_set, 3);
  EXPECT_GE(e.stops.closed_set.accuracy, e.closed_set.accuracy - 1e-9);  // votes help
  EXPECT_GE(e.stops.auroc, 0.0);
  EXPECT_LE(e.stops.auroc, 1.0);
  const Json j = e.ToJson();
  EXPECT_EQ(j["stops"]["out_of_set"], 3);
  EXPECT_TRUE(j["stops"].contains("detection_at_5pct_rejected"));
}

TEST(SurfaceStops, OutlierExposureTeachesTheCnnToDoubtOutOfSetSamples) {
  // Trained with outliers of the "other" shape (a flat slope), the CNN's confidence on new
  // stops of that shape falls under the threshold; without them, it calls them something.
  const SoiDataset train = testing::SyntheticSois(8, 10, 11, 1.0, true);
  const SoiDataset test = testing::SyntheticSois(4, 10, 12, 1.0, true);
  const Json hyper = {{"epochs", 30}};
  const SurfaceModel plain =
      TrainFixedSurfaceModel(train, ClassifierKind::kCnn, hyper, 3, 0.92, false);
  const SurfaceModel exposed =
      TrainFixedSurfaceModel(train, ClassifierKind::kCnn, hyper, 3, 0.92, true);
  const SurfaceEvaluation a = EvaluateSurfaceModel(plain, test);
  const SurfaceEvaluation b = EvaluateSurfaceModel(exposed, test);
  EXPECT_EQ(b.stops.out_of_set, 4);
  EXPECT_GT(b.stops.detection_rate, a.stops.detection_rate);
  EXPECT_GE(b.stops.detection_rate, 0.75);
  EXPECT_GT(b.auroc, a.auroc);
  EXPECT_GT(b.closed_set.accuracy, 0.9);  // the known classes are still told apart
}

}  // namespace
}  // namespace millimap::models

namespace millimap::models {
namespace {

TEST(SurfaceTraining, FoldsGivenPerRunHoldEachRunOutWhole) {
  // Two "buildings": even stops in run 0, odd ones in run 1; one fold each.
  SoiDataset data = testing::SyntheticSois(6, 5, 21, 0.5);
  data.runs = {"a", "b"};
  for (SoiSample& s : data.samples) s.run = s.group % 2;
  SurfaceTrainingOptions options;
  options.kind = ClassifierKind::kKnn;
  options.folds = 2;
  options.quick = true;
  options.fold_of_run = {0, 1};
  const SurfaceTrainingResult result = TrainSurfaceModel(data, options);
  EXPECT_EQ(result.validation.samples, 120);  // every sample predicted out of its own fold
  EXPECT_GT(result.validation.accuracy, 0.8);
  options.fold_of_run = {0, 2};
  EXPECT_THROW(TrainSurfaceModel(data, options), InputError);
}

}  // namespace
}  // namespace millimap::models
