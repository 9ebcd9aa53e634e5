# Training of the reconstruction network (`millimap train`): milliMap's cGAN (Lu et al.,
# MobiSys 2020, section 4), pix2pixHD's networks and losses (Wang et al., CVPR 2018) sized for
# a 2-core CPU. Every key is optional; absent keys keep these values.

target: lidar             # lidar (the paper's target) or truth (the floor plan; simulator only)
batch: 16                 # global batch, split over the processes (milliMap: 16)
learning_rate: 0.0002     # Adam (pix2pixHD: 2e-4)
beta1: 0.5                # Adam betas (pix2pixHD: 0.5, 0.999)
beta2: 0.999
epochs: 3                 # epochs at the full rate (pix2pixHD: 100, on 256 px images)
decay_epochs: 3           # then epochs decaying linearly to 0 (pix2pixHD: 100)
max_minutes: 0            # stop after this many minutes (0: run the schedule to its end)
max_steps: 0              # stop after this many steps (0: none)
seed: 1                   # weights and shuffling
threads: 2                # intra-op threads per process
validation_patches: 512   # test pairs scored after each epoch (0: all)

generator:
  kind: global            # global (pix2pixHD) or unet (pix2pix)
  input_channels: 2       # radar map, trajectory (the dataset's A image, R and G); 3 adds the
                          # radar's hit counts (B), which sets written before them hold as 0
  output_channels: 1
  ngf: 16                 # first layer's filters (pix2pixHD: 64), sized for 2 CPU cores
  downsamplings: 3        # 64 px -> 8 px (pix2pixHD: 4 on 256 px)
  blocks: 4               # residual blocks (pix2pixHD: 9)
  patch_size: 64          # px (milliMap: 64 px = 6.4 m)
  input_skip: false       # the output conv also takes the input (pix2pixHD: no; measured in
                          # models/reconstruction/README.md, "True poses and the input skip")

discriminator:
  scales: 2               # K (milliMap, pix2pixHD: 2)
  layers: 3               # pix2pixHD n_layers_D: 3
  ndf: 16                 # first layer's filters (pix2pixHD: 64)

loss:
  gan: 1                  # least-squares GAN (Mao et al., ICCV 2017)
  feature_matching: 10    # lambda1 (milliMap, pix2pixHD: 10)
  perceptual: 10          # lambda2 (milliMap, pix2pixHD: 10)
  prior: 5                # lambda3, the map prior (milliMap paper: 5; its released script: 10)
  prior_kernels: line     # line (milliMap's four 3 x 3 line detectors) or edge (its ablation)
  l1: 0                   # L1 to the target (pix2pix: 100; milliMap: none)
  # The perceptual loss's feature network (`millimap train-features`), relative to this file:
  # the shipped one, trained on the default model's training set.
  feature_network: ../../models/pretrained/features
