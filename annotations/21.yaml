# Route annotations for KITTI sequence 21: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '21'
made_by:
  command: kitti-lang annotate --seq 21 --seed 0
  road_graph: twin 21-f6b6a964c56476ec (cache_dir()/twins)
  poses: semantickitti
  check: kitti_lang.replay.drivable.check_route
  dropped: []
  note: 'trajectory from SemanticKITTI''s SuMa poses (a SLAM estimate, NOT ground truth: KITTI publishes no ground truth for
    11-21)'
routes:
- id: 21-s01
  start_frame: 22
  end_frame: 75
  instruction: Go straight on, skip the next left.
  encoding:
  - NL
  waypoints:
  - frame: 62
    x: 61.65
    y: -34.86
    token: NL
    junction: 5
  - frame: 75
    x: 64.61
    y: -51.99
    token: null
    junction: null
  turns: 0
  length_m: 65.2
- id: 21-s02
  start_frame: 100
  end_frame: 360
  instruction: Keep going straight and don't take the next two rights.
  encoding:
  - NR
  - NR
  waypoints:
  - frame: 129
    x: 71.79
    y: -137.72
    token: NR
    junction: 7
  - frame: 354
    x: -106.07
    y: 57.85
    token: NR
    junction: 15
  - frame: 360
    x: -110.2
    y: 72.35
    token: null
    junction: null
  turns: 0
  length_m: 485.5
- id: 21-s03
  start_frame: 361
  end_frame: 548
  instruction: Just keep straight past the next two rights.
  encoding:
  - NR
  - NR
  waypoints:
  - frame: 377
    x: -120.88
    y: 112.79
    token: NR
    junction: 17
  - frame: 540
    x: -176.66
    y: 475.78
    token: NR
    junction: 25
  - frame: 548
    x: -177.42
    y: 493.63
    token: null
    junction: null
  turns: 0
  length_m: 425.2
- id: 21-s04
  start_frame: 561
  end_frame: 813
  instruction: Keep going straight and don't take the next three rights.
  encoding:
  - NR
  - NR
  - NR
  waypoints:
  - frame: 582
    x: -178.86
    y: 569.25
    token: NR
    junction: 27
  - frame: 692
    x: -166.53
    y: 814.77
    token: NR
    junction: 33
  - frame: 806
    x: -136.47
    y: 1063.82
    token: NR
    junction: 40
  - frame: 813
    x: -134.45
    y: 1080.05
    token: null
    junction: null
  turns: 0
  length_m: 559.4
- id: 21-s05
  start_frame: 826
  end_frame: 893
  instruction: Keep going straight and don't take the next two rights.
  encoding:
  - NR
  - NR
  waypoints:
  - frame: 847
    x: -124.69
    y: 1154.17
    token: NR
    junction: 42
  - frame: 886
    x: -112.11
    y: 1239.25
    token: NR
    junction: 45
  - frame: 893
    x: -109.78
    y: 1254.83
    token: null
    junction: null
  turns: 0
  length_m: 147.8
- id: 21-s06
  start_frame: 897
  end_frame: 1024
  instruction: Keep going straight and don't take the next three rights.
  encoding:
  - NR
  - NR
  - NR
  waypoints:
  - frame: 919
    x: -101.6
    y: 1311.46
    token: NR
    junction: 47
  - frame: 989
    x: -76.99
    y: 1463.5
    token: NR
    junction: 51
  - frame: 1016
    x: -67.64
    y: 1522.43
    token: NR
    junction: 53
  - frame: 1024
    x: -64.9
    y: 1539.92
    token: null
    junction: null
  turns: 0
  length_m: 279.8
