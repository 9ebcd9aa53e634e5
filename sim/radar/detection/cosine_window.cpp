#include "sim/radar/detection/cosine_window.h"

#include <cmath>

namespace millimap {

std::vector<float> WindowSamples(const CosineWindow& window, int n) {
  std::vector<float> w(n, 1.0f);
  if (n < 2) return w;
  const double phi = 2.0 * M_PI / (n - 1);
  for (int i = 0; i < n; ++i) {
    w[i] = static_cast<float>(window.a0 - window.a1 * std::cos(phi * i) +
                              window.a2 * std::cos(2 * phi * i));
  }
  return w;
}

std::vector<float> HannWindow(int n) { return WindowSamples(kHannWindow, n); }

double WindowSnrGain(const std::vector<float>& w) {
  double sum = 0, sum_sq = 0;
  for (float x : w) {
    sum += x;
    sum_sq += double(x) * x;
  }
  return sum * sum / (w.size() * sum_sq);
}

}  // namespace millimap
