format: millimap-model
version: 1
kind: reconstruction
code_version: "0.1.0 1e61c37a306d-dirty"
torch_version: "1.13.0"
seed: 2
world_size: 1
dataset: {path: "/work/r30/ds_fit", train_pairs: 3708, test_pairs: 489, manifest_fnv1a: "2c8968a4006f7373"}
architecture:
  generator:
    kind: global  # global (pix2pixHD) or unet (pix2pix)
    input_channels: 3  # 2: radar map, trajectory (the dataset's A image, R and G); 3: also the radar's hits (B)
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
  seed: 2  # weights, shuffling, corruption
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
progress: {epoch: 23, step: 5532, total_steps: 462000, elapsed_s: 1800.088600803, finished: true}
metrics:
  - {epoch: 1, step: 231, loss_g: 40.870152923451876, loss_d: 0.3338959240616658, val_iou_occupied: 0.2689733545004968, val_patch_iou: 0.3540574733488066, elapsed_s: 68.12004877}
  - {epoch: 2, step: 462, loss_g: 34.47567025717203, loss_d: 0.2411085188517839, val_iou_occupied: 0.3477934699212867, val_patch_iou: 0.4246596242261357, elapsed_s: 135.851545547}
  - {epoch: 3, step: 693, loss_g: 32.23940466183088, loss_d: 0.19885628451129575, val_iou_occupied: 0.3897323762359541, val_patch_iou: 0.46052166299936326, elapsed_s: 203.795159577}
  - {epoch: 4, step: 924, loss_g: 30.612174261183966, loss_d: 0.18102235830836483, val_iou_occupied: 0.3945892186661899, val_patch_iou: 0.4611427432930138, elapsed_s: 273.924272574}
  - {epoch: 5, step: 1155, loss_g: 29.354049137660436, loss_d: 0.17843899550117973, val_iou_occupied: 0.4146054964539007, val_patch_iou: 0.48153796359377604, elapsed_s: 353.677930725}
  - {epoch: 6, step: 1386, loss_g: 28.318707206032492, loss_d: 0.17665879915415983, val_iou_occupied: 0.4192069803401811, val_patch_iou: 0.48177867224911247, elapsed_s: 425.943358046}
  - {epoch: 7, step: 1617, loss_g: 27.411090404956372, loss_d: 0.17533137765410658, val_iou_occupied: 0.40660868586225335, val_patch_iou: 0.470537424443539, elapsed_s: 497.303730982}
  - {epoch: 8, step: 1848, loss_g: 26.576183773222425, loss_d: 0.1782191199012649, val_iou_occupied: 0.42519706971950644, val_patch_iou: 0.48746134977712235, elapsed_s: 566.127807238}
  - {epoch: 9, step: 2079, loss_g: 25.814226852350938, loss_d: 0.18062006940186282, val_iou_occupied: 0.43330030600458735, val_patch_iou: 0.49586161550005703, elapsed_s: 638.299857904}
  - {epoch: 10, step: 2310, loss_g: 25.157334893296806, loss_d: 0.1842461566065813, val_iou_occupied: 0.42007354048911677, val_patch_iou: 0.48145330415146087, elapsed_s: 710.371941657}
  - {epoch: 11, step: 2541, loss_g: 24.39211642277705, loss_d: 0.1894773767043502, val_iou_occupied: 0.42675438353200906, val_patch_iou: 0.48940212770182745, elapsed_s: 791.320050371}
  - {epoch: 12, step: 2772, loss_g: 23.983755755734133, loss_d: 0.19539995907576052, val_iou_occupied: 0.4247965657154386, val_patch_iou: 0.4882942194794317, elapsed_s: 866.596328417}
  - {epoch: 13, step: 3003, loss_g: 23.46166652828068, loss_d: 0.19425467337235744, val_iou_occupied: 0.43981825330944996, val_patch_iou: 0.5031127749016772, elapsed_s: 941.107671296}
  - {epoch: 14, step: 3234, loss_g: 22.856224580244586, loss_d: 0.1918998532222979, val_iou_occupied: 0.4365272819140371, val_patch_iou: 0.4976728267050004, elapsed_s: 1013.329961892}
  - {epoch: 15, step: 3465, loss_g: 22.177562007656345, loss_d: 0.19356881781960977, val_iou_occupied: 0.4406432278828098, val_patch_iou: 0.5034703873413611, elapsed_s: 1081.546285457}
  - {epoch: 16, step: 3696, loss_g: 21.608846606630266, loss_d: 0.1929383331111499, val_iou_occupied: 0.44618106265603386, val_patch_iou: 0.5068945630180719, elapsed_s: 1149.546077027}
  - {epoch: 17, step: 3927, loss_g: 21.140043869679108, loss_d: 0.19132400413741282, val_iou_occupied: 0.45031040639486314, val_patch_iou: 0.5114109060093289, elapsed_s: 1220.555883129}
  - {epoch: 18, step: 4158, loss_g: 20.55409019437187, loss_d: 0.1911632978554928, val_iou_occupied: 0.4468369018014193, val_patch_iou: 0.5095533807574699, elapsed_s: 1291.185163466}
  - {epoch: 19, step: 4389, loss_g: 20.032973768391134, loss_d: 0.1953712943054381, val_iou_occupied: 0.4474128496873642, val_patch_iou: 0.5075368611324197, elapsed_s: 1367.077876733}
  - {epoch: 20, step: 4620, loss_g: 19.482332014934325, loss_d: 0.19316778402952922, val_iou_occupied: 0.4488018862751549, val_patch_iou: 0.5090635121295358, elapsed_s: 1460.362528857}
  - {epoch: 21, step: 4851, loss_g: 18.945295829277534, loss_d: 0.19366808977477995, val_iou_occupied: 0.45240322801258376, val_patch_iou: 0.5122496429574909, elapsed_s: 1549.791724806}
  - {epoch: 22, step: 5082, loss_g: 18.459398017817247, loss_d: 0.19514836696706292, val_iou_occupied: 0.4526757721981407, val_patch_iou: 0.5122310053851119, elapsed_s: 1642.655206107}
  - {epoch: 23, step: 5313, loss_g: 18.061732853645886, loss_d: 0.19695243520009054, val_iou_occupied: 0.45175168016072764, val_patch_iou: 0.5119021737653531, elapsed_s: 1725.209777819}
  - {epoch: 23, step: 5532, loss_g: 17.73050962300061, loss_d: 0.2001537145136698, val_iou_occupied: 0.45083917152273073, val_patch_iou: 0.5111529546865323, elapsed_s: 1800.088600803}
