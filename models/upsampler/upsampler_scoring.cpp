#include "models/upsampler/upsampler_scoring.h"

#include <algorithm>

#include "mapping/radar_run_stats.h"
#include "mapping/radarhd/polar_point_sets.h"
#include "sim/core/parallel_for.h"

namespace millimap::models {

torch::Tensor PredictProbabilities(UpsamplerNet& net, const UpsamplerFrames& frames,
                                   const std::vector<int64_t>& indices, int history, int batch) {
  torch::InferenceMode no_grad;
  const bool was_training = net->is_training();
  net->eval();
  std::vector<torch::Tensor> out;
  for (size_t first = 0; first < indices.size(); first += batch) {
    const size_t last = std::min(indices.size(), first + size_t(batch));
    const std::vector<int64_t> part(indices.begin() + first, indices.begin() + last);
    out.push_back(torch::sigmoid(net->forward(RadarBatch(frames, part, history))));
  }
  net->train(was_training);
  return out.empty() ? torch::empty({0, 1, 256, 512}) : torch::cat(out);
}

cv::Mat ThresholdImage(const torch::Tensor& probabilities, double threshold) {
  const torch::Tensor on =
      probabilities.ge(threshold).to(torch::kUInt8).mul(255).reshape({256, 512}).contiguous();
  return cv::Mat(256, 512, CV_8UC1, on.data_ptr<uint8_t>()).clone();
}

ThresholdScore BestThreshold(const torch::Tensor& probabilities, const UpsamplerFrames& frames,
                             const std::vector<int64_t>& indices,
                             const std::vector<double>& thresholds, int threads) {
  const size_t n = indices.size(), t = thresholds.size();
  std::vector<double> chamfer(n * t), mhd(n * t);
  ParallelFor(0, n, threads, [&](size_t i) {
    const torch::Tensor label = frames.lidar[indices[i]].mul(255).contiguous();
    const cv::Mat truth(256, 512, CV_8UC1, label.data_ptr<uint8_t>());
    const std::vector<Eigen::Vector2d> b = mapping::PolarImagePoints(truth);
    for (size_t k = 0; k < t; ++k) {
      const mapping::PointSetDistance d = mapping::ComparePointSets(
          mapping::PolarImagePoints(ThresholdImage(probabilities[i], thresholds[k])), b);
      chamfer[k * n + i] = d.chamfer_m;
      mhd[k * n + i] = d.modified_hausdorff_m;
    }
  });
  ThresholdScore best;
  best.chamfer_median_m = -1;
  for (size_t k = 0; k < t; ++k) {
    const std::vector<double> c(chamfer.begin() + k * n, chamfer.begin() + (k + 1) * n);
    const std::vector<double> m(mhd.begin() + k * n, mhd.begin() + (k + 1) * n);
    const double median = mapping::Percentile(c, 50);
    if (best.chamfer_median_m < 0 || median < best.chamfer_median_m) {
      best = {thresholds[k], median, mapping::Percentile(m, 50)};
    }
  }
  return best;
}

}  // namespace millimap::models
