#pragma once
// The options of the map-reconstruction network and of its training, free of torch and of
// YAML: configs/train/*.yaml and a model's sidecar are parsed into these by tools/config,
// through the field tables of train_option_fields.h, which spell each key and enum word once.
//
// The network is milliMap's (Lu et al., MobiSys 2020, section 4): a pix2pixHD conditional GAN
// (Wang et al., CVPR 2018) whose input is the radar patch with the trajectory channel and whose
// output is the dense map, trained with a least-squares GAN loss (Mao et al., ICCV 2017) over K
// discriminator scales, feature matching, a perceptual loss and the map prior (four 3 x 3 line
// detectors). The pix2pix baseline (Isola et al., CVPR 2017) is a U-Net generator, one PatchGAN
// and an L1 loss to the target.

#include <cstdint>
#include <string>

namespace millimap::models {

// Which generator: pix2pixHD's global generator (down, residual blocks, up) or pix2pix's U-Net.
enum class GeneratorKind { kGlobal, kUNet };

struct GeneratorOptions {
  GeneratorKind kind = GeneratorKind::kGlobal;
  // 2: radar map and trajectory (the dataset's A image, R and G); 3: also the radar's hit
  // counts (B).
  int input_channels = 2;
  int output_channels = 1;  // the map
  int ngf = 16;             // filters of the first layer (pix2pixHD: 64)
  // Global: stride-2 downsamplings, each doubling the filters (pix2pixHD: 4). U-Net: levels.
  int downsamplings = 3;
  int blocks = 4;       // global: residual blocks at the bottleneck (pix2pixHD: 9)
  int patch_size = 64;  // px per side (milliMap: 64 px = 6.4 m); a multiple of 2^downsamplings
  // Global: the output conv also takes the input at full resolution (pix2pixHD: none).
  bool input_skip = false;
  bool IsValid(std::string* error) const;  // error names the key
};

struct DiscriminatorOptions {
  int scales = 2;  // K, PatchGANs on the input downsampled 2^k times (milliMap, pix2pixHD: 2)
  int layers = 3;  // stride-2 conv layers of each PatchGAN (pix2pixHD n_layers_D: 3)
  int ndf = 16;    // filters of the first layer (pix2pixHD: 64)
  bool IsValid(std::string* error) const;
};

// The prior's fixed kernels: milliMap's four line detectors, or the edge detectors of its
// ablation (Sobel x, Sobel y, Laplacian).
enum class PriorKernels { kLine, kEdge };

struct LossOptions {
  double gan = 1.0;                // least-squares GAN loss, summed over the K scales
  double feature_matching = 10.0;  // lambda1 (milliMap, pix2pixHD: 10)
  double perceptual = 10.0;        // lambda2 (milliMap, pix2pixHD: 10)
  double prior = 5.0;              // lambda3 (milliMap paper: 5)
  PriorKernels prior_kernels = PriorKernels::kLine;
  double l1 = 0.0;  // L1 to the target (pix2pix: 100; milliMap: none)
  // Model directory of the perceptual feature network (`millimap train-features`); required
  // when perceptual > 0.
  std::string feature_network;
  bool IsValid(std::string* error) const;
};

// What the generator learns to produce: the lidar map (milliMap) or the floor-plan truth,
// which only a simulator gives.
enum class TrainTarget { kLidar, kTruth };

struct TrainOptions {
  GeneratorOptions generator;
  DiscriminatorOptions discriminator;
  LossOptions loss;
  TrainTarget target = TrainTarget::kLidar;
  int batch = 16;               // global batch (milliMap: 16), split over the processes
  double learning_rate = 2e-4;  // Adam (pix2pixHD: 2e-4)
  double beta1 = 0.5;           // Adam betas (pix2pixHD: 0.5, 0.999)
  double beta2 = 0.999;
  // pix2pixHD's schedule: `epochs` at the full rate, then `decay_epochs` decaying linearly to 0.
  int epochs = 10;
  int decay_epochs = 10;
  // Minutes of training after which it stops (0: none). The schedule then runs on whichever of
  // steps and time is further along, so it always ends decayed; such a run depends on the
  // machine's speed and is not reproducible bit for bit.
  double max_minutes = 0;
  int max_steps = 0;             // stop after this many steps in all (0: none; tests)
  uint64_t seed = 1;             // weights, shuffling, corruption: everything random
  int threads = 2;               // intra-op threads of each process
  int validation_patches = 512;  // test pairs scored after each epoch (0: all)
  bool IsValid(std::string* error) const;
};

// Training of the perceptual loss's feature network (models/reconstruction/feature_network.h).
struct FeatureTrainOptions {
  int batch = 32;
  double learning_rate = 1e-3;  // Adam (Kingma & Ba 2015 default)
  int epochs = 4;
  int max_steps = 0;           // 0: none
  double drop_fraction = 0.5;  // occupied cells removed from the input (denoising)
  // Weigh each occupied cell's restoration error by the training targets' ratio of other cells
  // to occupied ones (inverse class frequency), so that restoring walls pays as much as
  // painting the free space; off: the plain L1, which a map of all free cells nearly meets.
  bool balance_occupied = true;
  uint64_t seed = 1;
  int threads = 2;
  bool IsValid(std::string* error) const;
};

// Data-parallel training over processes (c10d Gloo): the same command on every rank.
struct DistributedOptions {
  int world_size = 1;
  int rank = 0;
  std::string master_addr = "127.0.0.1";
  int master_port = 29500;  // torchrun's default
  double timeout_s = 300;   // rendezvous and collectives
  bool IsValid(std::string* error) const;
};

}  // namespace millimap::models
