#include "models/reconstruction/reconstruction_model.h"

#include <cstring>
#include <stdexcept>

#include "models/reconstruction/checkpoint.h"
#include "models/reconstruction/generator.h"
#include "models/reconstruction/patch_dataset.h"
#include "models/reconstruction/patch_scoring.h"
#include "models/reconstruction/training_common.h"
#include "sim/core/error.h"

namespace millimap::models {

struct ReconstructionModel::Impl {
  ModelSidecar sidecar;
  std::shared_ptr<Generator> generator;
};

ReconstructionModel::ReconstructionModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ReconstructionModel::ReconstructionModel(ReconstructionModel&&) noexcept = default;
ReconstructionModel& ReconstructionModel::operator=(ReconstructionModel&&) noexcept = default;
ReconstructionModel::~ReconstructionModel() = default;

ReconstructionModel ReconstructionModel::Load(const std::string& model_dir,
                                              const ModelSidecar& sidecar) {
  auto impl = std::make_unique<Impl>();
  impl->sidecar = sidecar;
  const GeneratorOptions& g = sidecar.options.generator;
  RequireInput((g.input_channels == 2 || g.input_channels == 3) && g.output_channels == 1,
               SidecarPath(model_dir),
               "expected a generator of 2 input channels (radar, trajectory) or 3 (and radar "
               "hits) and 1 output");
  try {
    impl->generator = MakeGenerator(g);
    LoadModule(*impl->generator, model_dir + "/" + kGeneratorFile, "generator");
  } catch (const c10::Error& e) {
    throw std::runtime_error("libtorch: " + FirstLine(e.what()));
  }
  impl->generator->eval();
  return ReconstructionModel(std::move(impl));
}

int ReconstructionModel::patch_size() const { return impl_->sidecar.options.generator.patch_size; }

const ModelSidecar& ReconstructionModel::sidecar() const { return impl_->sidecar; }

bool ReconstructionModel::uses_radar_hits() const {
  return impl_->sidecar.options.generator.input_channels == 3;
}

std::vector<cv::Mat> ReconstructionModel::Reconstruct(const std::vector<cv::Mat>& radar,
                                                      const std::vector<cv::Mat>& trajectory,
                                                      const std::vector<cv::Mat>& radar_hits,
                                                      int batch) const {
  RequireInput(radar.size() == trajectory.size(), "Reconstruct",
               "expected one trajectory patch per radar patch");
  const int channels = uses_radar_hits() ? 3 : 2;
  RequireInput(channels == 2 || radar_hits.size() == radar.size(), "Reconstruct",
               "expected one radar-hit patch per radar patch: the model reads the radar's hits");
  const int size = patch_size();
  const int64_t n = static_cast<int64_t>(radar.size());
  torch::Tensor pixels = torch::empty({n, channels, size, size}, torch::kUInt8);
  uint8_t* out = pixels.data_ptr<uint8_t>();
  const size_t plane = static_cast<size_t>(size) * size;
  for (int64_t i = 0; i < n; ++i) {
    const cv::Mat* layers[3] = {&radar[i], &trajectory[i],
                                channels == 3 ? &radar_hits[i] : nullptr};
    for (int c = 0; c < channels; ++c) {
      const cv::Mat& layer = *layers[c];
      RequireInput(layer.type() == CV_8UC1 && layer.rows == size && layer.cols == size,
                   "Reconstruct", "patch " + std::to_string(i) + ": expected CV_8UC1 of " +
                                      std::to_string(size) + " x " + std::to_string(size));
      for (int r = 0; r < size; ++r) {
        std::memcpy(out + (channels * i + c) * plane + static_cast<size_t>(r) * size, layer.ptr(r),
                    size);
      }
    }
  }
  try {
    return GenerateMaps(*impl_->generator, EncodeMaps(pixels), std::max(1, batch));
  } catch (const c10::Error& e) {
    throw std::runtime_error("libtorch: " + FirstLine(e.what()));
  }
}

void ReconstructionModel::SetThreads(int threads) { torch::set_num_threads(std::max(1, threads)); }

}  // namespace millimap::models
