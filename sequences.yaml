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
# street: the street type (a key of `streets` below) of the sequence's twin under a KITTI-like profile.
kitti:
  "00": {frames: 4541, role: test, street: residential}
  "01": {frames: 1101, role: test, street: motorway}
  "02": {frames: 4661, role: test, street: suburban}
  "03": {frames: 801, role: test, street: country}
  "04": {frames: 271, role: validation, street: country}
  "05": {frames: 2761, role: finetune, street: residential}
  "06": {frames: 1101, role: finetune, street: residential}
  "07": {frames: 1101, role: finetune, street: residential}
  "08": {frames: 4071, role: validation, street: residential}
  "09": {frames: 1591, role: validation, street: country}
  "10": {frames: 1201, role: validation, street: country}
  # 11-21: KITTI publishes no ground truth; their twins follow SemanticKITTI's SuMa poses (not ground truth).
  # Role available: extra evaluation, reported apart from 00-03 (`sweep --seqs all`); not validation, so the
  # validation split that selections were made on stays 04, 08-10; never test (training uses towns, 05-07).
  # No street type is given: nothing in this repository says what their streets are; the KITTI-like profiles
  # use their generic cross-section there.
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

# Realism profile of the built-in twins and towns (see README "Realism profiles"): clean (the synth-1
# generator), kitti (KITTI-like streets and sensor) or kitti-random (kitti, parameters drawn per world).
# $KITTI_LANG_PROFILE and the --profile option of `twin` / `town` override it.
synthetic_profile: clean
# The realism profile of the digital twins of 00-21 (default: synthetic_profile): kitti, since reports/realism.md
# shows the KITTI-like twin of 00 closer to its real scans than the clean one on most measures (class shares,
# road and class IoUs, occupancy shares; not the range distribution, the vegetation IoU and the free-cell IoU).
# The towns stay clean. $KITTI_LANG_PROFILE=clean (or --profile clean) gives the clean twins.
twin_profile: kitti

# Street types under the KITTI-like profiles: overrides of the twin's road graph (`twin`: TwinSettings)
# and of the scenery (`scenery`: ScenerySettings). Priors: KITTI odometry was recorded in and around
# Karlsruhe; 00 and 05-08 are narrow residential streets with cars parked on both sides and buildings at
# the sidewalk, 01 a motorway, 03, 04, 09 and 10 country and suburban roads. `residential` is calibrated
# on the real scans of 00 frames 0-2 (../shared/kitti/drive00: carriageway ~7.5 m between the parked
# cars, the car ~1.3 m right of its centre, parking lanes 2.2 m on both kerbs, sidewalks ~2-2.5 m,
# facades ~1-4 m behind the sidewalk with hedges in front; cars parked on a kerbside strip that is
# labelled sidewalk (SemanticKITTI: road 27 %, parking 3 %, sidewalk 21 % of the points).
town_street: residential
streets:
  residential:
    note: narrow residential streets, cars parked on both kerbs, terraced facades close to the sidewalk
    twin: {lane_width: 3.75, ego_offset: 1.25, parking_share: 0.95, sidewalk: [1.2, 2.0]}
    scenery: {parking_occupancy: 0.85, parking_slot: [5.0, 6.8], setback: [0.5, 3.0], lot_width: [12.0, 30.0],
              no_gap_share: 0.7, lot_gap: [2.5, 6.0], park_lot_share: 0.05, hedge_share: 0.95, bush_share: 0.05,
              tree_lined_share: 0.95, tree_spacing: [7.0, 12.0], street_tree_crown: [2.5, 4.2],
              yard_tree_share: 0.3, back_row_share: 0.4, garden_bushes_per_10m: 30.0, garden_bush_size: [1.0, 2.0], hedge_height: [1.2, 2.6],
              forecourt: 4.0, carriageway_parking_class: 48, parking_bay_share: 0.25, parked_car_shift: [0.0, 0.5]}
  suburban:
    note: wider streets, detached houses behind front yards, some kerbside parking
    twin: {lane_width: 3.5, parking_share: 0.6, sidewalk: [1.8, 3.0]}
    scenery: {parking_occupancy: 0.5, setback: [2.0, 8.0], no_gap_share: 0.3, lot_gap: [3.0, 10.0],
              park_lot_share: 0.15, hedge_share: 0.6, forecourt: 2.0, tree_lined_share: 0.6}
  country:
    note: country roads - fields, hedgerows and trees, few buildings set far back, no parking
    twin: {lane_width: 3.25, parking_share: 0.05, sidewalk: [0.8, 2.0]}
    scenery: {parking_occupancy: 0.3, setback: [6.0, 20.0], park_lot_share: 0.45, lot_building_share: 0.4,
              hedge_share: 0.5, bush_share: 0.3, forecourt: 0.0, tree_lined_share: 0.5, tree_spacing: [8.0, 20.0],
              pedestrians_per_100m: 0.2, moving_pedestrians_per_100m: 0.05}
  motorway:
    note: a motorway - wide lanes, no parking, no sidewalks, guard rails and embankments, buildings far away
    twin: {lane_width: 3.75, parking_share: 0.0, sidewalk: [0.5, 1.0], ego_offset: 1.9}
    scenery: {setback: [15.0, 40.0], park_lot_share: 0.5, lot_building_share: 0.2, fence_share: 0.9,
              no_gap_share: 0.2, hedge_share: 0.2, forecourt: 0.0, tree_lined_share: 0.1, pedestrians_per_100m: 0.0,
              moving_pedestrians_per_100m: 0.0, moving_cars_per_100m: 2.0, lamp_spacing: [40.0, 80.0]}
