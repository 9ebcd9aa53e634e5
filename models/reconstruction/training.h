#pragma once
// Training the reconstruction network and the perceptual loss's feature network on a
// `millimap dataset` folder (torch-free entry points; the commands call these).
//
// Reconstruction (milliMap, Lu et al. MobiSys 2020; pix2pixHD, Wang et al. CVPR 2018): per
// step, the generator maps the batch's inputs s to G(s); its loss is
//   gan * sum_k LSGAN(D_k(s, G(s)), real) + feature_matching * FM + perceptual * P(G(s), x)
//   + prior * mean |K * G(s) - K * x| + l1 * mean |G(s) - x|
// (K the prior's fixed kernels, x the target); then the discriminator's loss
//   0.5 (sum_k LSGAN(D_k(s, G(s)), fake) + sum_k LSGAN(D_k(s, x), real)).
// Both use Adam with pix2pixHD's schedule (constant, then linear decay to 0). Pairs are
// shuffled per epoch from (seed, epoch); an epoch is floor(train pairs / batch) steps.
//
// Processes: each rank takes its contiguous share (batch / world size) of every global batch;
// rank 0's initial weights are broadcast, gradients averaged after each backward
// (models/reconstruction/data_parallel.h). Rank 0 validates and writes the checkpoints.
//
// After each epoch, and when training stops, rank 0 scores the generator on the test split
// (occupied IoU pooled and per patch against the target) and writes MODEL_DIR: generator.pt,
// training_state.pt and then model.yaml (models/options/model_sidecar.h), each atomically.
// A training resumed from them continues with the same result as one never stopped.

#include <cstdint>
#include <string>

#include "models/options/model_sidecar.h"
#include "models/options/reconstruction_options.h"

namespace millimap::models {

struct TrainRun {
  std::string dataset_dir;
  std::string out_dir;
  // The sidecar of out_dir to continue from (its training_state.pt); null: a fresh start.
  const ModelSidecar* resume = nullptr;
  DistributedOptions distributed;
  std::string code_version;  // for the sidecar
};

// Trains (or continues) and returns the final sidecar. Throws InputError for a bad dataset
// (LoadPatchDataset), a batch that the world size does not divide, a dataset other than the
// resumed one's, or bad weights; IoError when MODEL_DIR cannot be written.
ModelSidecar TrainReconstruction(const TrainOptions& options, const TrainRun& run);

// Wall seconds spent in each stage of the reconstruction training's steps, summed over `steps`.
struct TrainingStepTimes {
  int64_t steps = 0;
  double batch_s = 0;             // the batch's input and target tensors
  double generator_s = 0;         // the generator's forward pass
  double gan_s = 0;               // the discriminator on real and generated maps, GAN and FM losses
  double perceptual_s = 0;        // the feature network on both maps, the perceptual loss
  double prior_s = 0;             // the map prior and L1 terms
  double generator_update_s = 0;  // the generator loss's backward pass and Adam step
  double discriminator_update_s = 0;  // the discriminator's forward, backward and Adam step
  double total_s() const {
    return batch_s + generator_s + gan_s + perceptual_s + prior_s + generator_update_s +
           discriminator_update_s;
  }
};

// Runs `warmup` and then `steps` training steps of `options` at its full learning rate on
// `pairs` random pairs in memory (RandomPatchDataset), single process, and returns the timed
// steps' stage times; nothing is written. The feature network is read from
// options.loss.feature_network as training reads it. InputError for invalid options, fewer
// pairs than a batch, no step timed, or a feature network that does not load.
TrainingStepTimes TimeTrainingSteps(const TrainOptions& options, int pairs, int warmup, int steps);

// Trains the denoising autoencoder of models/reconstruction/feature_network.h on the
// dataset's target patches (lidar, and truth where present); single process.
ModelSidecar TrainFeatureNetwork(const FeatureTrainOptions& options, const TrainRun& run);

}  // namespace millimap::models
