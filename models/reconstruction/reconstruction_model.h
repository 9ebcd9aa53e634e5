#pragma once
// A trained reconstruction generator for inference, torch-free: radar, trajectory and (for a
// model of three input channels) radar-hit patches in, dense map patches out (map_saver
// pixels), on the CPU.

#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <vector>

#include "models/options/model_sidecar.h"

namespace millimap::models {

class ReconstructionModel {
 public:
  // The generator of `model_dir` (generator.pt) with the architecture its `sidecar` states
  // (tools/config LoadModelSidecar reads it). InputError naming the file when the weights are
  // missing, truncated or of another architecture.
  static ReconstructionModel Load(const std::string& model_dir, const ModelSidecar& sidecar);

  ReconstructionModel(ReconstructionModel&&) noexcept;
  ReconstructionModel& operator=(ReconstructionModel&&) noexcept;
  ~ReconstructionModel();

  int patch_size() const;
  const ModelSidecar& sidecar() const;
  bool uses_radar_hits() const;  // the generator has a third input channel

  // One map patch per input: `radar` (map_saver pixels), `trajectory` (255 on the path, 0
  // elsewhere) and `radar_hits` (HitPixel values; read only when uses_radar_hits(), and may then
  // not be empty), CV_8UC1 of patch_size square, as the dataset's A image holds them. Inferred
  // `batch` at a time, on the threads set by SetThreads. InputError for a wrong patch.
  std::vector<cv::Mat> Reconstruct(const std::vector<cv::Mat>& radar,
                                   const std::vector<cv::Mat>& trajectory,
                                   const std::vector<cv::Mat>& radar_hits, int batch = 16) const;

  // libtorch's intra-op threads for this process.
  static void SetThreads(int threads);

 private:
  struct Impl;
  explicit ReconstructionModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace millimap::models
