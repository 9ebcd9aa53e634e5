#pragma once
// Symmetric cosine-sum windows of N points, as TI's mmWave demos generate them
// (MmwDemo_genWindow, phi = 2 pi / (N - 1)):
//   w_n = a0 - a1 cos(phi n) + a2 cos(2 phi n),  n = 0 .. N - 1.
// Hann: (0.5, 0.5, 0); Blackman: (0.42, 0.5, 0.08) (Harris, Proc. IEEE 66(1), 1978).

#include <vector>

namespace millimap {

struct CosineWindow {
  double a0 = 0.5;
  double a1 = 0.5;
  double a2 = 0.0;
};

constexpr CosineWindow kHannWindow{0.5, 0.5, 0.0};
constexpr CosineWindow kBlackmanWindow{0.42, 0.5, 0.08};

// The window's N samples (N = 1: a single 1).
std::vector<float> WindowSamples(const CosineWindow& window, int n);
// Hann window of `n` points.
std::vector<float> HannWindow(int n);
// SNR gain of windowing relative to a rectangular window: (sum w)^2 / (N sum w^2).
double WindowSnrGain(const std::vector<float>& w);

}  // namespace millimap
