# Route annotations for KITTI sequence 14: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '14'
made_by:
  command: kitti-lang annotate --seq 14 --seed 1
  road_graph: twin 14-dd691d44f8261fea (cache_dir()/twins)
  poses: semantickitti
  check: kitti_lang.replay.drivable.check_route
  dropped: []
  note: 'trajectory from SemanticKITTI''s SuMa poses (a SLAM estimate, NOT ground truth: KITTI publishes no ground truth for
    11-21)'
routes:
- id: 14-r01
  start_frame: 34
  end_frame: 226
  instruction: Skip the first right and take the next one. That's it.
  encoding:
  - NR
  - R
  waypoints:
  - frame: 132
    x: 61.42
    y: 3.37
    token: NR
    junction: 3
  - frame: 193
    x: 82.87
    y: -5.0
    token: R
    junction: 1
  - frame: 226
    x: 83.99
    y: -26.96
    token: null
    junction: null
  turns: 1
  length_m: 100.2
- id: 14-r02
  start_frame: 367
  end_frame: 589
  instruction: Okay, turn left at the second opportunity, and you're there.
  encoding:
  - NL
  - L
  waypoints:
  - frame: 447
    x: 53.47
    y: -42.95
    token: NL
    junction: 7
  - frame: 547
    x: 37.82
    y: 2.01
    token: L
    junction: 3
  - frame: 589
    x: 16.13
    y: 0.76
    token: null
    junction: null
  turns: 1
  length_m: 126.8
