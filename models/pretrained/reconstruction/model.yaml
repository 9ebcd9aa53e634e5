format: millimap-model
version: 1
kind: reconstruction
code_version: "0.1.0 261ff1915dad-dirty"
torch_version: "1.13.0"
seed: 1
world_size: 1
dataset: {path: "ds_ship4", train_pairs: 5412, test_pairs: 656, manifest_fnv1a: "75db3310cf60f872"}
architecture:
  generator: {kind: global, input_channels: 2, output_channels: 1, ngf: 16, downsamplings: 3, blocks: 4, patch_size: 64}
  discriminator: {scales: 2, layers: 3, ndf: 16}
config:
  target: lidar
  batch: 16
  learning_rate: 2e-04
  beta1: 0.5
  beta2: 0.999
  epochs: 2
  decay_epochs: 2
  max_minutes: 0
  max_steps: 0
  seed: 1
  threads: 1
  validation_patches: 512
  loss: {gan: 1, feature_matching: 10, perceptual: 10, prior: 5, prior_kernels: line, l1: 100, feature_network: "/work/wt/semantic/models/pretrained/features"}
progress: {epoch: 4, step: 1352, total_steps: 1352, elapsed_s: 2016.78576992, finished: true}
metrics:
  - {epoch: 1, step: 338, loss_g: 40.42241357769486, loss_d: 0.2716109194522779, val_iou_occupied: 0.2491025802391441, val_patch_iou: 0.25903927299173035, elapsed_s: 669.272546171}
  - {epoch: 2, step: 676, loss_g: 34.85006809798924, loss_d: 0.17449484796390025, val_iou_occupied: 0.3536345967431597, val_patch_iou: 0.35695028688487956, elapsed_s: 1203.531005465}
  - {epoch: 3, step: 1014, loss_g: 31.929335436172035, loss_d: 0.15581485809835458, val_iou_occupied: 0.36857310792097947, val_patch_iou: 0.3671312435584028, elapsed_s: 1640.500193569}
  - {epoch: 4, step: 1352, loss_g: 29.626518926676916, loss_d: 0.1391835414402231, val_iou_occupied: 0.37783952277095595, val_patch_iou: 0.375842789452307, elapsed_s: 2016.78576992}
