# Route annotations for KITTI sequence 17: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '17'
made_by:
  command: kitti-lang annotate --seq 17 --seed 0
  road_graph: twin 17-831b0ee3d38bab56 (cache_dir()/twins)
  poses: semantickitti
  check: kitti_lang.replay.drivable.check_route
  dropped: []
  note: 'trajectory from SemanticKITTI''s SuMa poses (a SLAM estimate, NOT ground truth: KITTI publishes no ground truth for
    11-21)'
routes:
- id: 17-s01
  start_frame: 9
  end_frame: 42
  instruction: Go straight on, skip the next left.
  encoding:
  - NL
  waypoints:
  - frame: 33
    x: 64.41
    y: 2.49
    token: NL
    junction: 4
  - frame: 42
    x: 82.14
    y: 4.01
    token: null
    junction: null
  turns: 0
  length_m: 64.6
- id: 17-s02
  start_frame: 63
  end_frame: 122
  instruction: Keep going straight and don't take the next two lefts.
  encoding:
  - NL
  - NL
  waypoints:
  - frame: 86
    x: 169.45
    y: 15.83
    token: NL
    junction: 6
  - frame: 114
    x: 225.18
    y: 25.42
    token: NL
    junction: 8
  - frame: 122
    x: 240.97
    y: 28.2
    token: null
    junction: null
  turns: 0
  length_m: 118.7
- id: 17-s03
  start_frame: 139
  end_frame: 309
  instruction: Just keep straight past the next two lefts.
  encoding:
  - NL
  - NL
  waypoints:
  - frame: 163
    x: 322.86
    y: 43.13
    token: NL
    junction: 11
  - frame: 299
    x: 589.26
    y: 94.36
    token: NL
    junction: 17
  - frame: 309
    x: 606.73
    y: 98.81
    token: null
    junction: null
  turns: 0
  length_m: 338.0
- id: 17-s04
  start_frame: 310
  end_frame: 476
  instruction: Keep going straight and don't take the next three lefts.
  encoding:
  - NL
  - NL
  - NL
  waypoints:
  - frame: 330
    x: 642.58
    y: 107.27
    token: NL
    junction: 19
  - frame: 397
    x: 751.23
    y: 115.6
    token: NL
    junction: 22
  - frame: 455
    x: 838.46
    y: 104.24
    token: NL
    junction: 25
  - frame: 476
    x: 855.31
    y: 101.91
    token: null
    junction: null
  turns: 0
  length_m: 249.4
