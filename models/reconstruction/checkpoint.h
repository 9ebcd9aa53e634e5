#pragma once
// Weights on disk as libtorch archives (torch API), written atomically, read back with the
// checks that libtorch leaves out: InputArchive fills a module's tensors by name whatever their
// shape, so a file of another architecture would load and fail later deep inside a conv.
// Here every parameter and buffer must be present with the shape the module expects; a
// truncated or foreign file, a missing tensor or a wrong shape is one InputError naming the
// file, and no libtorch exception leaves these functions.

#include <torch/torch.h>

#include <cstdint>
#include <string>

namespace millimap::models {

// `module`'s parameters and buffers to `path` (IoError when it cannot be written).
void SaveModule(torch::nn::Module& module, const std::string& path);

// `path` into `module`, checked as above. `what` names the module in messages ("generator").
void LoadModule(torch::nn::Module& module, const std::string& path, const std::string& what);

// Everything a training needs to go on exactly where it stopped: both networks, both Adam
// states and the number of steps done.
struct TrainingState {
  torch::nn::Module* generator = nullptr;
  torch::nn::Module* discriminator = nullptr;  // may be null (no GAN loss)
  torch::optim::Optimizer* generator_optimizer = nullptr;
  torch::optim::Optimizer* discriminator_optimizer = nullptr;  // null with the discriminator
  int64_t step = 0;
};

void SaveTrainingState(const TrainingState& state, const std::string& path);
// Fills the modules and optimisers of `state` and returns the step; checked as LoadModule.
int64_t LoadTrainingState(const TrainingState& state, const std::string& path);

}  // namespace millimap::models
