# kitti-lang sequences: where data lives and what each sequence is for.
#
# Data root precedence: the --root option > the KITTI_ROOT environment variable > data_root below.
# The root holds the KITTI odometry layout (see README): sequences/NN/{velodyne,labels,calib.txt,times.txt}
# and poses/NN.txt. When a KITTI sequence has no scans under the root, kitti-lang uses its built-in
# digital twin (built into the cache on first use) and says so.
data_root: ~/data/kitti

# KITTI odometry sequences (ground truth for 00-10). Roles (the evaluation protocol, see README "Protocol"):
#   finetune    05, 06, 07 - the waypoint network is fine-tuned on their twins (as in the paper)
#   test        00, 01, 02, 03 - reported once; never read by training, checkpoint selection or tuning
#   validation  04, 08, 09, 10 - every selection, threshold search, early stopping and ablation uses these
#   available   11-21 and anything else (extra evaluation only)
kitti:
  "00": {frames: 4541, role: test}
  "01": {frames: 1101, role: test}
  "02": {frames: 4661, role: test}
  "03": {frames: 801, role: test}
  "04": {frames: 271, role: validation}
  "05": {frames: 2761, role: finetune}
  "06": {frames: 1101, role: finetune}
  "07": {frames: 1101, role: finetune}
  "08": {frames: 4071, role: validation}
  "09": {frames: 1591, role: validation}
  "10": {frames: 1201, role: validation}
  # 11-21: KITTI publishes no ground truth; their twins follow SemanticKITTI's SuMa poses (not ground truth).
  # Role available: extra evaluation, reported apart from 00-03 (`sweep --seqs all`); not validation, so the
  # validation split that selections were made on stays 04, 08-10; never test (training uses towns, 05-07).
  "11": {frames: 921, role: available}
  "12": {frames: 1061, role: available}
  "13": {frames: 3281, role: available}
  "14": {frames: 631, role: available}
  "15": {frames: 1901, role: available}
  "16": {frames: 1731, role: available}
  "17": {frames: 491, role: available}
  "18": {frames: 1801, role: available}
  "19": {frames: 4981, role: available}
  "20": {frames: 831, role: available}
  "21": {frames: 2721, role: available}

# Procedural towns (kitti-lang's stand-in for CARLA, whose Town1 trained the paper's waypoint network and
# whose Town2 was held out). Each is a seed and a size; `kitti-lang town --seed S` builds any other seed.
# traffic_light_share: the share of junctions with traffic lights.
towns:
  town1: {seed: 1, size_m: 320, role: train, traffic_light_share: 0.5}
  town2: {seed: 2, size_m: 260, role: test, traffic_light_share: 0.5}

# Roles of the towns generated from other seeds (`<town>-seedS`: town's size and settings, seed S). A seed not
# listed here is "available". Seeds of a test town (2) are test for every base town.
#   train       the extra base towns the shipped CNN-D was trained on
#   validation  towns for selection and diagnosis (7, 11, 23 were used to diagnose the replay loop)
#   test        the unseen-seed towns of reports/unseen, run only with frozen code
town_seeds:
  train: [13, 25, 34]
  validation: [7, 11, 23]
  test: [31, 42]
