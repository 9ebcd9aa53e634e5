format: millimap-model
version: 1
kind: reconstruction
code_version: "0.1.0 8a63eba7994e-dirty"
torch_version: "1.13.0"
seed: 1
world_size: 1
dataset: {path: "/work/r26/ds_truth", train_pairs: 3708, test_pairs: 489, manifest_fnv1a: "2c8968a4006f7373"}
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
progress: {epoch: 25, step: 5837, total_steps: 462000, elapsed_s: 1800.275524745, finished: true}
metrics:
  - {epoch: 1, step: 231, loss_g: 41.41505884608149, loss_d: 0.3136469643256623, val_iou_occupied: 0.12053792032378756, val_patch_iou: 0.14046164782753606, elapsed_s: 73.469540064}
  - {epoch: 2, step: 462, loss_g: 36.31360650165772, loss_d: 0.2656966176899997, val_iou_occupied: 0.28422230511003355, val_patch_iou: 0.2904810300846057, elapsed_s: 144.477002624}
  - {epoch: 3, step: 693, loss_g: 34.1144042654987, loss_d: 0.2406876070416851, val_iou_occupied: 0.33664223144048727, val_patch_iou: 0.33596659770344844, elapsed_s: 217.710689356}
  - {epoch: 4, step: 924, loss_g: 32.65401677548628, loss_d: 0.2277826021114985, val_iou_occupied: 0.3576190266654933, val_patch_iou: 0.3561718801448759, elapsed_s: 290.198829117}
  - {epoch: 5, step: 1155, loss_g: 31.59382695449895, loss_d: 0.21018327598447922, val_iou_occupied: 0.37081048469635103, val_patch_iou: 0.36671480406552404, elapsed_s: 357.416090658}
  - {epoch: 6, step: 1386, loss_g: 30.579714192972556, loss_d: 0.19977766733406943, val_iou_occupied: 0.3654916512059369, val_patch_iou: 0.36193978880557864, elapsed_s: 428.530816772}
  - {epoch: 7, step: 1617, loss_g: 29.712441952197583, loss_d: 0.18944672220971162, val_iou_occupied: 0.37877263581488935, val_patch_iou: 0.3778638827541772, elapsed_s: 502.204190492}
  - {epoch: 8, step: 1848, loss_g: 28.869326546078636, loss_d: 0.1890084919604388, val_iou_occupied: 0.3685486436383182, val_patch_iou: 0.3671189389463807, elapsed_s: 576.388963607}
  - {epoch: 9, step: 2079, loss_g: 28.09828266127285, loss_d: 0.18492855331598423, val_iou_occupied: 0.3707848062723605, val_patch_iou: 0.36550446598731673, elapsed_s: 650.048643112}
  - {epoch: 10, step: 2310, loss_g: 27.7762204124814, loss_d: 0.18390877641640702, val_iou_occupied: 0.377209797657082, val_patch_iou: 0.36912980528292794, elapsed_s: 719.313847919}
  - {epoch: 11, step: 2541, loss_g: 27.140796603578508, loss_d: 0.1871293383565816, val_iou_occupied: 0.3952933244158796, val_patch_iou: 0.39284992024573867, elapsed_s: 789.551314181}
  - {epoch: 12, step: 2772, loss_g: 26.476618151644093, loss_d: 0.18189626238691858, val_iou_occupied: 0.40379887910669815, val_patch_iou: 0.3996913565891093, elapsed_s: 855.536712919}
  - {epoch: 13, step: 3003, loss_g: 25.92122833450119, loss_d: 0.1844052616264913, val_iou_occupied: 0.39819114602198086, val_patch_iou: 0.3921155273580994, elapsed_s: 918.638048553}
  - {epoch: 14, step: 3234, loss_g: 25.47321908298509, loss_d: 0.1768912894578723, val_iou_occupied: 0.40098291015095855, val_patch_iou: 0.3944506649940758, elapsed_s: 984.204823518}
  - {epoch: 15, step: 3465, loss_g: 24.73032744931968, loss_d: 0.1768546856262467, val_iou_occupied: 0.40248806906536544, val_patch_iou: 0.3975428334841307, elapsed_s: 1049.819802555}
  - {epoch: 16, step: 3696, loss_g: 24.13957015363685, loss_d: 0.17226906059495298, val_iou_occupied: 0.3987585337217898, val_patch_iou: 0.393475659866352, elapsed_s: 1128.54229528}
  - {epoch: 17, step: 3927, loss_g: 23.545130576922265, loss_d: 0.17789635684712107, val_iou_occupied: 0.40977574862360683, val_patch_iou: 0.40486388665577755, elapsed_s: 1203.067458619}
  - {epoch: 18, step: 4158, loss_g: 22.975563363079385, loss_d: 0.1711579022921009, val_iou_occupied: 0.4063353212629956, val_patch_iou: 0.3997909351788347, elapsed_s: 1278.376900455}
  - {epoch: 19, step: 4389, loss_g: 22.56166355744069, loss_d: 0.17135796121833644, val_iou_occupied: 0.4026826882772111, val_patch_iou: 0.39775193454966085, elapsed_s: 1355.295952835}
  - {epoch: 20, step: 4620, loss_g: 22.138514696261584, loss_d: 0.17171821888391073, val_iou_occupied: 0.40611036281615465, val_patch_iou: 0.3988404152693359, elapsed_s: 1426.788638379}
  - {epoch: 21, step: 4851, loss_g: 21.604113673750973, loss_d: 0.16875935316859902, val_iou_occupied: 0.4074596264267302, val_patch_iou: 0.4024647482140494, elapsed_s: 1494.03967056}
  - {epoch: 22, step: 5082, loss_g: 21.103308413451884, loss_d: 0.16901847475018852, val_iou_occupied: 0.41082421386516965, val_patch_iou: 0.4056708989424479, elapsed_s: 1562.884432775}
  - {epoch: 23, step: 5313, loss_g: 20.696408172706505, loss_d: 0.1699748034407566, val_iou_occupied: 0.40768700596609875, val_patch_iou: 0.4027966252195852, elapsed_s: 1629.49178825}
  - {epoch: 24, step: 5544, loss_g: 20.383421435500637, loss_d: 0.17478268071041478, val_iou_occupied: 0.40780845880597977, val_patch_iou: 0.4031747597810794, elapsed_s: 1704.400981648}
  - {epoch: 25, step: 5775, loss_g: 20.062685186212715, loss_d: 0.17640750477840375, val_iou_occupied: 0.40849737936794317, val_patch_iou: 0.40392865183270943, elapsed_s: 1778.734057713}
  - {epoch: 25, step: 5837, loss_g: 20.15868926817371, loss_d: 0.17989379323778615, val_iou_occupied: 0.4084063497504231, val_patch_iou: 0.40398707931287126, elapsed_s: 1800.275524745}
