#pragma once
// A training run (`millimap train`): the reconstruction cGAN on a pix2pixHD-layout training set
// (models/reconstruction/training.h), or the upsampler on a RadarHD-layout one
// (models/upsampler/upsampling.h; default config configs/train/upsampler.yaml).
//
// Data-parallel: the same job runs once per process; world size, rank and master default to
// torchrun's WORLD_SIZE, RANK, MASTER_ADDR and MASTER_PORT. A resumed job continues the model
// folder from its checkpoint with the config in its sidecar (max_steps and max_minutes may be
// given anew). A run killed and resumed ends with the weights of an uninterrupted one, byte for
// byte, when its schedule is by steps (no max_minutes: time is no seed).

#include <cstdint>
#include <string>

#include "models/options/reconstruction_options.h"

namespace millimap::training {

// Each setting left at its "unset" value falls back to the config's (or the environment's).
struct TrainingJobOptions {
  std::string data;             // training set (millimap dataset)
  std::string config;           // training config; empty: the bundled one for the data's layout
  std::string out;              // model folder (weights + model.yaml)
  std::string target;           // "lidar" or "truth"; empty: the config's (reconstruction only)
  std::string feature_network;  // perceptual feature network; empty: the config's
  std::string master;           // rank 0's ADDR:PORT; empty: $MASTER_ADDR:$MASTER_PORT
  bool resume = false;          // continue `out` from its checkpoint
  int threads = 0;              // 0: the config's
  int64_t seed = -1;            // < 0: the config's
  int max_steps = -1;           // < 0: the config's
  double max_minutes = -1;      // < 0: the config's
  int world_size = 0;           // 0: $WORLD_SIZE or 1
  int rank = -1;                // < 0: $RANK or 0
};

// Trains and writes the model into `out`. InputError naming the flag or file for a missing
// dataset or folder, a config that does not fit the data, or nothing to resume.
void RunTrainingJob(const TrainingJobOptions& options);

// The data-parallel settings of `options` with torchrun's environment behind them. InputError
// naming the flag or variable for a malformed value.
models::DistributedOptions DistributedFromFlags(const TrainingJobOptions& options);

}  // namespace millimap::training
