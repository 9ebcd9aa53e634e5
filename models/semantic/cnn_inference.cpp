#include "models/semantic/cnn_inference.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace millimap::models {
namespace {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ConstRowMap = Eigen::Map<const RowMatrix>;

// out = elu(W * columns(in) + b): the convolution as one matrix product (im2col). `in` is
// (channels x width), channel-major as libtorch lays out (N, C, W); columns(in) is
// (channels * kernel x width) with row c * kernel + j holding in[c][t + j - pad], zero outside
// [0, width); W is the layer's weight [filters][channels][kernel] read as (filters x
// channels * kernel). ELU (alpha 1) as exp(x) - 1 below 0, vectorised by Eigen.
void ConvElu(const std::vector<float>& w, const std::vector<float>& b, int kernel,
             const RowMatrix& in, RowMatrix* columns, RowMatrix* out) {
  const int channels = static_cast<int>(in.rows()), width = static_cast<int>(in.cols());
  const int filters = static_cast<int>(b.size()), pad = (kernel - 1) / 2;
  columns->setZero(static_cast<Eigen::Index>(channels) * kernel, width);
  for (int c = 0; c < channels; ++c) {
    for (int j = 0; j < kernel; ++j) {
      const int t0 = std::max(0, pad - j), t1 = std::min(width, width + pad - j);
      if (t1 <= t0) continue;
      columns->row(c * kernel + j).segment(t0, t1 - t0) =
          in.row(c).segment(t0 + j - pad, t1 - t0);
    }
  }
  const ConstRowMap weight(w.data(), filters, static_cast<Eigen::Index>(channels) * kernel);
  out->noalias() = weight * *columns;
  out->colwise() += Eigen::Map<const Eigen::VectorXf>(b.data(), filters);
  out->array() = (out->array() > 0).select(out->array(), out->array().exp() - 1.0f);
}

}  // namespace

void CnnForward(const CnnWeights& weights, const float* soi, int rows, std::vector<float>* out) {
  const int w = weights.width, f = weights.filters, k = weights.classes;
  RowMatrix input(1, w), a(f, w), b(f, w), columns;
  const ConstRowMap dense(weights.dense_weight.data(), k, static_cast<Eigen::Index>(f) * w);
  const Eigen::Map<const Eigen::VectorXf> dense_bias(weights.dense_bias.data(), k);
  Eigen::VectorXf logits(k);
  for (int r = 0; r < rows; ++r) {
    input = ConstRowMap(soi + static_cast<size_t>(r) * w, 1, w);
    ConvElu(weights.conv_weight[0], weights.conv_bias[0], weights.kernel, input, &columns, &a);
    ConvElu(weights.conv_weight[1], weights.conv_bias[1], weights.kernel, a, &columns, &b);
    ConvElu(weights.conv_weight[2], weights.conv_bias[2], weights.kernel, b, &columns, &a);
    // The dense layer on the channel-major flattened activations (a's row-major storage).
    logits.noalias() = dense * Eigen::Map<const Eigen::VectorXf>(a.data(), a.size());
    logits += dense_bias;
    // Softmax in double, shifted by the largest logit.
    const double top = logits.maxCoeff();
    double total = 0;
    std::vector<double> e(static_cast<size_t>(k));
    for (int c = 0; c < k; ++c) total += (e[c] = std::exp(static_cast<double>(logits[c]) - top));
    for (int c = 0; c < k; ++c) out->push_back(static_cast<float>(e[c] / total));
  }
}

}  // namespace millimap::models
