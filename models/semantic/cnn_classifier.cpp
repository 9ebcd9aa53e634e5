#include "models/semantic/cnn_classifier.h"

#include <algorithm>
#include <sstream>

#include "models/semantic/cnn_inference.h"
#include "sim/core/error.h"
#include "sim/core/random.h"

namespace millimap::models {
namespace {

constexpr int kFilters = 32;  // per convolution layer (the paper's 32)

struct SurfaceCnnImpl : torch::nn::Module {
  SurfaceCnnImpl(int width, int classes, int kernel)
      : conv1(register_module("conv1", Conv(1, kernel))),
        conv2(register_module("conv2", Conv(kFilters, kernel))),
        conv3(register_module("conv3", Conv(kFilters, kernel))),
        dense(register_module("dense", torch::nn::Linear(kFilters * width, classes))) {}

  static torch::nn::Conv1d Conv(int in, int kernel) {
    return torch::nn::Conv1d(
        torch::nn::Conv1dOptions(in, kFilters, kernel).stride(1).padding((kernel - 1) / 2));
  }

  // x: (N, 1, W) -> logits (N, classes).
  torch::Tensor forward(torch::Tensor x) {
    x = torch::elu(conv1->forward(x));
    x = torch::elu(conv2->forward(x));
    x = torch::elu(conv3->forward(x));
    return dense->forward(x.flatten(1));
  }

  torch::nn::Conv1d conv1, conv2, conv3;
  torch::nn::Linear dense;
};
TORCH_MODULE(SurfaceCnn);

// One intra-op thread while `work` runs (determinism), then the previous count.
template <typename F>
auto OneThread(F work) {
  struct Restore {
    int threads = torch::get_num_threads();
    ~Restore() { torch::set_num_threads(threads); }
  } restore;
  torch::set_num_threads(1);
  return work();
}

torch::Tensor Inputs(const FeatureMatrix& x) {
  return torch::from_blob(const_cast<float*>(x.values.data()), {x.rows, 1, x.cols},
                          torch::kFloat32);
}

}  // namespace

struct CnnClassifier::Net {
  int width = 0, classes = 0;
  SurfaceCnn module{nullptr};
  CnnWeights weights;  // a copy of the module's, for CnnForward

  void CopyWeights(int kernel) {
    weights.width = width;
    weights.classes = classes;
    weights.kernel = kernel;
    weights.filters = kFilters;
    const auto copy = [](const torch::Tensor& t) {
      const torch::Tensor c = t.detach().contiguous();
      return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
    };
    const torch::nn::Conv1d convs[3] = {module->conv1, module->conv2, module->conv3};
    for (int l = 0; l < 3; ++l) {
      weights.conv_weight[l] = copy(convs[l]->weight);
      weights.conv_bias[l] = copy(convs[l]->bias);
    }
    weights.dense_weight = copy(module->dense->weight);
    weights.dense_bias = copy(module->dense->bias);
  }
};

CnnClassifier::CnnClassifier(const Json& hyperparameters)
    : hyperparameters_(
          {{"epochs", 40}, {"lr", 3e-3}, {"batch", 64}, {"kernel", 3}, {"outlier_weight", 0.5}}),
      net_(std::make_unique<Net>()) {
  for (const auto& [key, value] : hyperparameters.items()) {
    if (!hyperparameters_.contains(key)) {
      throw InputError("cnn hyperparameter '" + key + "': unknown (expected one of " +
                       hyperparameters_.dump() + ")");
    }
    hyperparameters_[key] = value;
  }
  const int kernel = hyperparameters_["kernel"].get<int>();
  if (kernel < 1 || kernel % 2 == 0) throw InputError("cnn hyperparameter 'kernel': expected odd");
}

CnnClassifier::~CnnClassifier() = default;

void CnnClassifier::Train(const FeatureMatrix& x, const std::vector<int>& labels, int num_classes,
                          uint64_t seed) {
  const int epochs = hyperparameters_["epochs"].get<int>();
  const int batch = std::max(1, hyperparameters_["batch"].get<int>());
  const double lr = hyperparameters_["lr"].get<double>();
  const double outlier_weight = hyperparameters_["outlier_weight"].get<double>();
  OneThread([&] {
    torch::manual_seed(seed);
    net_->width = x.cols;
    net_->classes = num_classes;
    net_->module = SurfaceCnn(x.cols, num_classes, hyperparameters_["kernel"].get<int>());
    net_->module->train();
    const torch::Tensor inputs = Inputs(x).clone();
    const torch::Tensor targets =
        torch::tensor(std::vector<int64_t>(labels.begin(), labels.end()), torch::kInt64);
    const torch::Tensor outlier = targets == kOutlierLabel;
    // Inverse class frequency over the known samples: N / (K n_c).
    std::vector<float> counts(static_cast<size_t>(num_classes), 0.0f);
    float known = 0;
    for (int label : labels) {
      if (label == kOutlierLabel) continue;
      counts[static_cast<size_t>(label)] += 1;
      known += 1;
    }
    std::vector<float> weights(counts.size());
    for (size_t c = 0; c < counts.size(); ++c) {
      weights[c] = counts[c] > 0 ? known / (num_classes * counts[c]) : 0.0f;
    }
    const torch::Tensor class_weights = torch::tensor(weights);
    torch::optim::Adam optimiser(net_->module->parameters(), torch::optim::AdamOptions(lr));
    std::vector<int64_t> order(static_cast<size_t>(x.rows));
    for (int epoch = 0; epoch < epochs; ++epoch) {
      for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int64_t>(i);
      Random random(seed, 1 + static_cast<uint64_t>(epoch));
      for (size_t i = order.size(); i > 1; --i) {
        std::swap(order[i - 1], order[random.UniformInt(0, static_cast<int>(i) - 1)]);
      }
      for (size_t begin = 0; begin < order.size(); begin += static_cast<size_t>(batch)) {
        const size_t end = std::min(order.size(), begin + static_cast<size_t>(batch));
        const torch::Tensor index = torch::tensor(
            std::vector<int64_t>(order.begin() + begin, order.begin() + end), torch::kInt64);
        optimiser.zero_grad();
        const torch::Tensor logits = net_->module->forward(inputs.index_select(0, index));
        const torch::Tensor batch_targets = targets.index_select(0, index);
        const torch::Tensor batch_outlier = outlier.index_select(0, index);
        const torch::Tensor in_set = batch_outlier.logical_not().nonzero().flatten();
        const torch::Tensor out_set = batch_outlier.nonzero().flatten();
        torch::Tensor loss = torch::zeros({});
        if (in_set.numel() > 0) {
          loss = loss + torch::nn::functional::cross_entropy(
                            logits.index_select(0, in_set), batch_targets.index_select(0, in_set),
                            torch::nn::functional::CrossEntropyFuncOptions().weight(class_weights));
        }
        if (out_set.numel() > 0 && outlier_weight > 0) {
          // Cross-entropy from the uniform distribution: -mean_c log softmax_c.
          loss =
              loss - outlier_weight * torch::log_softmax(logits.index_select(0, out_set), 1).mean();
        }
        if (!loss.requires_grad()) continue;
        loss.backward();
        optimiser.step();
      }
    }
    net_->module->eval();
    net_->CopyWeights(hyperparameters_["kernel"].get<int>());
    return 0;
  });
}

std::vector<float> CnnClassifier::Predict(const FeatureMatrix& x) const {
  if (net_->module.is_empty()) throw std::logic_error("CnnClassifier: not trained");
  std::vector<float> out;
  out.reserve(static_cast<size_t>(x.rows) * net_->classes);
  CnnForward(net_->weights, x.values.data(), x.rows, &out);
  return out;
}

std::vector<float> CnnClassifier::PredictLibtorch(const FeatureMatrix& x) const {
  if (net_->module.is_empty()) throw std::logic_error("CnnClassifier: not trained");
  std::vector<float> out(static_cast<size_t>(x.rows) * net_->classes);
  if (x.rows == 0) return out;
  torch::InferenceMode inference;
  const torch::Tensor p = torch::softmax(net_->module->forward(Inputs(x)), 1).contiguous();
  std::copy(p.data_ptr<float>(), p.data_ptr<float>() + out.size(), out.begin());
  return out;
}

std::string CnnClassifier::Serialise() const {
  if (net_->module.is_empty()) throw std::logic_error("CnnClassifier: not trained");
  std::ostringstream bytes;
  torch::save(net_->module, bytes);
  return bytes.str();
}

void CnnClassifier::Deserialise(const std::string& bytes, int num_classes, int soi_width) {
  net_->width = soi_width;
  net_->classes = num_classes;
  net_->module = SurfaceCnn(soi_width, num_classes, hyperparameters_["kernel"].get<int>());
  std::istringstream in(bytes);
  try {
    torch::load(net_->module, in);
  } catch (const c10::Error& e) {
    throw InputError(std::string("CNN weights: ") + e.what_without_backtrace() +
                     " (a model of another SOI width or class count?)");
  }
  const auto shape = net_->module->dense->weight.sizes();
  if (shape.size() != 2 || shape[0] != num_classes || shape[1] != int64_t(kFilters) * soi_width) {
    throw InputError("CNN weights: a dense layer of " + std::to_string(shape[1]) +
                     " inputs, expected 32 x SOI width " + std::to_string(soi_width));
  }
  net_->module->eval();
  net_->CopyWeights(hyperparameters_["kernel"].get<int>());
}

long CnnClassifier::NumParameters() const {
  if (net_->module.is_empty()) return 0;
  long n = 0;
  for (const torch::Tensor& p : net_->module->parameters()) n += p.numel();
  return n;
}

}  // namespace millimap::models
