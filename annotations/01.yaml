# Route annotations for KITTI sequence 01: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '01'
made_by:
  command: kitti-lang annotate --seq 01 --seed 0
  road_graph: twin 01-88fd61b48cfcd955 (cache_dir()/twins)
  poses: gt
routes:
- id: 01-s01
  start_frame: 30
  end_frame: 77
  instruction: Go straight on, skip the next left.
  encoding:
  - NL
  waypoints:
  - frame: 67
    x: 16.44
    y: -64.38
    token: NL
    junction: 4
  - frame: 77
    x: 13.89
    y: -81.35
    token: null
    junction: null
  turns: 0
  length_m: 64.5
- id: 01-s02
  start_frame: 97
  end_frame: 192
  instruction: Keep going straight and don't take the next two rights.
  encoding:
  - NR
  - NR
  waypoints:
  - frame: 119
    x: -5.45
    y: -164.44
    token: NR
    junction: 6
  - frame: 186
    x: -73.92
    y: -310.67
    token: NR
    junction: 11
  - frame: 192
    x: -82.5
    y: -324.22
    token: null
    junction: null
  turns: 0
  length_m: 224.8
- id: 01-s03
  start_frame: 207
  end_frame: 259
  instruction: Just keep straight past the next two lefts.
  encoding:
  - NL
  - NL
  waypoints:
  - frame: 225
    x: -136.17
    y: -395.68
    token: NL
    junction: 14
  - frame: 253
    x: -185.87
    y: -451.94
    token: NL
    junction: 17
  - frame: 259
    x: -196.24
    y: -464.13
    token: null
    junction: null
  turns: 0
  length_m: 139.9
- id: 01-s04
  start_frame: 260
  end_frame: 473
  instruction: Keep going straight and don't take the next three lefts.
  encoding:
  - NL
  - NL
  - NL
  waypoints:
  - frame: 278
    x: -228.55
    y: -503.03
    token: NL
    junction: 19
  - frame: 310
    x: -282.72
    y: -568.8
    token: NL
    junction: 22
  - frame: 467
    x: -537.18
    y: -897.85
    token: NL
    junction: 32
  - frame: 473
    x: -546.12
    y: -910.68
    token: null
    junction: null
  turns: 0
  length_m: 564.8
- id: 01-s05
  start_frame: 485
  end_frame: 531
  instruction: Keep going straight and don't take the next two lefts.
  encoding:
  - NL
  - NL
  waypoints:
  - frame: 504
    x: -591.4
    y: -977.26
    token: NL
    junction: 34
  - frame: 525
    x: -621.53
    y: -1022.72
    token: NL
    junction: 36
  - frame: 531
    x: -629.95
    y: -1035.6
    token: null
    junction: null
  turns: 0
  length_m: 119.3
- id: 01-s06
  start_frame: 532
  end_frame: 654
  instruction: Keep going straight and don't take the next three rights.
  encoding:
  - NR
  - NR
  - NR
  waypoints:
  - frame: 549
    x: -654.55
    y: -1074.18
    token: NR
    junction: 38
  - frame: 591
    x: -709.85
    y: -1165.65
    token: NR
    junction: 40
  - frame: 648
    x: -784.21
    y: -1298.07
    token: NR
    junction: 44
  - frame: 654
    x: -791.88
    y: -1312.53
    token: null
    junction: null
  turns: 0
  length_m: 318.4
