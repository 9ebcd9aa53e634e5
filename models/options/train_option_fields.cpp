#include "models/options/train_option_fields.h"

namespace millimap::models {
namespace {

// A loss weight: finite and not negative.
FieldRule Weight() { return Within("[)", 0, kNoBound); }
// A rate: finite and above 0.
FieldRule Positive() { return Within("()", 0, kNoBound); }

}  // namespace

const EnumWords<GeneratorKind>& GeneratorKindWords() {
  static const EnumWords<GeneratorKind> words = {{"global", GeneratorKind::kGlobal},
                                                 {"unet", GeneratorKind::kUNet}};
  return words;
}

const EnumWords<PriorKernels>& PriorKernelsWords() {
  static const EnumWords<PriorKernels> words = {{"line", PriorKernels::kLine},
                                                {"edge", PriorKernels::kEdge}};
  return words;
}

const EnumWords<TrainTarget>& TrainTargetWords() {
  static const EnumWords<TrainTarget> words = {{"lidar", TrainTarget::kLidar},
                                               {"truth", TrainTarget::kTruth}};
  return words;
}

const FieldTable<GeneratorOptions>& GeneratorOptionsFields() {
  using G = GeneratorOptions;
  static const FieldTable<G> table = {
      EnumField("kind", &G::kind, GeneratorKindWords(), "generator kind",
                "global (pix2pixHD) or unet (pix2pix)"),
      Field("input_channels", &G::input_channels, Within("[]", 2, 3),
            "2: radar map, trajectory (the dataset's A image, R and G); 3: also the radar's hits "
            "(B)"),
      Field("output_channels", &G::output_channels, AtLeast(1), "the map"),
      Field("ngf", &G::ngf, Within("[]", 1, 1024), "first layer's filters (pix2pixHD: 64)"),
      Field("downsamplings", &G::downsamplings, Within("[]", 1, 6),
            "global: stride-2 downsamplings (pix2pixHD: 4); unet: levels"),
      Field("blocks", &G::blocks, Within("[]", 0, 32), "residual blocks (pix2pixHD: 9)"),
      Field("patch_size", &G::patch_size, AtLeast(2),
            "px, a multiple of 2^downsamplings (milliMap: 64 px = 6.4 m)"),
      Field("input_skip", &G::input_skip, AnyValue(),
            "global: the output conv also takes the input (pix2pixHD: false)"),
  };
  return table;
}

const FieldTable<DiscriminatorOptions>& DiscriminatorOptionsFields() {
  using D = DiscriminatorOptions;
  static const FieldTable<D> table = {
      Field("scales", &D::scales, Within("[]", 1, 4), "K (milliMap, pix2pixHD: 2)"),
      Field("layers", &D::layers, Within("[]", 1, 5), "pix2pixHD n_layers_D: 3"),
      Field("ndf", &D::ndf, Within("[]", 1, 512), "first layer's filters (pix2pixHD: 64)"),
  };
  return table;
}

const FieldTable<LossOptions>& LossOptionsFields() {
  using L = LossOptions;
  static const FieldTable<L> table = {
      Field("gan", &L::gan, Weight(), "least-squares GAN (Mao et al., ICCV 2017)"),
      Field("feature_matching", &L::feature_matching, Weight(), "lambda1 (pix2pixHD: 10)"),
      Field("perceptual", &L::perceptual, Weight(), "lambda2 (pix2pixHD: 10)"),
      Field("prior", &L::prior, Weight(), "lambda3, the map prior (milliMap: 5)"),
      EnumField("prior_kernels", &L::prior_kernels, PriorKernelsWords(), "prior kernels",
                "line (milliMap's line detectors) or edge (its ablation)"),
      Field("l1", &L::l1, Weight(), "L1 to the target (pix2pix: 100; milliMap: none)"),
      Field("feature_network", &L::feature_network, AnyValue(),
            "the perceptual loss's feature network (`millimap train-features`)"),
  };
  return table;
}

const FieldTable<TrainOptions>& TrainSettingsFields() {
  using T = TrainOptions;
  static const FieldTable<T> table = {
      EnumField("target", &T::target, TrainTargetWords(), "target",
                "lidar (the paper's) or truth (the floor plan; simulator only)"),
      Field("batch", &T::batch, Within("[]", 1, 4096), "global batch (milliMap: 16)"),
      Field("learning_rate", &T::learning_rate, Positive(), "Adam (pix2pixHD: 2e-4)"),
      Field("beta1", &T::beta1, Within("[)", 0, 1), "Adam (pix2pixHD: 0.5)"),
      Field("beta2", &T::beta2, Within("[)", 0, 1), "Adam (pix2pixHD: 0.999)"),
      Field("epochs", &T::epochs, AtLeast(0), "epochs at the full rate"),
      Field("decay_epochs", &T::decay_epochs, AtLeast(0), "then decaying linearly to 0"),
      Field("max_minutes", &T::max_minutes, Weight(), "stop after this many minutes (0: none)"),
      Field("max_steps", &T::max_steps, AtLeast(0), "stop after this many steps (0: none)"),
      Field("seed", &T::seed, AnyValue(), "weights, shuffling, corruption"),
      Field("threads", &T::threads, Within("[]", 1, 256), "intra-op threads per process"),
      Field("validation_patches", &T::validation_patches, AtLeast(0),
            "test pairs scored after each epoch (0: all)"),
      Section("loss", &T::loss, LossOptionsFields(), ""),
  };
  return table;
}

const FieldTable<TrainOptions>& TrainArchitectureFields() {
  using T = TrainOptions;
  static const FieldTable<T> table = {
      Section("generator", &T::generator, GeneratorOptionsFields(), ""),
      Section("discriminator", &T::discriminator, DiscriminatorOptionsFields(), ""),
  };
  return table;
}

const FieldTable<TrainOptions>& TrainOptionsFields() {
  static const FieldTable<TrainOptions> table =
      Join({TrainSettingsFields(), TrainArchitectureFields()});
  return table;
}

const FieldTable<FeatureTrainOptions>& FeatureTrainOptionsFields() {
  using F = FeatureTrainOptions;
  static const FieldTable<F> table = {
      Field("batch", &F::batch, Within("[]", 1, 4096), "target patches per step"),
      Field("learning_rate", &F::learning_rate, Positive(), "Adam (Kingma & Ba 2015: 1e-3)"),
      Field("epochs", &F::epochs, AtLeast(1), ""),
      Field("max_steps", &F::max_steps, AtLeast(0), "stop after this many steps (0: none)"),
      Field("drop_fraction", &F::drop_fraction, Within("[)", 0, 1),
            "share of occupied cells turned free in the input"),
      Field("balance_occupied", &F::balance_occupied, AnyValue(),
            "weigh occupied cells by the targets' other-to-occupied ratio"),
      Field("seed", &F::seed, AnyValue(), ""),
      Field("threads", &F::threads, Within("[]", 1, 256), "intra-op threads"),
  };
  return table;
}

const FieldTable<UpsamplerNetworkOptions>& UpsamplerNetworkFields() {
  using N = UpsamplerNetworkOptions;
  // One kind of network only: the key is checked and written, and fills nothing.
  FieldWord<N> unet{[](const N&) { return std::string("unet"); },
                    [](const std::string& word, N*) { return word == "unet"; }, "network", "unet"};
  static const FieldTable<N> table = {
      WordField<N>("network", unet, "the only kind"),
      Field("history", &N::history, Within("[]", 0, 200),
            "radar frames before the current one (RadarHD: 40)"),
      Field("width", &N::width, Within("[]", 1, 256), "first level's filters (RadarHD: 64)"),
      // 64 azimuth columns halve at each level: at most 5 keep two columns.
      Field("levels", &N::levels, Within("[]", 1, 5), "stride-2 levels (RadarHD: 4)"),
  };
  return table;
}

const FieldTable<UpsamplerTrainOptions>& UpsamplerSettingsFields() {
  using U = UpsamplerTrainOptions;
  static const FieldTable<U> table = {
      Field("batch", &U::batch, AtLeast(1), "global batch (RadarHD: 6)"),
      Field("learning_rate", &U::learning_rate, Within("()", 0, 1), "Adam (RadarHD: 1e-4)"),
      Field("weight_decay", &U::weight_decay, Within("[)", 0, 1), "Adam's L2 (RadarHD: 5e-4)"),
      Field("epochs", &U::epochs, AtLeast(1), "passes over the train pairs"),
      Field("mirror", &U::mirror, AnyValue(), "pairs flipped left-right at random"),
      Field("max_minutes", &U::max_minutes, Weight(), "stop after this many minutes (0: none)"),
      Field("max_steps", &U::max_steps, AtLeast(0), "stop after this many steps (0: none)"),
      Field("seed", &U::seed, AnyValue(), "weights, shuffling, flips"),
      Field("threads", &U::threads, AtLeast(1), "intra-op threads per process"),
      Field("validation_frames", &U::validation_frames, AtLeast(0),
            "test pairs scored after each epoch (0: all)"),
      Group<U>("loss",
               {Field("bce", &U::bce, Weight(), "binary cross-entropy (RadarHD: 0.9)"),
                Field("dice", &U::dice, Weight(), "1 - Dice (RadarHD: 0.1)")},
               ""),
  };
  return table;
}

const FieldTable<UpsamplerTrainOptions>& UpsamplerTrainOptionsFields() {
  using U = UpsamplerTrainOptions;
  static const FieldTable<U> table = Join(
      {{Section("network", &U::network, UpsamplerNetworkFields(), "")}, UpsamplerSettingsFields()});
  return table;
}

}  // namespace millimap::models
