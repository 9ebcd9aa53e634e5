#pragma once
// The forward pass of the surface CNN (cnn_classifier.h) in plain C++, for inference: the
// network libtorch trained, with its weights copied out, evaluated one SOI at a time without the
// framework's per-operator dispatch (which costs tens of microseconds on a 6-bin input, where
// the arithmetic is about 40,000 multiply-adds). Layers as in libtorch: Conv1d with zero
// padding (kernel - 1) / 2, bias, ELU (alpha 1); the dense layer on the channel-major flattened
// activations; softmax. Each convolution is one Eigen matrix product over the input's shifted
// copies (im2col), and ELU is vectorised. Tests check it against libtorch's forward.

#include <vector>

namespace millimap::models {

struct CnnWeights {
  int width = 0, classes = 0, kernel = 3, filters = 32;
  std::vector<float> conv_weight[3];  // [filters][in][kernel]; in = 1 for the first layer
  std::vector<float> conv_bias[3];    // [filters]
  std::vector<float> dense_weight;    // [classes][filters * width]
  std::vector<float> dense_bias;      // [classes]
};

// Class probabilities of `rows` SOIs of `weights.width` values each (standardised), appended
// row by row to `out`.
void CnnForward(const CnnWeights& weights, const float* soi, int rows, std::vector<float>* out);

}  // namespace millimap::models
