# Training of the perceptual loss's feature network (`millimap train-features`): a denoising
# autoencoder of the training set's target maps (models/reconstruction/feature_network.h),
# standing in for pix2pixHD's ImageNet VGG19, which cannot be downloaded here.

batch: 32                 # target patches per step
learning_rate: 0.001      # Adam (Kingma & Ba, ICLR 2015: 1e-3)
epochs: 2
max_steps: 0              # stop after this many steps (0: none)
drop_fraction: 0.5        # share of occupied cells turned free in the input
# Occupied cells are a few per cent of a patch: with a plain L1 the network restores none
# (restored occupied IoU 0). true: each occupied cell's error weighs the training targets' ratio of
# other cells to occupied ones (inverse class frequency), so walls and space weigh the same.
balance_occupied: true
seed: 1
threads: 2
