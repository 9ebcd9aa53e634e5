format: millimap-model
version: 1
kind: reconstruction
code_version: "0.1.0 d212175786c6-dirty"
torch_version: "1.13.0"
seed: 2
world_size: 1
dataset: {path: "/work/r28/ds_hits", train_pairs: 3708, test_pairs: 489, manifest_fnv1a: "2c8968a4006f7373"}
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
progress: {epoch: 20, step: 4625, total_steps: 462000, elapsed_s: 1800.370974434, finished: true}
metrics:
  - {epoch: 1, step: 231, loss_g: 40.93704466386275, loss_d: 0.33296411084535316, val_iou_occupied: 0.2604199239292963, val_patch_iou: 0.3454511497268089, elapsed_s: 84.140026549}
  - {epoch: 2, step: 462, loss_g: 34.58857990446545, loss_d: 0.23798525226967676, val_iou_occupied: 0.3594090210927259, val_patch_iou: 0.43602236179123094, elapsed_s: 169.872972058}
  - {epoch: 3, step: 693, loss_g: 32.34026563735235, loss_d: 0.19748463336523478, val_iou_occupied: 0.39027031250872113, val_patch_iou: 0.45941216265020773, elapsed_s: 269.631142548}
  - {epoch: 4, step: 924, loss_g: 30.747238481199588, loss_d: 0.18179673130636093, val_iou_occupied: 0.3883455696132074, val_patch_iou: 0.4532182073268701, elapsed_s: 371.104313866}
  - {epoch: 5, step: 1155, loss_g: 29.396100296086562, loss_d: 0.18096369401717083, val_iou_occupied: 0.40510995793836546, val_patch_iou: 0.47380521529865754, elapsed_s: 463.586969484}
  - {epoch: 6, step: 1386, loss_g: 28.30033861300646, loss_d: 0.18024620223483998, val_iou_occupied: 0.41850885175155156, val_patch_iou: 0.4816505114006694, elapsed_s: 560.820870119}
  - {epoch: 7, step: 1617, loss_g: 27.509486359435243, loss_d: 0.17948018927207757, val_iou_occupied: 0.40571344989761243, val_patch_iou: 0.47093279338235017, elapsed_s: 657.393138896}
  - {epoch: 8, step: 1848, loss_g: 26.760890564361176, loss_d: 0.18210847598391694, val_iou_occupied: 0.421830235192218, val_patch_iou: 0.4861373892736787, elapsed_s: 740.818465608}
  - {epoch: 9, step: 2079, loss_g: 26.010610225396753, loss_d: 0.18516820424046868, val_iou_occupied: 0.42585470085470084, val_patch_iou: 0.4869686125848613, elapsed_s: 830.860665125}
  - {epoch: 10, step: 2310, loss_g: 25.301141615037793, loss_d: 0.18598566826803858, val_iou_occupied: 0.421809647864488, val_patch_iou: 0.4808708017665509, elapsed_s: 911.863008706}
  - {epoch: 11, step: 2541, loss_g: 24.608526882155118, loss_d: 0.18491959971782965, val_iou_occupied: 0.42601214011249094, val_patch_iou: 0.48685832941517687, elapsed_s: 1003.879563554}
  - {epoch: 12, step: 2772, loss_g: 23.701455128657354, loss_d: 0.18740436283153888, val_iou_occupied: 0.43343340022888227, val_patch_iou: 0.49457145156993915, elapsed_s: 1102.572289972}
  - {epoch: 13, step: 3003, loss_g: 22.83931740434655, loss_d: 0.18648526798208037, val_iou_occupied: 0.43928603123890664, val_patch_iou: 0.49844848384940554, elapsed_s: 1182.847671405}
  - {epoch: 14, step: 3234, loss_g: 22.132634200058973, loss_d: 0.18926746998127406, val_iou_occupied: 0.4405846747372622, val_patch_iou: 0.5009091927923134, elapsed_s: 1289.103434912}
  - {epoch: 15, step: 3465, loss_g: 21.52866744169425, loss_d: 0.1874238464545894, val_iou_occupied: 0.44267461622656246, val_patch_iou: 0.5012945422833944, elapsed_s: 1378.057549295}
  - {epoch: 16, step: 3696, loss_g: 20.78928631208676, loss_d: 0.19114950344418036, val_iou_occupied: 0.4403422429173502, val_patch_iou: 0.499352938290598, elapsed_s: 1460.176546841}
  - {epoch: 17, step: 3927, loss_g: 20.260300706475327, loss_d: 0.19215455328747308, val_iou_occupied: 0.4433643256558148, val_patch_iou: 0.5020892246094703, elapsed_s: 1541.716399704}
  - {epoch: 18, step: 4158, loss_g: 19.719674110412598, loss_d: 0.19499537539043468, val_iou_occupied: 0.4436038552256121, val_patch_iou: 0.5029839664415269, elapsed_s: 1621.913507943}
  - {epoch: 19, step: 4389, loss_g: 19.258431764908167, loss_d: 0.1971675677152423, val_iou_occupied: 0.44425413330102326, val_patch_iou: 0.5035108901616148, elapsed_s: 1701.708580719}
  - {epoch: 20, step: 4620, loss_g: 18.917465230603238, loss_d: 0.19935585245554582, val_iou_occupied: 0.44375848666597034, val_patch_iou: 0.5027491679135928, elapsed_s: 1794.616141192}
  - {epoch: 20, step: 4625, loss_g: 18.62123794555664, loss_d: 0.18678882122039794, val_iou_occupied: 0.44374378061586334, val_patch_iou: 0.5027496472899137, elapsed_s: 1800.370974434}
