#pragma once
// Data-parallel training over processes, torch API, with the distributed backend that Debian's
// libtorch 1.13 ships: c10d's TCPStore (rendezvous at the master's address) and
// ProcessGroupGloo (collectives over TCP). libtorch has no C++ DistributedDataParallel, so the
// trainer does what it does by hand: every rank starts from rank 0's parameters (broadcast),
// computes the gradients of its shard of the batch, and all ranks average them (all-reduce
// sum / world size) before each optimiser step. With equal shards and per-sample
// normalisation (instance norm), the averaged gradient is the gradient of the global batch.
//
// Gloo binds to 127.0.0.1 when the master is a loopback address, to $GLOO_SOCKET_IFNAME when
// that is set (as torch.distributed does), else to the address this host's name resolves to.

#include <torch/torch.h>

#include <memory>
#include <vector>

#include "models/options/reconstruction_options.h"

namespace millimap::models {

class DataParallelGroup {
 public:
  // Joins the group (world size 1: no communication at all). Throws IoError naming the master
  // when the rendezvous fails or times out, InputError for invalid options.
  explicit DataParallelGroup(const DistributedOptions& options);
  ~DataParallelGroup();

  int rank() const { return options_.rank; }
  int world_size() const { return options_.world_size; }
  bool is_root() const { return options_.rank == 0; }

  // Rank 0's values into every rank's `tensors`, in place.
  void Broadcast(const std::vector<torch::Tensor>& tensors);
  // Each parameter's gradient becomes the mean over the ranks (a missing gradient counts as 0).
  void AverageGradients(const std::vector<torch::Tensor>& parameters);
  // Rank 0's value of `value` on every rank.
  double BroadcastScalar(double value);

 private:
  struct Backend;
  DistributedOptions options_;
  std::unique_ptr<Backend> backend_;
};

}  // namespace millimap::models
