# The training of the shipped reconstruction model (models/pretrained/reconstruction): the
# default config (default.yaml: milliMap's losses) plus pix2pix's L1 term to the target
# (Isola et al., CVPR 2017: lambda 100), for 2 + 2 epochs. With L1 the generator keeps the walls
# that the radar saw; without it, the two models trained scored below the raw radar grid
# (models/reconstruction/README.md). Absent keys keep default.yaml's values.

epochs: 2
decay_epochs: 2
threads: 1                # as it was trained (beside a build); threads change the speed only

loss:
  gan: 1
  feature_matching: 10
  perceptual: 10
  prior: 5
  prior_kernels: line
  l1: 100                 # pix2pix: 100; milliMap: none
  feature_network: ../../models/pretrained/features
