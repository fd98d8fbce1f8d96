# Route annotations for KITTI sequence 18: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '18'
made_by:
  command: kitti-lang annotate --seq 18 --seed 0
  road_graph: twin 18-a01c0ce01f852895 (cache_dir()/twins)
  poses: semantickitti
  check: kitti_lang.replay.drivable.check_route
  dropped: []
  note: 'trajectory from SemanticKITTI''s SuMa poses (a SLAM estimate, NOT ground truth: KITTI publishes no ground truth for
    11-21)'
routes:
- id: 18-r01
  start_frame: 58
  end_frame: 353
  instruction: Turn left at the third opportunity. That's it.
  encoding:
  - NL
  - NL
  - L
  waypoints:
  - frame: 116
    x: 95.3
    y: -14.49
    token: NL
    junction: 6
  - frame: 207
    x: 157.98
    y: -42.88
    token: NL
    junction: 8
  - frame: 329
    x: 225.2
    y: -52.52
    token: L
    junction: 1
  - frame: 353
    x: 232.13
    y: -38.23
    token: null
    junction: null
  turns: 1
  length_m: 208.9
- id: 18-s04
  start_frame: 541
  end_frame: 857
  instruction: Keep going straight and don't take the next three lefts.
  encoding:
  - NL
  - NL
  - NL
  waypoints:
  - frame: 613
    x: 376.92
    y: 68.94
    token: NL
    junction: 17
  - frame: 726
    x: 455.37
    y: 21.66
    token: NL
    junction: 19
  - frame: 838
    x: 458.47
    y: -60.92
    token: NL
    junction: 22
  - frame: 857
    x: 457.03
    y: -77.53
    token: null
    junction: null
  turns: 0
  length_m: 242.9
- id: 18-s05
  start_frame: 858
  end_frame: 1044
  instruction: Keep going straight and don't take the next two lefts.
  encoding:
  - NL
  - NL
  waypoints:
  - frame: 901
    x: 453.16
    y: -115.67
    token: NL
    junction: 25
  - frame: 1023
    x: 435.57
    y: -175.67
    token: NL
    junction: 27
  - frame: 1044
    x: 425.92
    y: -189.87
    token: null
    junction: null
  turns: 0
  length_m: 117.5
- id: 18-s06
  start_frame: 1054
  end_frame: 1710
  instruction: Keep going straight and don't take the next three rights.
  encoding:
  - NR
  - NR
  - NR
  waypoints:
  - frame: 1116
    x: 387.92
    y: -232.21
    token: NR
    junction: 29
  - frame: 1248
    x: 295.85
    y: -274.91
    token: NR
    junction: 31
  - frame: 1688
    x: 249.04
    y: -14.44
    token: NR
    junction: 11
  - frame: 1710
    x: 259.26
    y: -1.04
    token: null
    junction: null
  turns: 0
  length_m: 484.7
