#include "models/semantic/cnn_inference.h"

#include <algorithm>
#include <cmath>

namespace millimap::models {
namespace {

// out[f][t] = elu(b[f] + sum_c sum_j w[f][c][j] in[c][t + j - pad]), zero outside [0, width).
void ConvElu(const std::vector<float>& w, const std::vector<float>& b, int in_channels,
             int filters, int kernel, int width, const float* in, float* out) {
  const int pad = (kernel - 1) / 2;
  for (int f = 0; f < filters; ++f) {
    for (int t = 0; t < width; ++t) {
      float sum = b[f];
      for (int c = 0; c < in_channels; ++c) {
        const float* wf = &w[(static_cast<size_t>(f) * in_channels + c) * kernel];
        const float* x = in + static_cast<size_t>(c) * width;
        for (int j = 0; j < kernel; ++j) {
          const int s = t + j - pad;
          if (s >= 0 && s < width) sum += wf[j] * x[s];
        }
      }
      out[static_cast<size_t>(f) * width + t] = sum > 0 ? sum : std::expm1(sum);
    }
  }
}

}  // namespace

void CnnForward(const CnnWeights& weights, const float* soi, int rows, std::vector<float>* out) {
  const int w = weights.width, f = weights.filters, k = weights.classes;
  std::vector<float> a(static_cast<size_t>(f) * w), b(a.size());
  std::vector<double> logits(static_cast<size_t>(k));
  for (int r = 0; r < rows; ++r) {
    const float* x = soi + static_cast<size_t>(r) * w;
    ConvElu(weights.conv_weight[0], weights.conv_bias[0], 1, f, weights.kernel, w, x, a.data());
    ConvElu(weights.conv_weight[1], weights.conv_bias[1], f, f, weights.kernel, w, a.data(),
            b.data());
    ConvElu(weights.conv_weight[2], weights.conv_bias[2], f, f, weights.kernel, w, b.data(),
            a.data());
    double top = -1e300;
    for (int c = 0; c < k; ++c) {
      const float* row = &weights.dense_weight[static_cast<size_t>(c) * f * w];
      float sum = weights.dense_bias[c];
      for (size_t i = 0; i < a.size(); ++i) sum += row[i] * a[i];
      logits[c] = sum;
      top = std::max(top, logits[c]);
    }
    double total = 0;
    for (double& l : logits) total += (l = std::exp(l - top));
    for (double l : logits) out->push_back(static_cast<float>(l / total));
  }
}

}  // namespace millimap::models
