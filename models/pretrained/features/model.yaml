format: millimap-model
version: 1
kind: features
code_version: "0.1.0 1dc725d8a162"
torch_version: "1.13.0"
seed: 1
world_size: 1
dataset: {path: "ds_ship", train_pairs: 5412, test_pairs: 656, manifest_fnv1a: "8315bbdf26a43977"}
architecture: {network: denoising_autoencoder}
config:
  batch: 32
  learning_rate: 0.001
  epochs: 2
  max_steps: 0
  drop_fraction: 0.5
  balance_occupied: false
  seed: 1
  threads: 2
progress: {epoch: 2, step: 676, total_steps: 676, elapsed_s: 121.459559202, finished: true}
metrics:
  - {epoch: 1, step: 338, loss_g: 0.22386186785951873, loss_d: 0, val_iou_occupied: 0, val_patch_iou: 0, elapsed_s: 75.22680266}
  - {epoch: 2, step: 676, loss_g: 0.1659600820678931, loss_d: 0, val_iou_occupied: 0, val_patch_iou: 0, elapsed_s: 121.459559202}
