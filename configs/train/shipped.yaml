# The training of the shipped reconstruction model (models/pretrained/reconstruction), run by
# tools/train-reconstruction.sh on its set of 42 randomised runs mapped with true poses, the lidar
# target kept within the radar's field of view (the script's --lidar-region radar-fov): the
# at-scale config (at-scale.yaml: milliMap's losses plus pix2pix's L1 term to the target,
# Isola et al., CVPR 2017: lambda 100; the generator's input skip; the radar's hit counts as a
# third input channel) on a budget of 30 minutes at one thread, as it was trained, beside a
# second training on the other core. With L1 the
# generator keeps the walls that the radar saw; without it, the first models trained scored
# below the raw radar grid (models/reconstruction/README.md). On a time budget the thread count
# sets how many steps are taken. Absent keys keep default.yaml's values.

epochs: 1000
decay_epochs: 1000
max_minutes: 30
threads: 1
seed: 2                   # the shipped model: seed 2 of two, the higher validation IoU (0.451;
                          # seed 1: 0.448)
validation_patches: 512

loss:
  gan: 1
  feature_matching: 10
  perceptual: 10
  prior: 5
  prior_kernels: line
  l1: 100                 # pix2pix: 100; milliMap: none
  feature_network: ../../models/pretrained/features

generator:
  input_skip: true        # the output conv also sees the input (pix2pixHD: no)
  input_channels: 3       # radar map, trajectory and the radar's hit counts (the A image's B):
                          # held-out IoU against the lidar map 0.372 -> 0.392 (README, "The
                          # radar's hit counts")
