# Route annotations for KITTI sequence 13: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '13'
made_by:
  command: kitti-lang annotate --seq 13 --seed 0
  road_graph: twin 13-94533adfc82765f8 (cache_dir()/twins)
  poses: semantickitti
  check: kitti_lang.replay.drivable.check_route
  dropped:
  - 13-r01
  - 13-r02
  note: 'trajectory from SemanticKITTI''s SuMa poses (a SLAM estimate, NOT ground truth: KITTI publishes no ground truth for
    11-21)'
routes:
- id: 13-r03
  start_frame: 2380
  end_frame: 3204
  instruction: Please turn left at the second opportunity, then turn left at the next junction, then turn left at the third
    opportunity, and you're there.
  encoding:
  - NL
  - L
  - L
  - NL
  - NL
  - L
  waypoints:
  - frame: 2603
    x: 169.39
    y: 220.11
    token: NL
    junction: 41
  - frame: 2700
    x: 155.57
    y: 280.09
    token: L
    junction: 7
  - frame: 2906
    x: -30.15
    y: 260.64
    token: L
    junction: 8
  - frame: 2966
    x: -26.31
    y: 196.67
    token: NL
    junction: 47
  - frame: 3054
    x: -24.31
    y: 110.23
    token: NL
    junction: 50
  - frame: 3176
    x: -7.88
    y: 0.16
    token: L
    junction: 6
  - frame: 3204
    x: 14.24
    y: 0.79
    token: null
    junction: null
  turns: 3
  length_m: 753.6
