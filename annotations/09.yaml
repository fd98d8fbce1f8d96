# Route annotations for KITTI sequence 09: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: 09
made_by:
  command: kitti-lang annotate --seq 09 --seed 0
  road_graph: twin 09-c422ba9a64323a40 (cache_dir()/twins)
  poses: gt
routes:
- id: 09-s01
  start_frame: 16
  end_frame: 92
  instruction: Go straight on, skip the next left.
  encoding:
  - NL
  waypoints:
  - frame: 76
    x: 49.54
    y: 20.13
    token: NL
    junction: 6
  - frame: 92
    x: 63.17
    y: 30.59
    token: null
    junction: null
  turns: 0
  length_m: 65.6
- id: 09-s02
  start_frame: 113
  end_frame: 340
  instruction: Keep going straight and don't take the next two rights.
  encoding:
  - NR
  - NR
  waypoints:
  - frame: 153
    x: 104.29
    y: 90.21
    token: NR
    junction: 8
  - frame: 322
    x: 234.67
    y: 62.35
    token: NR
    junction: 13
  - frame: 340
    x: 235.53
    y: 44.67
    token: null
    junction: null
  turns: 0
  length_m: 264.6
- id: 09-s03
  start_frame: 341
  end_frame: 603
  instruction: Just keep straight past the next two lefts.
  encoding:
  - NL
  - NL
  waypoints:
  - frame: 389
    x: 248.48
    y: -0.61
    token: NL
    junction: 16
  - frame: 587
    x: 420.96
    y: -70.67
    token: NL
    junction: 21
  - frame: 603
    x: 437.95
    y: -65.64
    token: null
    junction: null
  turns: 0
  length_m: 269.6
- id: 09-s04
  start_frame: 604
  end_frame: 925
  instruction: Keep going straight and don't take the next three lefts.
  encoding:
  - NL
  - NL
  - NL
  waypoints:
  - frame: 652
    x: 482.14
    y: -52.96
    token: NL
    junction: 24
  - frame: 723
    x: 527.5
    y: -83.56
    token: NL
    junction: 26
  - frame: 908
    x: 484.22
    y: -281.29
    token: NL
    junction: 32
  - frame: 925
    x: 495.04
    y: -294.34
    token: null
    junction: null
  turns: 0
  length_m: 342.8
- id: 09-s05
  start_frame: 1137
  end_frame: 1247
  instruction: Keep going straight and don't take the next two rights.
  encoding:
  - NR
  - NR
  waypoints:
  - frame: 1183
    x: 316.53
    y: -281.03
    token: NR
    junction: 34
  - frame: 1235
    x: 259.57
    y: -249.13
    token: NR
    junction: 36
  - frame: 1247
    x: 245.66
    y: -240.0
    token: null
    junction: null
  turns: 0
  length_m: 129.9
- id: 09-s06
  start_frame: 1266
  end_frame: 1411
  instruction: Keep going straight and don't take the next three lefts.
  encoding:
  - NL
  - NL
  - NL
  waypoints:
  - frame: 1299
    x: 182.22
    y: -198.14
    token: NL
    junction: 38
  - frame: 1357
    x: 108.24
    y: -159.39
    token: NL
    junction: 40
  - frame: 1400
    x: 62.38
    y: -117.37
    token: NL
    junction: 42
  - frame: 1411
    x: 50.75
    y: -105.74
    token: null
    junction: null
  turns: 0
  length_m: 210.7
