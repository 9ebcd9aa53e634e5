#pragma once
// The inference speed of the three models on the CPU (`millimap bench reconstruct`, `bench
// classify`, `bench upsample`), each on seeded synthetic inputs of the model's own shape: conv
// and classifier timing does not depend on the values, so no run is needed. Every figure is
// measured after one warm-up (three for the upsampler), in wall seconds of this thread's calls.
// Each sets the model's intra-op threads for the process (libtorch's or the classifier's), and
// leaves them as its last timing set them.

#include <string>

namespace millimap::experiments {

// A reconstruction model on 64 x 64 map patches: seeded random free, occupied and unknown
// cells with a trajectory line across the middle.
struct ReconstructBenchmarkOptions {
  std::string model;  // model folder (generator.pt, model.yaml)
  int patches = 64;   // patches a pass
  int batch = 16;     // patches per forward pass when batched
};

struct ReconstructBenchmark {
  int patch_px = 0;
  double ms_per_patch_1_thread = 0;          // one patch at a time on one core (the paper's)
  double ms_per_patch_batched_1_thread = 0;  // batches on one core
  double patches_per_s_2_threads = 0;        // batches on two cores
};

// InputError naming the flag for a count below 1, or naming the file for a model that does
// not load.
ReconstructBenchmark RunReconstructBenchmark(const ReconstructBenchmarkOptions& options);

// One training step of the reconstruction cGAN (`millimap bench train`): the config's networks
// and losses on seeded random pairs in memory, single process, timed by stage after warm-up
// steps, on one intra-op thread and on two.
struct TrainBenchmarkOptions {
  std::string config;  // a training config (configs/train/default.yaml)
  int pairs = 256;     // random pairs the batches are drawn from
  int warmup = 2;      // steps run before each timing
  int steps = 10;      // steps timed on each thread count
};

struct TrainStageMs {  // ms a step in each stage (models::TrainingStepTimes' stages)
  double batch = 0, generator = 0, gan = 0, perceptual = 0, prior = 0, generator_update = 0,
         discriminator_update = 0, total = 0;
};

struct TrainBenchmark {
  int batch = 0;  // pairs a step
  TrainStageMs one_thread, two_threads;
  double steps_per_s_1_thread = 0;
  double steps_per_s_2_threads = 0;
};

// InputError naming the config for a bad one, or the flag for counts out of range.
TrainBenchmark RunTrainBenchmark(const TrainBenchmarkOptions& options);

// A surface classifier on one core, on SOIs drawn from the model's own standardisation
// statistics (N(60, 10) where it has none): one SOI a call, as a robot classifies each frame,
// and a stop's profiles a call.
struct ClassifyBenchmarkOptions {
  std::string model;  // model folder (model.json and its weights)
  int sois = 20000;   // SOIs timed
  int batch = 30;     // SOIs a call in the batched timing
};

struct ClassifyBenchmark {
  std::string classifier;  // its kind, as ToString(ClassifierKind) spells it
  int soi_width = 0;
  double us_per_soi_single = 0;   // microseconds per SOI, one a call
  double us_per_soi_batched = 0;  // and `batch` a call
};

ClassifyBenchmark RunClassifyBenchmark(const ClassifyBenchmarkOptions& options);

// An upsampler one frame at a time on one core, as `millimap upsample` runs it, on seeded
// random 256 x 64 radar images (11 % of the cells lit, RadarHD's median).
struct UpsampleBenchmarkOptions {
  std::string model;  // model folder (upsampler.pt, model.yaml)
  int frames = 50;    // frames timed, each on its own
};

struct UpsampleBenchmark {
  int history = 0;  // earlier frames each input holds
  double ms_per_frame_median_1_thread = 0;
  double ms_per_frame_mean_1_thread = 0;
};

UpsampleBenchmark RunUpsampleBenchmark(const UpsampleBenchmarkOptions& options);

}  // namespace millimap::experiments
