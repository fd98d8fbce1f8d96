# kitti-lang sequences: where data lives and what each sequence is for.
#
# Data root precedence: the --root option > the KITTI_ROOT environment variable > data_root below.
# The root holds the KITTI odometry layout (see README): sequences/NN/{velodyne,labels,calib.txt,times.txt}
# and poses/NN.txt. When a KITTI sequence has no scans under the root, kitti-lang uses its built-in
# digital twin (built into the cache on first use) and says so.
data_root: ~/data/kitti

# KITTI odometry sequences with ground truth. Roles follow the paper (Talk to the Vehicle, IROS 2019):
# fine-tune on 05, 06, 07; test on 00, 01, 02, 03; the rest are available.
kitti:
  "00": {frames: 4541, role: test}
  "01": {frames: 1101, role: test}
  "02": {frames: 4661, role: test}
  "03": {frames: 801, role: test}
  "04": {frames: 271, role: available}
  "05": {frames: 2761, role: finetune}
  "06": {frames: 1101, role: finetune}
  "07": {frames: 1101, role: finetune}
  "08": {frames: 4071, role: available}
  "09": {frames: 1591, role: available}
  "10": {frames: 1201, role: available}

# Procedural towns (kitti-lang's stand-in for CARLA, whose Town1 trained the paper's waypoint network and
# whose Town2 was held out). Each is a seed and a size; `kitti-lang town --seed S` builds any other seed.
# traffic_light_share: the share of junctions with traffic lights.
towns:
  town1: {seed: 1, size_m: 320, role: train, traffic_light_share: 0.5}
  town2: {seed: 2, size_m: 260, role: test, traffic_light_share: 0.5}
