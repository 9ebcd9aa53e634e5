#include "models/reconstruction/data_parallel.h"

// Debian's libtorch is built with Gloo; its c10d header declares ProcessGroupGloo only under
// this macro, which the Torch CMake target defines (and this file does when it is built alone).
#ifndef USE_C10D_GLOO
#define USE_C10D_GLOO 1
#endif

#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include <chrono>
#include <cstdlib>
#include <string>

#include "sim/core/error.h"

namespace millimap::models {
namespace {

bool IsLoopback(const std::string& address) {
  return address == "localhost" || address.rfind("127.", 0) == 0 || address == "::1";
}

std::shared_ptr<::gloo::transport::Device> GlooDevice(const std::string& master) {
  if (IsLoopback(master)) return c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1");
  if (const char* interface = std::getenv("GLOO_SOCKET_IFNAME")) {
    return c10d::ProcessGroupGloo::createDeviceForInterface(interface);
  }
  return c10d::ProcessGroupGloo::createDefaultDevice();
}

}  // namespace

struct DataParallelGroup::Backend {
  c10::intrusive_ptr<c10d::TCPStore> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group;
};

DataParallelGroup::DataParallelGroup(const DistributedOptions& options) : options_(options) {
  std::string error;
  RequireInput(options.IsValid(&error), "distributed options", error);
  if (options.world_size == 1) return;
  const std::string master = options.master_addr + ":" + std::to_string(options.master_port);
  const auto timeout =
      std::chrono::milliseconds(static_cast<int64_t>(options.timeout_s * 1000.0));
  try {
    c10d::TCPStoreOptions store_options;
    store_options.port = static_cast<uint16_t>(options.master_port);
    store_options.isServer = options.rank == 0;
    store_options.numWorkers = options.world_size;
    store_options.waitWorkers = true;
    store_options.timeout = timeout;
    backend_ = std::make_unique<Backend>();
    backend_->store = c10::make_intrusive<c10d::TCPStore>(options.master_addr, store_options);
    auto gloo = c10d::ProcessGroupGloo::Options::create(timeout);
    gloo->devices.push_back(GlooDevice(options.master_addr));
    gloo->threads = 1;
    backend_->group = c10::make_intrusive<c10d::ProcessGroupGloo>(
        backend_->store, options.rank, options.world_size, gloo);
  } catch (const std::exception& e) {
    ThrowIoError(master, "rank " + std::to_string(options.rank) + " of " +
                             std::to_string(options.world_size) +
                             " could not join the training group: " + e.what());
  }
}

DataParallelGroup::~DataParallelGroup() = default;

void DataParallelGroup::Broadcast(const std::vector<torch::Tensor>& tensors) {
  if (!backend_) return;
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> flat;
  for (const torch::Tensor& t : tensors) flat.push_back(t.detach().reshape({-1}));
  std::vector<torch::Tensor> buffer = {torch::cat(flat)};
  backend_->group->broadcast(buffer)->wait();
  int64_t offset = 0;
  for (const torch::Tensor& t : tensors) {
    t.detach().copy_(buffer[0].narrow(0, offset, t.numel()).view(t.sizes()));
    offset += t.numel();
  }
}

void DataParallelGroup::AverageGradients(const std::vector<torch::Tensor>& parameters) {
  if (!backend_) return;
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> flat;
  for (const torch::Tensor& p : parameters) {
    flat.push_back(p.grad().defined() ? p.grad().reshape({-1}) : torch::zeros({p.numel()}));
  }
  std::vector<torch::Tensor> buffer = {torch::cat(flat)};
  backend_->group->allreduce(buffer)->wait();
  buffer[0].div_(static_cast<double>(options_.world_size));
  int64_t offset = 0;
  for (const torch::Tensor& p : parameters) {
    const torch::Tensor mean = buffer[0].narrow(0, offset, p.numel()).view(p.sizes());
    if (p.grad().defined()) {
      p.mutable_grad().copy_(mean);
    } else {
      p.mutable_grad() = mean.clone();
    }
    offset += p.numel();
  }
}

double DataParallelGroup::BroadcastScalar(double value) {
  if (!backend_) return value;
  std::vector<torch::Tensor> buffer = {torch::full({1}, value, torch::kFloat64)};
  backend_->group->broadcast(buffer)->wait();
  return buffer[0].item<double>();
}

}  // namespace millimap::models
