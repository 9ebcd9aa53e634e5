# The training of the reconstruction model at scale (tools/train-reconstruction.sh: 40 generated
# floors and the two real plans, randomised): milliMap's losses plus pix2pix's L1 term to the
# target (Isola et al., CVPR 2017: lambda 100) on a time budget. The epoch counts are set beyond
# what the budget reaches, so that max_minutes ends the run and the rate decays over the
# budget's second half. shipped.yaml is the same at the shipped model's budget and threads.
# Absent keys keep default.yaml's values.

epochs: 1000
decay_epochs: 1000
max_minutes: 40           # the issue's budget is 60 minutes of training on 2 cores
threads: 2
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
  input_skip: true        # the output conv also takes the input (models/reconstruction/README.md,
                          # "True poses and the input skip": main job F 0.560 -> 0.603)
  input_channels: 3       # also the radar's hit counts ("The radar's hit counts" there)
