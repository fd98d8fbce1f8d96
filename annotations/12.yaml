# Route annotations for KITTI sequence 12: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '12'
made_by:
  command: kitti-lang annotate --seq 12 --seed 0
  road_graph: twin 12-86074efb6b2250c9 (cache_dir()/twins)
  poses: semantickitti
  check: kitti_lang.replay.drivable.check_route
  dropped: []
  note: 'trajectory from SemanticKITTI''s SuMa poses (a SLAM estimate, NOT ground truth: KITTI publishes no ground truth for
    11-21)'
routes:
- id: 12-s01
  start_frame: 7
  end_frame: 34
  instruction: Go straight on, skip the next left.
  encoding:
  - NL
  waypoints:
  - frame: 27
    x: 65.9
    y: 4.65
    token: NL
    junction: 4
  - frame: 34
    x: 82.3
    y: 6.95
    token: null
    junction: null
  turns: 0
  length_m: 65.4
- id: 12-s02
  start_frame: 51
  end_frame: 106
  instruction: Keep going straight and don't take the next two rights.
  encoding:
  - NR
  - NR
  waypoints:
  - frame: 72
    x: 168.1
    y: 21.51
    token: NR
    junction: 6
  - frame: 98
    x: 225.01
    y: 27.83
    token: NR
    junction: 8
  - frame: 106
    x: 242.1
    y: 28.4
    token: null
    junction: null
  turns: 0
  length_m: 121.9
- id: 12-s03
  start_frame: 122
  end_frame: 184
  instruction: Just keep straight past the next two lefts.
  encoding:
  - NL
  - NL
  waypoints:
  - frame: 145
    x: 323.63
    y: 20.91
    token: NL
    junction: 11
  - frame: 176
    x: 385.28
    y: 3.07
    token: NL
    junction: 14
  - frame: 184
    x: 400.68
    y: -3.16
    token: null
    junction: null
  turns: 0
  length_m: 128.8
- id: 12-s04
  start_frame: 202
  end_frame: 309
  instruction: Keep going straight and don't take the next three lefts.
  encoding:
  - NL
  - NL
  - NL
  waypoints:
  - frame: 225
    x: 474.39
    y: -45.48
    token: NL
    junction: 16
  - frame: 275
    x: 549.1
    y: -117.49
    token: NL
    junction: 19
  - frame: 301
    x: 581.27
    y: -163.17
    token: NL
    junction: 22
  - frame: 309
    x: 590.66
    y: -177.96
    token: null
    junction: null
  turns: 0
  length_m: 225.6
- id: 12-s05
  start_frame: 329
  end_frame: 400
  instruction: Keep going straight and don't take the next two lefts.
  encoding:
  - NL
  - NL
  waypoints:
  - frame: 350
    x: 636.54
    y: -255.49
    token: NL
    junction: 25
  - frame: 392
    x: 681.68
    y: -333.31
    token: NL
    junction: 27
  - frame: 400
    x: 689.96
    y: -348.22
    token: null
    junction: null
  turns: 0
  length_m: 153.1
- id: 12-s06
  start_frame: 417
  end_frame: 597
  instruction: Keep going straight and don't take the next three rights.
  encoding:
  - NR
  - NR
  - NR
  waypoints:
  - frame: 440
    x: 731.64
    y: -423.46
    token: NR
    junction: 29
  - frame: 513
    x: 808.97
    y: -565.15
    token: NR
    junction: 34
  - frame: 590
    x: 864.78
    y: -732.92
    token: NR
    junction: 39
  - frame: 597
    x: 865.9
    y: -748.66
    token: null
    junction: null
  turns: 0
  length_m: 405.0
