#include "models/map_prior.h"

#include <stdexcept>

#include "models/map_prior_loss.h"

namespace millimap::models {
namespace {

torch::Tensor ToTensor(const cv::Mat& image) {
  cv::Mat f;
  if (image.type() == CV_8UC1) {
    image.convertTo(f, CV_32F, 1.0 / 255.0);
  } else if (image.type() == CV_32FC1) {
    f = image.isContinuous() ? image : image.clone();
  } else {
    throw std::invalid_argument("MapPriorDistance expects CV_8UC1 or CV_32FC1 images");
  }
  return torch::from_blob(f.data, {1, 1, f.rows, f.cols}, torch::kFloat32).clone();
}

}  // namespace

double MapPriorDistance(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size()) throw std::invalid_argument("MapPriorDistance: images differ in size");
  torch::NoGradGuard no_grad;
  return MapPriorLoss(ToTensor(a), ToTensor(b)).item<double>();
}

std::string TorchVersion() { return TORCH_VERSION; }

}  // namespace millimap::models
