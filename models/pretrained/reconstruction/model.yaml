format: millimap-model
version: 1
kind: reconstruction
code_version: "0.1.0 b11cf0a69e81-dirty"
torch_version: "1.13.0"
seed: 1
world_size: 1
dataset: {path: "/work/r27/ds_fov", train_pairs: 3708, test_pairs: 489, manifest_fnv1a: "2c8968a4006f7373"}
architecture:
  generator:
    kind: global  # global (pix2pixHD) or unet (pix2pix)
    input_channels: 2  # radar map, trajectory (the dataset's A image, R and G)
    output_channels: 1  # the map
    ngf: 16  # first layer's filters (pix2pixHD: 64)
    downsamplings: 3  # global: stride-2 downsamplings (pix2pixHD: 4); unet: levels
    blocks: 4  # residual blocks (pix2pixHD: 9)
    patch_size: 64  # px, a multiple of 2^downsamplings (milliMap: 64 px = 6.4 m)
    input_skip: true  # global: the output conv also takes the input (pix2pixHD: false)
  discriminator:
    scales: 2  # K (milliMap, pix2pixHD: 2)
    layers: 3  # pix2pixHD n_layers_D: 3
    ndf: 16  # first layer's filters (pix2pixHD: 64)
config:
  target: lidar  # lidar (the paper's) or truth (the floor plan; simulator only)
  batch: 16  # global batch (milliMap: 16)
  learning_rate: 2e-04  # Adam (pix2pixHD: 2e-4)
  beta1: 0.5  # Adam (pix2pixHD: 0.5)
  beta2: 0.999  # Adam (pix2pixHD: 0.999)
  epochs: 1000  # epochs at the full rate
  decay_epochs: 1000  # then decaying linearly to 0
  max_minutes: 30  # stop after this many minutes (0: none)
  max_steps: 0  # stop after this many steps (0: none)
  seed: 1  # weights, shuffling, corruption
  threads: 1  # intra-op threads per process
  validation_patches: 512  # test pairs scored after each epoch (0: all)
  loss:
    gan: 1  # least-squares GAN (Mao et al., ICCV 2017)
    feature_matching: 10  # lambda1 (pix2pixHD: 10)
    perceptual: 10  # lambda2 (pix2pixHD: 10)
    prior: 5  # lambda3, the map prior (milliMap: 5)
    prior_kernels: line  # line (milliMap's line detectors) or edge (its ablation)
    l1: 100  # L1 to the target (pix2pix: 100; milliMap: none)
    feature_network: "/work/r24/scale/features"  # the perceptual loss's feature network (`millimap train-features`)
progress: {epoch: 19, step: 4490, total_steps: 462000, elapsed_s: 1800.196502377, finished: true}
metrics:
  - {epoch: 1, step: 231, loss_g: 39.557507667706645, loss_d: 0.323312657461925, val_iou_occupied: 0.12036782543229646, val_patch_iou: 0.2176661658849482, elapsed_s: 169.349745098}
  - {epoch: 2, step: 462, loss_g: 34.586237226213726, loss_d: 0.2719077339549085, val_iou_occupied: 0.29694167852062586, val_patch_iou: 0.376828580256597, elapsed_s: 263.343739947}
  - {epoch: 3, step: 693, loss_g: 32.50832973001323, loss_d: 0.20713605199541366, val_iou_occupied: 0.3371709418972598, val_patch_iou: 0.4093865840004396, elapsed_s: 346.940220365}
  - {epoch: 4, step: 924, loss_g: 31.15723619006929, loss_d: 0.1931045519841182, val_iou_occupied: 0.375036436133645, val_patch_iou: 0.448282897773207, elapsed_s: 442.437137463}
  - {epoch: 5, step: 1155, loss_g: 29.82033612304952, loss_d: 0.1838932405367042, val_iou_occupied: 0.3692356614563059, val_patch_iou: 0.43643689834018695, elapsed_s: 529.189459027}
  - {epoch: 6, step: 1386, loss_g: 28.664205625459747, loss_d: 0.18118456325360707, val_iou_occupied: 0.3740127628250895, val_patch_iou: 0.44546519682899555, elapsed_s: 611.162941914}
  - {epoch: 7, step: 1617, loss_g: 27.639214007885425, loss_d: 0.17862782582189096, val_iou_occupied: 0.3713472932938325, val_patch_iou: 0.4433554048943549, elapsed_s: 694.393080212}
  - {epoch: 8, step: 1848, loss_g: 26.701487826062486, loss_d: 0.1818584328218972, val_iou_occupied: 0.37489030306709864, val_patch_iou: 0.4453272250159449, elapsed_s: 781.460190415}
  - {epoch: 9, step: 2079, loss_g: 25.934761303327818, loss_d: 0.17792227819110407, val_iou_occupied: 0.38163129058777445, val_patch_iou: 0.45002201378500406, elapsed_s: 865.223562531}
  - {epoch: 10, step: 2310, loss_g: 25.287793138842563, loss_d: 0.1784712551282598, val_iou_occupied: 0.3891443986246697, val_patch_iou: 0.45338658194480713, elapsed_s: 958.575641791}
  - {epoch: 11, step: 2541, loss_g: 24.343078679336614, loss_d: 0.17805258249178593, val_iou_occupied: 0.3987328904494228, val_patch_iou: 0.46671865948934577, elapsed_s: 1045.576775861}
  - {epoch: 12, step: 2772, loss_g: 23.638137503619834, loss_d: 0.1753399283725978, val_iou_occupied: 0.40810187341439225, val_patch_iou: 0.47393149648017996, elapsed_s: 1129.385719224}
  - {epoch: 13, step: 3003, loss_g: 22.930238244853495, loss_d: 0.1741176052139951, val_iou_occupied: 0.4009755034197117, val_patch_iou: 0.46569367253009675, elapsed_s: 1224.412617646}
  - {epoch: 14, step: 3234, loss_g: 22.21300710537733, loss_d: 0.1712106495644107, val_iou_occupied: 0.40277997933873005, val_patch_iou: 0.4682195345555999, elapsed_s: 1317.739786262}
  - {epoch: 15, step: 3465, loss_g: 21.5232869763395, loss_d: 0.17124214826466203, val_iou_occupied: 0.40738048919102055, val_patch_iou: 0.47151630112062437, elapsed_s: 1410.826559107}
  - {epoch: 16, step: 3696, loss_g: 20.87315708837468, loss_d: 0.1730830394924977, val_iou_occupied: 0.4067502043040044, val_patch_iou: 0.47207373720198786, elapsed_s: 1498.408423023}
  - {epoch: 17, step: 3927, loss_g: 20.295173256944267, loss_d: 0.17372085795903103, val_iou_occupied: 0.4058159958979282, val_patch_iou: 0.47012509451799706, elapsed_s: 1591.917767135}
  - {epoch: 18, step: 4158, loss_g: 19.76061099741882, loss_d: 0.17433490455795675, val_iou_occupied: 0.40666568336638315, val_patch_iou: 0.4707847949397117, elapsed_s: 1681.518185164}
  - {epoch: 19, step: 4389, loss_g: 19.36653858861882, loss_d: 0.1775809011031023, val_iou_occupied: 0.4063604432706183, val_patch_iou: 0.4699453491821712, elapsed_s: 1762.891280979}
  - {epoch: 19, step: 4490, loss_g: 19.149280680288182, loss_d: 0.18223010748624802, val_iou_occupied: 0.40684489300431687, val_patch_iou: 0.47070370131622646, elapsed_s: 1800.196502377}
