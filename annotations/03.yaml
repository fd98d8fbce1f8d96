# Route annotations for KITTI sequence 03: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '03'
made_by:
  command: kitti-lang annotate --seq 03 --seed 0
  road_graph: twin 03-bb25c3d26fe0200c (cache_dir()/twins)
  poses: gt
routes:
- id: 03-r01
  start_frame: 23
  end_frame: 127
  instruction: Take a right at the next intersection. That's it.
  encoding:
  - R
  waypoints:
  - frame: 104
    x: 56.19
    y: -7.39
    token: R
    junction: 1
  - frame: 127
    x: 55.77
    y: -22.64
    token: null
    junction: null
  turns: 1
  length_m: 55.4
- id: 03-s01
  start_frame: 311
  end_frame: 391
  instruction: Go straight on, skip the next right.
  encoding:
  - NR
  waypoints:
  - frame: 367
    x: 136.24
    y: -180.66
    token: NR
    junction: 11
  - frame: 391
    x: 143.35
    y: -196.09
    token: null
    junction: null
  turns: 0
  length_m: 65.8
- id: 03-s02
  start_frame: 392
  end_frame: 456
  instruction: Keep going straight and don't take the next right.
  encoding:
  - NR
  waypoints:
  - frame: 438
    x: 153.88
    y: -238.1
    token: NR
    junction: 13
  - frame: 456
    x: 155.96
    y: -254.32
    token: null
    junction: null
  turns: 0
  length_m: 58.9
- id: 03-s03
  start_frame: 511
  end_frame: 694
  instruction: Just keep straight past the next two lefts.
  encoding:
  - NL
  - NL
  waypoints:
  - frame: 576
    x: 161.0
    y: -343.52
    token: NL
    junction: 16
  - frame: 671
    x: 181.59
    y: -424.32
    token: NL
    junction: 18
  - frame: 694
    x: 186.86
    y: -440.75
    token: null
    junction: null
  turns: 0
  length_m: 150.0
