// `millimap upsample`: RadarHD-layout radar images to lidar-like images with a trained upsampler
// (models/upsampler/upsampling.h), real images or simulated ones alike.
//
//   millimap upsample [--model MODEL_DIR] --radar DIR --out OUT [--threads 1]
//
// Reads every R_<traj>_<i>.png in DIR (any trajectory ids). For each i that has the model's
// history (40) of predecessors in its trajectory, writes OUT/L_<traj>_<i>.png: 256 x 512 polar,
// 8-bit, 255 at each predicted point. A bad image (not PNG, wrong size) or a gap in a
// trajectory's frames is one line naming the file, exit 2, before anything is written.

#include <filesystem>
#include <memory>
#include <string>

#include "mapping/radarhd/radarhd_names.h"
#include "mapping/radarhd/radarhd_sequences.h"
#include "models/upsampler/upsampling.h"
#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/core/log.h"
#include "sim/core/progress.h"
#include "tools/cli/threads_flag.h"
#include "tools/config/train_config.h"
#include "tools/model_commands/model_commands.h"

namespace millimap::tools {
namespace {

struct UpsampleFlags {
  std::string model = DefaultUpsamplerDir(), radar, out;
  int threads = 1;
};

cv::Mat ReadRadarImage(const std::string& path) {
  cv::Mat image = ReadImage(path);
  RequireInput(image.rows == 256 && image.cols == 64 && image.channels() == 1, path,
               "expected a 256 x 64 grey radar image (RadarHD's), got " +
                   std::to_string(image.rows) + " x " + std::to_string(image.cols) + " with " +
                   std::to_string(image.channels()) + " channels");
  return image.isContinuous() ? image : image.clone();
}

void RunUpsample(const UpsampleFlags& flags) {
  const models::ModelSidecar sidecar =
      config::LoadModelSidecar(flags.model, models::ModelKind::kUpsampler);
  const models::UpsamplerModel model = models::UpsamplerModel::Load(flags.model, sidecar);
  models::UpsamplerModel::SetThreads(flags.threads);
  const std::vector<mapping::RadarhdSequence> sequences =
      mapping::ReadRadarhdSequences(flags.radar);
  // Every image is read and checked before the first is written.
  std::vector<std::vector<cv::Mat>> images(sequences.size());
  size_t outputs = 0;
  for (size_t s = 0; s < sequences.size(); ++s) {
    for (const std::string& path : sequences[s].paths) images[s].push_back(ReadRadarImage(path));
    if (images[s].size() > size_t(model.history())) {
      outputs += images[s].size() - model.history();
    }
  }
  CreateDirectories(flags.out);
  Progress progress("upsample " + flags.radar, outputs);
  for (size_t s = 0; s < sequences.size(); ++s) {
    const int h = model.history();
    for (size_t k = h; k < images[s].size(); ++k) {
      const std::vector<cv::Mat> frames(images[s].begin() + (k - h), images[s].begin() + k + 1);
      const long index = sequences[s].first_index + long(k);
      WriteImage(flags.out + "/" + mapping::RadarhdFileName('L', sequences[s].trajectory, index),
                 model.Upsample(frames));
      progress.Advance();
    }
  }
  progress.Finish();
  MM_LOG_INFO("{}: {} lidar-like images from {} trajectories into {} (threshold {})", flags.radar,
              outputs, sequences.size(), flags.out, sidecar.threshold);
}

}  // namespace

void AddUpsampleCommand(CLI::App& app, CommandContext& /*context*/) {
  auto flags = std::make_shared<UpsampleFlags>();
  CLI::App* cmd = app.add_subcommand(
      "upsample", "RadarHD radar images (R_<traj>_<i>.png) to lidar-like images with a model");
  cmd->add_option("--model", flags->model,
                  "Upsampler model directory (default: the shipped one, "
                  "models/pretrained/upsampler)");
  cmd->add_option("--radar", flags->radar, "Folder of R_<traj>_<i>.png radar images")->required();
  cmd->add_option("--out", flags->out, "Folder for the L_<traj>_<i>.png images")->required();
  AddThreadsFlag(cmd, &flags->threads, "Inference threads");
  cmd->callback([flags] { RunUpsample(*flags); });
}

}  // namespace millimap::tools
