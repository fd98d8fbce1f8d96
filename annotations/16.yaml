# Route annotations for KITTI sequence 16: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '16'
made_by:
  command: kitti-lang annotate --seq 16 --seed 0
  road_graph: twin 16-3422fe916ae3bdb3 (cache_dir()/twins)
  poses: semantickitti
  check: kitti_lang.replay.drivable.check_route
  dropped: []
  note: 'trajectory from SemanticKITTI''s SuMa poses (a SLAM estimate, NOT ground truth: KITTI publishes no ground truth for
    11-21)'
routes:
- id: 16-s01
  start_frame: 44
  end_frame: 102
  instruction: Just keep straight past the next left.
  encoding:
  - NL
  waypoints:
  - frame: 90
    x: 73.18
    y: 0.28
    token: NL
    junction: 28
  - frame: 102
    x: 83.85
    y: 0.31
    token: null
    junction: null
  turns: 0
  length_m: 48.8
- id: 16-r01
  start_frame: 446
  end_frame: 806
  instruction: Okay, take the second right. Then turn left at the third opportunity. That's it.
  encoding:
  - NR
  - R
  - NL
  - NL
  - L
  waypoints:
  - frame: 486
    x: 155.81
    y: -231.39
    token: NR
    junction: 22
  - frame: 527
    x: 129.55
    y: -231.75
    token: R
    junction: 3
  - frame: 593
    x: 114.67
    y: -169.74
    token: NL
    junction: 24
  - frame: 681
    x: 102.18
    y: -67.24
    token: NL
    junction: 26
  - frame: 794
    x: 89.57
    y: 2.25
    token: L
    junction: 4
  - frame: 806
    x: 79.36
    y: 2.19
    token: null
    junction: null
  turns: 2
  length_m: 320.1
- id: 16-s05
  start_frame: 925
  end_frame: 1060
  instruction: Keep going straight and don't take the next two lefts.
  encoding:
  - NL
  - NL
  waypoints:
  - frame: 964
    x: 21.54
    y: -45.73
    token: NL
    junction: 30
  - frame: 1044
    x: 31.65
    y: -132.68
    token: NL
    junction: 32
  - frame: 1060
    x: 34.41
    y: -150.23
    token: null
    junction: null
  turns: 0
  length_m: 139.4
- id: 16-r02
  start_frame: 1202
  end_frame: 1588
  instruction: Please turn right at the next junction and then skip the first three rights and take the next one.
  encoding:
  - R
  - NR
  - NR
  - NR
  - R
  waypoints:
  - frame: 1289
    x: -16.42
    y: -278.52
    token: R
    junction: 7
  - frame: 1348
    x: -32.18
    y: -224.23
    token: NR
    junction: 36
  - frame: 1420
    x: -46.74
    y: -138.62
    token: NR
    junction: 38
  - frame: 1489
    x: -55.53
    y: -56.65
    token: NR
    junction: 40
  - frame: 1562
    x: -49.15
    y: -3.52
    token: R
    junction: 8
  - frame: 1588
    x: -27.17
    y: -1.39
    token: null
    junction: null
  turns: 2
  length_m: 374.3
- id: 16-s09
  start_frame: 1599
  end_frame: 1730
  instruction: Just keep straight past the next two rights.
  encoding:
  - NR
  - NR
  waypoints:
  - frame: 1644
    x: 32.4
    y: 0.01
    token: NR
    junction: 5
  - frame: 1716
    x: 112.88
    y: 0.02
    token: NR
    junction: 4
  - frame: 1730
    x: 128.75
    y: -0.28
    token: null
    junction: null
  turns: 0
  length_m: 144.0
