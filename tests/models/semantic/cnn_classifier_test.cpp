#include "models/semantic/cnn_classifier.h"

#include <gtest/gtest.h>

#include <cmath>

#include "models/semantic/surface_model.h"
#include "tests/models/semantic/synthetic_sois.h"

namespace millimap::models {
namespace {

// The plain forward pass (cnn_inference.h) gives libtorch's probabilities, at SOI widths from
// the sweep's ends (1: kernel 3 pads both sides of a single bin) to the default 6 and beyond.
TEST(CnnClassifier, PlainForwardPassMatchesLibtorch) {
  for (int width : {1, 2, 6, 9}) {
    SoiDataset data = testing::SyntheticSois(3, 4, 11);
    for (SoiSample& s : data.samples) s.soi.resize(static_cast<size_t>(width), 30.0f);
    data.options.width = width;
    FeatureMatrix x = SoiFeatures(data);
    std::vector<float> mean, sd;
    FitStandardiser(x, &mean, &sd);
    x = ApplyStandardiser(x, mean, sd);
    std::vector<int> labels;
    for (const SoiSample& s : data.samples) labels.push_back(KnownClassIndex(s.label));
    CnnClassifier cnn(Json{{"epochs", 3}});
    cnn.Train(x, labels, 4, 5);
    EXPECT_EQ(cnn.NumParameters(), 32 * 3 + 32 + 2 * (32 * 32 * 3 + 32) + 4 * 32 * width + 4);
    const std::vector<float> plain = cnn.Predict(x), torch = cnn.PredictLibtorch(x);
    ASSERT_EQ(plain.size(), torch.size());
    for (size_t i = 0; i < plain.size(); ++i) {
      EXPECT_NEAR(plain[i], torch[i], 1e-5) << "width " << width << " output " << i;
    }
    double row_sum = 0;
    for (int c = 0; c < 4; ++c) row_sum += plain[static_cast<size_t>(c)];
    EXPECT_NEAR(row_sum, 1.0, 1e-6);
  }
}

}  // namespace
}  // namespace millimap::models
