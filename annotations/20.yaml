# Route annotations for KITTI sequence 20: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '20'
made_by:
  command: kitti-lang annotate --seq 20 --seed 0
  road_graph: twin 20-5c47fdca43c0d8b0 (cache_dir()/twins)
  poses: semantickitti
  check: kitti_lang.replay.drivable.check_route
  dropped: []
  note: 'trajectory from SemanticKITTI''s SuMa poses (a SLAM estimate, NOT ground truth: KITTI publishes no ground truth for
    11-21)'
routes:
- id: 20-s01
  start_frame: 51
  end_frame: 183
  instruction: Go straight on, skip the next left.
  encoding:
  - NL
  waypoints:
  - frame: 150
    x: 65.23
    y: 1.54
    token: NL
    junction: 4
  - frame: 183
    x: 82.06
    y: 1.15
    token: null
    junction: null
  turns: 0
  length_m: 66.2
- id: 20-s02
  start_frame: 233
  end_frame: 396
  instruction: Keep going straight and don't take the next two lefts.
  encoding:
  - NL
  - NL
  waypoints:
  - frame: 286
    x: 169.79
    y: 4.15
    token: NL
    junction: 6
  - frame: 376
    x: 225.9
    y: 9.37
    token: NL
    junction: 8
  - frame: 396
    x: 243.41
    y: 11.27
    token: null
    junction: null
  turns: 0
  length_m: 122.8
- id: 20-s03
  start_frame: 429
  end_frame: 525
  instruction: Just keep straight past the next two lefts.
  encoding:
  - NL
  - NL
  waypoints:
  - frame: 465
    x: 325.18
    y: 22.09
    token: NL
    junction: 10
  - frame: 512
    x: 390.07
    y: 33.44
    token: NL
    junction: 12
  - frame: 525
    x: 406.1
    y: 36.54
    token: null
    junction: null
  turns: 0
  length_m: 130.5
- id: 20-s04
  start_frame: 558
  end_frame: 738
  instruction: Keep going straight and don't take the next three lefts.
  encoding:
  - NL
  - NL
  - NL
  waypoints:
  - frame: 610
    x: 488.62
    y: 53.09
    token: NL
    junction: 14
  - frame: 685
    x: 582.95
    y: 20.76
    token: NL
    junction: 16
  - frame: 725
    x: 634.74
    y: -2.15
    token: NL
    junction: 18
  - frame: 738
    x: 650.89
    y: -1.99
    token: null
    junction: null
  turns: 0
  length_m: 224.9
