# Route annotations for KITTI sequence 10: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '10'
made_by:
  command: kitti-lang annotate --seq 10 --seed 0
  road_graph: twin 10-edc218831da6aa4f (cache_dir()/twins)
  poses: gt
routes:
- id: 10-s01
  start_frame: 47
  end_frame: 118
  instruction: Go straight on, skip the next left.
  encoding:
  - NL
  waypoints:
  - frame: 100
    x: -11.83
    y: -63.78
    token: NL
    junction: 4
  - frame: 118
    x: -21.16
    y: -78.47
    token: null
    junction: null
  turns: 0
  length_m: 65.5
- id: 10-s02
  start_frame: 159
  end_frame: 336
  instruction: Keep going straight and don't take the next two lefts.
  encoding:
  - NL
  - NL
  waypoints:
  - frame: 219
    x: -41.06
    y: -161.18
    token: NL
    junction: 6
  - frame: 314
    x: -21.15
    y: -224.85
    token: NL
    junction: 8
  - frame: 336
    x: -13.9
    y: -240.73
    token: null
    junction: null
  turns: 0
  length_m: 133.7
- id: 10-s03
  start_frame: 372
  end_frame: 561
  instruction: Just keep straight past the next two lefts.
  encoding:
  - NL
  - NL
  waypoints:
  - frame: 428
    x: 28.29
    y: -307.12
    token: NL
    junction: 10
  - frame: 539
    x: 95.1
    y: -386.58
    token: NL
    junction: 12
  - frame: 561
    x: 102.58
    y: -401.75
    token: null
    junction: null
  turns: 0
  length_m: 170.7
- id: 10-s04
  start_frame: 570
  end_frame: 813
  instruction: Keep going straight and don't take the next three lefts.
  encoding:
  - NL
  - NL
  - NL
  waypoints:
  - frame: 673
    x: 110.26
    y: -456.58
    token: NL
    junction: 14
  - frame: 739
    x: 134.6
    y: -516.17
    token: NL
    junction: 16
  - frame: 801
    x: 123.84
    y: -601.04
    token: NL
    junction: 18
  - frame: 813
    x: 121.16
    y: -618.82
    token: null
    junction: null
  turns: 0
  length_m: 219.3
- id: 10-s05
  start_frame: 814
  end_frame: 1041
  instruction: Keep going straight and don't take the next two lefts.
  encoding:
  - NL
  - NL
  waypoints:
  - frame: 845
    x: 115.28
    y: -659.64
    token: NL
    junction: 20
  - frame: 1020
    x: 53.06
    y: -604.13
    token: NL
    junction: 22
  - frame: 1041
    x: 40.72
    y: -592.6
    token: null
    junction: null
  turns: 0
  length_m: 159.9
